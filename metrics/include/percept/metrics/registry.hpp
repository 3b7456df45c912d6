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
  bool subverb = true;  // false: a batch column only (a variant reached by a subverb's flag)
};

// ace (G = 32, TNX = TNY = 4), psnr, snr, ssim, msssim, msssim_mscale_new, uqi, vifp, vif,
// ifc, nqm, wsnr, vsnr.
const std::vector<MetricSpec>& metric_specs();

// nullptr when `name` is not a metric of metric_specs().
const MetricSpec* find_metric(const std::string& name);

}  // namespace percept::metrics
