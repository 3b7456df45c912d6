// Writes the measures: frames.csv (one row per stimulus and frame), stimuli.csv (one row per
// stimulus), temporal.json (everything, with the options) and report.html (plots over time).
#include <fstream>
#include <nlohmann/json.hpp>

#include "percept/core/errors.hpp"
#include "percept/formats/csv.hpp"
#include "percept/metrics/batch.hpp"
#include "percept/metrics/temporal.hpp"
#include "report_html.hpp"

namespace fs = std::filesystem;

namespace percept::metrics::temporal {
namespace {

nlohmann::json jnum(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }

std::ofstream open(const fs::path& file) {
  std::ofstream out(file);
  if (!out) throw RuntimeError("cannot write '" + file.string() + "'");
  return out;
}

}  // namespace

void write_outputs(const fs::path& dir, const std::vector<StimulusMeasures>& all, const Options& o,
                   const ReferenceStats* ref) {
  fs::create_directories(dir);
  {
    auto csv = open(dir / "frames.csv");
    csv << "id,group,frame,coherence,coherence_normal,epe_px,motion_px,residual,continuous,pops,"
           "flat_scale,"
           "flat_orientation,flat_anisotropy,flat_ace,flow_seconds\n";
    for (const auto& s : all)
      for (const auto& f : s.per_frame)
        csv << formats::csv::join({s.id, s.group}) << ',' << f.frame << ','
            << format_number(f.coherence) << ',' << format_number(f.coherence_normal) << ','
            << format_number(f.epe_px) << ',' << format_number(f.motion_px) << ','
            << format_number(f.residual) << ',' << format_number(f.continuous) << ',' << f.pops
            << ',' << format_number(f.has_flat ? f.flat.scale : NAN) << ','
            << format_number(f.has_flat ? f.flat.orientation : NAN) << ','
            << format_number(f.has_flat ? f.flat.anisotropy : NAN) << ','
            << format_number(f.has_flat ? f.flat.ace : NAN) << ',' << format_number(f.flow_seconds)
            << '\n';
  }
  {
    auto csv = open(dir / "stimuli.csv");
    csv << "id,group,frames,coherence,coherence_normal,epe_px,motion_px,residual,continuous,pops,"
           "flat_scale,"
           "flat_orientation,flat_anisotropy,flat_ace,flow,flow_seconds\n";
    for (const auto& s : all)
      csv << formats::csv::join({s.id, s.group}) << ',' << s.frames << ','
          << format_number(s.coherence) << ',' << format_number(s.coherence_normal) << ','
          << format_number(s.epe_px) << ',' << format_number(s.motion_px) << ','
          << format_number(s.residual) << ',' << format_number(s.continuous) << ',' << s.pops << ','
          << format_number(s.flat_scale) << ',' << format_number(s.flat_orientation) << ','
          << format_number(s.flat_anisotropy) << ',' << format_number(s.flat_ace) << ',' << s.flow
          << ',' << format_number(s.flow_seconds) << '\n';
  }
  nlohmann::json j = {{"format", "percept-temporal/1"},
                      {"options",
                       {{"flow", o.flow},
                        {"erode", o.erode},
                        {"min_motion", o.min_motion},
                        {"block", o.block},
                        {"pop_energy", o.pop_energy},
                        {"pop_ratio", o.pop_ratio},
                        {"pop_window", o.pop_window},
                        {"sigma_d", o.sigma_d},
                        {"sigma_w", o.sigma_w},
                        {"ace_block", o.ace_block},
                        {"ace_levels", o.ace_levels},
                        {"ace_tnx", o.ace_tnx},
                        {"ace_tny", o.ace_tny},
                        {"residual_variants", o.residual_variants}}}};
  if (ref)
    j["reference"] = {{"frequency", ref->frequency},
                      {"orientation_deg", ref->orientation * 180 / 3.14159265358979323846},
                      {"anisotropy", ref->anisotropy},
                      {"ace_floor", jnum(ref->ace_floor)}};
  j["stimuli"] = nlohmann::json::array();
  for (const auto& s : all) {
    nlohmann::json js = {{"id", s.id},
                         {"group", s.group},
                         {"frames", s.frames},
                         {"coherence", jnum(s.coherence)},
                         {"coherence_normal", jnum(s.coherence_normal)},
                         {"epe_px", jnum(s.epe_px)},
                         {"motion_px", jnum(s.motion_px)},
                         {"residual", jnum(s.residual)},
                         {"continuous", jnum(s.continuous)},
                         {"pops", s.pops},
                         {"flat_scale", jnum(s.flat_scale)},
                         {"flat_orientation", jnum(s.flat_orientation)},
                         {"flat_anisotropy", jnum(s.flat_anisotropy)},
                         {"flat_ace", jnum(s.flat_ace)},
                         {"pattern_std", s.pattern_std},
                         {"flow", s.flow},
                         {"motion", s.motion},
                         {"flow_seconds", s.flow_seconds},
                         {"warnings", s.warnings}};
    for (const auto& [k, v] : s.residual_variants) js["residual_variants"][k] = jnum(v);
    js["pop_events"] = nlohmann::json::array();
    for (const auto& e : s.pop_events)
      js["pop_events"].push_back(
          {{"frame", e.frame}, {"x", e.x}, {"y", e.y}, {"blocks", e.blocks}});
    js["per_frame"] = nlohmann::json::array();
    for (const auto& f : s.per_frame)
      js["per_frame"].push_back({{"frame", f.frame},
                                 {"coherence", jnum(f.coherence)},
                                 {"coherence_normal", jnum(f.coherence_normal)},
                                 {"epe_px", jnum(f.epe_px)},
                                 {"motion_px", jnum(f.motion_px)},
                                 {"residual", jnum(f.residual)},
                                 {"continuous", jnum(f.continuous)},
                                 {"pops", f.pops},
                                 {"flat_scale", jnum(f.has_flat ? f.flat.scale : NAN)},
                                 {"flat_orientation", jnum(f.has_flat ? f.flat.orientation : NAN)},
                                 {"flat_anisotropy", jnum(f.has_flat ? f.flat.anisotropy : NAN)},
                                 {"flat_ace", jnum(f.has_flat ? f.flat.ace : NAN)},
                                 {"flow_seconds", f.flow_seconds}});
    j["stimuli"].push_back(js);
  }
  open(dir / "temporal.json") << j.dump(2) << '\n';
  open(dir / "report.html") << report_html(all);
}

}  // namespace percept::metrics::temporal
