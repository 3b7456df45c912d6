#pragma once
// The full-reference metrics by name, for the command line and batch mode.
#include <string>
#include <vector>

#include "percept/metrics/luma_image.hpp"

namespace percept::metrics {

struct MetricSpec {
  std::string name;       // subverb and CSV column: "psnr", "ssim", ...
  std::string summary;    // one line for --help
  std::string reference;  // the paper and the convention followed, for --help
  double (*compute)(const LumaImage& ref, const LumaImage& dist);
};

// psnr, snr, ssim, msssim, uqi, vifp, wsnr and ace (default G = 32, TNX = TNY = 4).
const std::vector<MetricSpec>& metric_specs();

// nullptr when `name` is not a metric of metric_specs().
const MetricSpec* find_metric(const std::string& name);

}  // namespace percept::metrics
