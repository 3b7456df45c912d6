#pragma once
// The CDF 9/7 ("bior4.4") discrete wavelet transform of VSNR, with the conventions of MATLAB's
// wavedec2 and PyWavelets' wavedec2(x, 'bior4.4', mode='symmetric'): half-sample symmetric
// extension, coefficient length floor((n + 9) / 2) per level, so the results can be checked
// against PyWavelets (tests/fixtures/metrics/make_fixtures.py).
#include <array>
#include <vector>

#include "plane.hpp"

namespace percept::metrics::detail {

// The three detail subbands (horizontal, vertical, diagonal) of each level, finest first:
// result[s] for level s + 1. Needs both sides >= 2.
std::vector<std::array<Plane, 3>> dwt97_details(const Plane& image, int levels);

}  // namespace percept::metrics::detail
