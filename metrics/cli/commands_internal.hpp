#pragma once
// The subverbs of `percept metric`, one adder per file.
#include <CLI/CLI.hpp>

#include "percept/metrics/batch.hpp"  // format_number

namespace percept::metrics::cli_detail {
void add_glcm(CLI::App& metric);
void add_ace(CLI::App& metric);
void add_quality(CLI::App& metric);  // psnr, snr, ssim, msssim, uqi, vifp, wsnr
void add_batch(CLI::App& metric);
}  // namespace percept::metrics::cli_detail
