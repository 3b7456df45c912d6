// `percept metric temporal MANIFEST_OR_FRAMES --out DIR`: the objective temporal measures of
// every still and video stimulus (docs/temporal-metrics.md).
#include "temporal_command.hpp"

#include <memory>

#include "percept/core/cli.hpp"
#include "percept/core/errors.hpp"
#include "percept/core/progress.hpp"
#include "percept/metrics/commands.hpp"
#include "percept/metrics/temporal.hpp"

namespace fs = std::filesystem;

namespace percept::metrics::temporal {

void add_command(CLI::App& metric) {
  struct Args {
    std::string input, out, buffers, reference;
    bool loop = false;
    Options options;
  };
  auto args = std::make_shared<Args>();
  CLI::App* sub = cli::add_verb(metric, "temporal", temporal_description);
  sub->add_option("MANIFEST_OR_FRAMES", args->input,
                  "manifest.json (its still and video items), a frames folder, one image or a "
                  "video file")
      ->required();
  sub->add_option("--out,-o", args->out,
                  "Folder for frames.csv, stimuli.csv, temporal.json, "
                  "report.html")
      ->required();
  sub->add_option("--buffers", args->buffers,
                  "Buffers folder (object_id/, motion_next/ EXRs) for a frames folder");
  sub->add_option("--reference", args->reference,
                  "Image of the 2D reference pattern (flatness is computed only with it)");
  sub->add_flag("--loop", args->loop, "A frames folder loops (the frame after the last is 0)");
  auto& o = args->options;
  sub->add_option("--flow", o.flow,
                  "Optical flow: dis_ultrafast, dis_fast, dis_medium, "
                  "farneback, deepflow, dualtvl1, pcaflow")
      ->capture_default_str();
  sub->add_option("--erode", o.erode, "Pixels taken off the masks")
      ->capture_default_str()
      ->check(CLI::Range(0, 64));
  sub->add_option("--block", o.block, "Pop block size, px")
      ->capture_default_str()
      ->check(CLI::Range(2, 256));
  sub->add_option("--pop-energy", o.pop_energy, "Pop block energy threshold (pattern variances)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  sub->add_option("--pop-ratio", o.pop_ratio, "Pop: ratio to the temporal median")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  sub->add_option("--pop-window", o.pop_window, "Pop: temporal median over ±frames")
      ->capture_default_str()
      ->check(CLI::Range(1, 100));
  sub->add_option("--sigma-w", o.sigma_w, "Structure tensor window σ, px")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 256.0));
  sub->add_option("--ace-block", o.ace_block, "Local ACE block side, px")
      ->capture_default_str()
      ->check(CLI::Range(8, 1024));
  sub->add_flag("--residual-variants", o.residual_variants,
                "Also the diagnostic continuity residuals (temporal.json residual_variants)");
  sub->callback([args] {
    const auto& o = args->options;
    bool known = false;
    for (const auto& name : flow_algorithms()) known |= name == o.flow;
    if (!known) compute_flow(o.flow, cv::Mat(), cv::Mat());  // throws the UsageError
    const fs::path input(args->input);
    if (!fs::exists(input)) throw RuntimeError("'" + args->input + "' does not exist");
    std::vector<Sequence> sequences;
    if (input.extension() == ".json") {
      if (!args->buffers.empty())
        throw UsageError("--buffers is for a frames folder, not a manifest");
      sequences = load_manifest(input);
    } else {
      sequences.push_back(load_frames(input, args->buffers, args->loop));
    }
    std::unique_ptr<ReferenceStats> ref;
    if (!args->reference.empty())
      ref = std::make_unique<ReferenceStats>(reference_stats(read_luma_mat(args->reference), o));
    std::vector<StimulusMeasures> all;
    Progress progress("temporal measures", sequences.size());
    std::size_t exact = 0, flow_only = 0;
    for (const auto& s : sequences) {
      all.push_back(measure(s, ref.get(), o));
      all.back().motion = s.frames.size() < 2 ? "none" : s.motion.empty() ? "flow" : "exact";
      exact += all.back().motion == "exact";
      flow_only += all.back().motion == "flow";
      progress.tick();
    }
    write_outputs(args->out, all, o, ref.get());
    nlohmann::json stimuli = nlohmann::json::array();
    nlohmann::json warnings = nlohmann::json::array();
    auto jnum = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); };
    for (const auto& s : all) {
      stimuli.push_back({{"id", s.id},
                         {"group", s.group},
                         {"motion", s.motion},
                         {"coherence", jnum(s.coherence)},
                         {"coherence_normal", jnum(s.coherence_normal)},
                         {"epe_px", jnum(s.epe_px)},
                         {"residual", jnum(s.residual)},
                         {"continuous", jnum(s.continuous)},
                         {"pops", s.pops},
                         {"flat_scale", jnum(s.flat_scale)},
                         {"flat_ace", jnum(s.flat_ace)},
                         {"flow_seconds", s.flow_seconds}});
      for (const auto& w : s.warnings) warnings.push_back(s.id + ": " + w);
    }
    cli::print_result({{"out", args->out}, {"stimuli", stimuli}, {"warnings", warnings}},
                      "wrote the temporal measures of " + std::to_string(all.size()) +
                          " stimuli to " + args->out + ": " + std::to_string(exact) +
                          " against their exact motion, " + std::to_string(flow_only) +
                          " with optical flow only (" + o.flow + ", no coherence)");
  });
}

}  // namespace percept::metrics::temporal
