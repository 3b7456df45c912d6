#pragma once
// The subverbs of `percept metric`, one adder per file.
#include <CLI/CLI.hpp>

namespace percept::metrics::cli_detail {
void add_glcm(CLI::App& metric);
void add_ace(CLI::App& metric);
void add_quality(CLI::App& metric);  // psnr, snr, ssim, msssim, uqi, vifp, wsnr
void add_batch(CLI::App& metric);
std::string format_number(double v);  // 17 significant digits; inf, -inf, nan
}  // namespace percept::metrics::cli_detail
