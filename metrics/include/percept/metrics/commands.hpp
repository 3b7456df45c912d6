#pragma once
#include <CLI/CLI.hpp>

namespace percept::metrics {

inline constexpr const char* metric_description =
    "GLCM, ACE, image-quality and temporal metrics of images";
inline constexpr const char* temporal_description =
    "Motion coherence, temporal continuity (residual, pops) and flatness of frame sequences "
    "(docs/temporal-metrics.md)";

// Adds this part's verbs to the `percept` command line (percept-metrics). `metric temporal`
// is forwarded to percept-metrics-temporal, which alone loads optical flow.
void register_commands(CLI::App& app);

}  // namespace percept::metrics
