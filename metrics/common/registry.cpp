#include "percept/metrics/registry.hpp"

#include "percept/metrics/ace.hpp"
#include "percept/metrics/iqa.hpp"

namespace percept::metrics {
namespace {
double default_ace(const LumaImage& a, const LumaImage& b) { return ace(a, b); }
}  // namespace

const std::vector<MetricSpec>& metric_specs() {
  static const std::vector<MetricSpec> specs = {
      {"ace", "average co-occurrence error of the GLCMs (G = 32, TNX = TNY = 4)",
       "Copeland et al. 2001, thesis §10.3.2; normalised GLCMs, displacement set of DESIGN.md",
       default_ace},
      {"psnr", "peak signal-to-noise ratio in dB", "10 log10(L² / MSE), L = 2^bits - 1", psnr},
      {"snr", "signal-to-noise ratio in dB",
       "10 log10(Σ ref² / Σ (ref - dist)²), as MeTriX MuX metrix_snr", snr},
      {"ssim", "structural similarity index",
       "Wang et al. 2004: 11×11 Gaussian σ = 1.5, K1 = 0.01, K2 = 0.03, mean over the valid "
       "window positions (scikit-image gaussian_weights=True, use_sample_covariance=False)",
       ssim},
      {"msssim", "multi-scale structural similarity index",
       "Wang, Simoncelli & Bovik 2003 (msssim.m): 5 scales, weights 0.0448 0.2856 0.3001 0.2363 "
       "0.1333, 2×2 mean filter and decimation; needs 176×176",
       msssim},
      {"uqi", "universal quality index",
       "Wang & Bovik 2002 (img_qi.m): 8×8 sliding window, step 1, mean of the quality map", uqi},
      {"vifp", "pixel-domain visual information fidelity",
       "Sheikh & Bovik 2006 (vifp_mscale.m): 4 scales, Gaussian windows 17/9/5/3 with σ = N/5, "
       "σ²_n = 2; needs 41×41",
       vifp},
      {"wsnr", "CSF-weighted signal-to-noise ratio in dB",
       "Mitsa & Varkur 1993 as in MeTriX MuX: Mannos-Sakrison CSF flattened below 7.89 "
       "cycles/degree, diagonal dip w = 0.7, 60 cycles/degree at Nyquist",
       wsnr},
  };
  return specs;
}

const MetricSpec* find_metric(const std::string& name) {
  for (const auto& spec : metric_specs())
    if (spec.name == name) return &spec;
  return nullptr;
}

}  // namespace percept::metrics
