#pragma once
// Full-reference image-quality metrics on luma (Table 10.3 of the thesis). Each takes the
// reference first; both images must have the same size (UsageError otherwise) and be at least
// as large as the metric's window. L is the peak value of the reference (LumaImage::peak()).
#include "percept/metrics/luma_image.hpp"

namespace percept::metrics {

// 10 log10(L² / MSE); +inf for identical images.
double psnr(const LumaImage& ref, const LumaImage& dist);
// 10 log10(Σ ref² / Σ (ref - dist)²) (MeTriX MuX metrix_snr); +inf for identical images.
double snr(const LumaImage& ref, const LumaImage& dist);
double mse(const LumaImage& ref, const LumaImage& dist);

// Wang et al. 2004: 11×11 Gaussian window σ = 1.5, K1 = 0.01, K2 = 0.03, mean over the window
// positions fully inside the image (= scikit-image with gaussian_weights=True, sigma=1.5,
// use_sample_covariance=False, data_range=L). Needs at least 11×11.
double ssim(const LumaImage& ref, const LumaImage& dist);

// Wang, Simoncelli & Bovik 2003: five scales, weights 0.0448 0.2856 0.3001 0.2363 0.1333;
// contrast-structure at scales 1-4, full SSIM at scale 5; between scales a 2×2 mean filter
// (symmetric border) and decimation by 2, as in Wang's msssim.m. Negative terms are clamped
// to 0 (as tf.image.ssim_multiscale does) instead of giving a complex power. Needs 176×176.
double msssim(const LumaImage& ref, const LumaImage& dist);

// Wang & Bovik 2002 universal quality index: 8×8 sliding window (step 1), mean of
// Q = 4 σxy μx μy / ((σx² + σy²)(μx² + μy²)) with the special cases of img_qi.m (flat windows:
// 2 μx μy / (μx² + μy²), or 1 when both means are 0 too). Needs 8×8.
double uqi(const LumaImage& ref, const LumaImage& dist);

// Sheikh & Bovik 2006, pixel-domain VIF (vifp_mscale.m): four scales with Gaussian windows of
// N = 17, 9, 5, 3 (σ = N/5), σ²_n = 2, valid filtering and decimation by 2 between scales.
// Needs 41×41 (a 3×3 window at the fourth scale).
double vifp(const LumaImage& ref, const LumaImage& dist);

// CSF-weighted SNR (Mitsa & Varkur 1993; MeTriX MuX metrix_wsnr): the error and the
// reference spectra are weighted by the Mannos-Sakrison CSF
// 2.6 (0.0192 + 0.114 f) exp(-(0.114 f)^1.1), f in cycles/degree with a peak of 60 cycles per
// degree at the Nyquist frequency; 10 log10(Σ|W·F(ref)|² / Σ|W·F(ref − dist)|²).
double wsnr(const LumaImage& ref, const LumaImage& dist);

}  // namespace percept::metrics
