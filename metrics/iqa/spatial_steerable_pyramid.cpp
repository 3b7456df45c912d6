#include "spatial_steerable_pyramid.hpp"

#include <stdexcept>
#include <string>

#include "../common/parallel.hpp"

namespace percept::metrics::detail {
namespace {

// 'reflect1' for an index at most n − 1 outside [0, n).
int reflect1(int i, int n) { return i < 0 ? -i : i >= n ? 2 * (n - 1) - i : i; }

void check_fits(const Plane& in, const Filter2D& filt) {
  const int half = filt.size / 2;
  if (in.width <= half || in.height <= half)
    throw std::invalid_argument("corrDn reflect1: a " + std::to_string(in.width) + "×" +
                                std::to_string(in.height) + " plane is too small for a " +
                                std::to_string(filt.size) + "×" + std::to_string(filt.size) +
                                " filter");
}

// Large planes live on huge pages (PlaneValues: a 4 KiB page fault costs ~10 µs under the
// hypervisor, more than the filtering of that page).
Plane zeros(int width, int height) {
  return {width, height, PlaneValues(static_cast<std::size_t>(width) * height)};
}

void add_into(Plane& acc, const Plane& p) {
  for (std::size_t i = 0; i < acc.v.size(); ++i) acc.v[i] += p.v[i];
}

}  // namespace

Plane corr_dn_reflect1(const Plane& in, const Filter2D& filt, int step, unsigned threads) {
  check_fits(in, filt);
  const int f = filt.size, half = f / 2, w = in.width, h = in.height;
  // Columns padded once by reflection; rows are reflected through the row index.
  const int pw = w + 2 * half;
  auto padded = PlaneValues(static_cast<std::size_t>(pw) * h);
  for (int y = 0; y < h; ++y) {
    double* p = padded.data() + static_cast<std::size_t>(y) * pw;
    const double* r = in.row(y);
    for (int x = 0; x < pw; ++x) p[x] = r[reflect1(x - half, w)];
  }
  Plane out = zeros((w + step - 1) / step, (h + step - 1) / step);
  constexpr int kRowsPerTask = 8;
  const std::size_t tasks =
      static_cast<std::size_t>((out.height + kRowsPerTask - 1) / kRowsPerTask);
  parallel_for(tasks, threads, [&](std::size_t t) {
    const int y0 = static_cast<int>(t) * kRowsPerTask;
    const int y1 = std::min(out.height, y0 + kRowsPerTask);
    for (int y = y0; y < y1; ++y) {
      double* o = out.row(y);
      for (int a = 0; a < f; ++a) {
        const double* p =
            padded.data() + static_cast<std::size_t>(reflect1(y * step + a - half, h)) * pw;
        for (int b = 0; b < f; ++b) {
          const double tap = filt.at(a, b);
          if (tap == 0) continue;  // the band filters' zero row or column
          const double* q = p + b;
          if (step == 1)
            for (int x = 0; x < out.width; ++x) o[x] += tap * q[x];
          else
            for (int x = 0; x < out.width; ++x) o[x] += tap * q[x * step];
        }
      }
    }
  });
  return out;
}

Plane up_conv_reflect1(const Plane& in, const Filter2D& filt, int step, int width, int height) {
  if ((width + step - 1) / step != in.width || (height + step - 1) / step != in.height)
    throw std::invalid_argument("upConv reflect1: sizes do not match");
  // Zero-filled upsampling onto the width × height grid, then correlation with the filter
  // turned by a half turn (i.e. convolution), the upsampled plane reflected about its edges.
  Plane up = zeros(width, height);
  for (int y = 0; y < in.height; ++y)
    for (int x = 0; x < in.width; ++x) up.row(y * step)[x * step] = in.row(y)[x];
  Filter2D turned{filt.size, std::vector<double>(filt.taps.rbegin(), filt.taps.rend())};
  return corr_dn_reflect1(up, turned, 1);
}

int spatial_pyramid_max_levels(int width, int height) {
  const int f = sp5_filters().lo.size;
  int levels = 0;
  for (; width >= f && height >= f; width /= 2, height /= 2) ++levels;
  return levels;
}

SpatialPyramid spatial_steerable_pyramid(const Plane& image, int levels,
                                         const std::vector<int>& wanted) {
  const int max_levels = spatial_pyramid_max_levels(image.width, image.height);
  if (levels < 0 || levels > max_levels)
    throw std::invalid_argument("buildSpyr: a " + std::to_string(image.width) + "×" +
                                std::to_string(image.height) + " image allows at most " +
                                std::to_string(max_levels) + " sp5 levels, asked for " +
                                std::to_string(levels));
  const auto& sp5 = sp5_filters();
  const bool all = wanted.empty();
  SpatialPyramid pyr;
  if (all) pyr.highpass = corr_dn_reflect1(image, sp5.hi0, 1);
  Plane lo = corr_dn_reflect1(image, sp5.lo0, 1);
  pyr.bands.resize(static_cast<std::size_t>(levels));
  for (int level = 0; level < levels; ++level) {
    auto& bands = pyr.bands[static_cast<std::size_t>(level)];
    bands.resize(sp5.band.size());
    for (int b = 0; b < static_cast<int>(sp5.band.size()); ++b) {
      bool needed = all;
      for (int w : wanted) needed |= (w == b);
      if (needed) bands[static_cast<std::size_t>(b)] = corr_dn_reflect1(lo, sp5.band[b], 1);
    }
    if (all || level + 1 < levels) lo = corr_dn_reflect1(lo, sp5.lo, 2);
  }
  if (all) pyr.lowpass = std::move(lo);
  return pyr;
}

Plane spatial_collapse(const SpatialPyramid& pyr) {
  const auto& sp5 = sp5_filters();
  Plane lo = pyr.lowpass;
  for (int level = static_cast<int>(pyr.bands.size()) - 1; level >= 0; --level) {
    const auto& bands = pyr.bands[static_cast<std::size_t>(level)];
    const int w = bands[0].width, h = bands[0].height;
    Plane up = up_conv_reflect1(lo, sp5.lo, 2, w, h);
    for (std::size_t b = 0; b < bands.size(); ++b)
      add_into(up, up_conv_reflect1(bands[b], sp5.band[b], 1, w, h));
    lo = std::move(up);
  }
  const int w = pyr.highpass.width, h = pyr.highpass.height;
  Plane out = up_conv_reflect1(lo, sp5.lo0, 1, w, h);
  add_into(out, up_conv_reflect1(pyr.highpass, sp5.hi0, 1, w, h));
  return out;
}

}  // namespace percept::metrics::detail
