// Writes the measures: frames.csv (one row per stimulus and frame), stimuli.csv (one row per
// stimulus), temporal.json (everything, with the options) and report.html (plots over time).
#include <fstream>
#include <nlohmann/json.hpp>

#include "percept/core/errors.hpp"
#include "percept/metrics/temporal.hpp"
#include "report_svg.hpp"

namespace fs = std::filesystem;

namespace percept::metrics::temporal {
namespace {

std::string num(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char b[32];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

nlohmann::json jnum(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }

std::string csv_cell(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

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
        csv << csv_cell(s.id) << ',' << csv_cell(s.group) << ',' << f.frame << ','
            << num(f.coherence) << ',' << num(f.coherence_normal) << ',' << num(f.epe_px) << ','
            << num(f.motion_px) << ',' << num(f.residual) << ',' << num(f.continuous) << ','
            << f.pops << ',' << num(f.has_flat ? f.flat.scale : NAN) << ','
            << num(f.has_flat ? f.flat.orientation : NAN) << ','
            << num(f.has_flat ? f.flat.anisotropy : NAN) << ','
            << num(f.has_flat ? f.flat.ace : NAN) << ',' << num(f.flow_seconds) << '\n';
  }
  {
    auto csv = open(dir / "stimuli.csv");
    csv << "id,group,frames,coherence,coherence_normal,epe_px,motion_px,residual,continuous,pops,"
           "flat_scale,"
           "flat_orientation,flat_anisotropy,flat_ace,flow,flow_seconds\n";
    for (const auto& s : all)
      csv << csv_cell(s.id) << ',' << csv_cell(s.group) << ',' << s.frames << ','
          << num(s.coherence) << ',' << num(s.coherence_normal) << ',' << num(s.epe_px) << ','
          << num(s.motion_px) << ',' << num(s.residual) << ',' << num(s.continuous) << ',' << s.pops
          << ',' << num(s.flat_scale) << ',' << num(s.flat_orientation) << ','
          << num(s.flat_anisotropy) << ',' << num(s.flat_ace) << ',' << s.flow << ','
          << num(s.flow_seconds) << '\n';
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
                        {"ace_tny", o.ace_tny}}}};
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
                         {"flow_seconds", s.flow_seconds},
                         {"warnings", s.warnings}};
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
