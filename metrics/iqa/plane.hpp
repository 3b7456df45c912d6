#pragma once
// Internal helpers of the quality metrics: a plain double plane, separable "valid" filtering
// (MATLAB filter2(..., 'valid'): only positions where the window lies inside the image) and the
// windowed moments that SSIM, UQI and VIFP are built from. Rows are processed in fixed bands so
// that results do not depend on the number of threads.
#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "../common/parallel.hpp"
#include "percept/metrics/large_buffer.hpp"
#include "percept/metrics/luma_image.hpp"

namespace percept::metrics::detail {

// Plane storage: value-initialised like std::vector, on 2 MiB-aligned huge pages when large
// (large_buffer.hpp: page faults were half the time of some metrics on 2048² images).
using PlaneValues = std::vector<double, LargeBufferAllocator<double, true>>;

struct Plane {
  int width = 0;
  int height = 0;
  PlaneValues v;
  double* row(int y) { return v.data() + static_cast<std::size_t>(y) * width; }
  const double* row(int y) const { return v.data() + static_cast<std::size_t>(y) * width; }
};

Plane to_plane(const LumaImage& image);

// Normalised 1-D Gaussian of n taps (MATLAB fspecial('gaussian', n, sigma) is its outer product).
std::vector<double> gaussian_kernel(int taps, double sigma);

// Correlation with the separable kernel k ⊗ k, valid part only.
Plane filter_valid(const Plane& in, const std::vector<double>& k);

// Keeps every other row and column starting at (0, 0) (MATLAB x(1:2:end, 1:2:end)).
Plane decimate(const Plane& in);

// The raw windowed moments at one output position.
struct Moments {
  double mx, my, mxx, myy, mxy;
};

// Σ over all valid window positions of f(moments), for K quantities at once. The sums are
// taken per band of rows, then added in band order.
template <std::size_t K, class F>
std::array<double, K> windowed_sum(const Plane& x, const Plane& y, const std::vector<double>& k,
                                   F f, unsigned threads = 0);

// Throws UsageError unless both images have the same size, at least min_side × min_side.
void check_pair(const LumaImage& ref, const LumaImage& dist, int min_side, const char* metric);

}  // namespace percept::metrics::detail

#include "plane_impl.hpp"
