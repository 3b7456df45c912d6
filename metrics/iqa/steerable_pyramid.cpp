#include "steerable_pyramid.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>

#include "dft.hpp"

namespace percept::metrics::detail {
namespace {

using Spectrum = std::vector<std::complex<double>>;  // fftshift-ed, row-major

struct Grid {
  int w = 0, h = 0;
  std::vector<double> log_rad, angle;
};

Spectrum shifted_dft(const Plane& p) {
  const auto out = dft_of_real(p.v.data(), p.height, p.width);
  Spectrum s(p.v.size());
  const int sh = p.height / 2, sw = p.width / 2;
  for (int r = 0; r < p.height; ++r)
    for (int c = 0; c < p.width; ++c)
      s[static_cast<std::size_t>((r + sh) % p.height) * p.width + (c + sw) % p.width] =
          out[static_cast<std::size_t>(r) * p.width + c];
  return s;
}

Plane real_idft(const Spectrum& s, int w, int h) {
  Spectrum in(static_cast<std::size_t>(w) * h);
  const int sh = h / 2, sw = w / 2;
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c)
      in[static_cast<std::size_t>(r) * w + c] =
          s[static_cast<std::size_t>((r + sh) % h) * w + (c + sw) % w];
  const auto out = scaled_idft(in.data(), h, w);
  Plane p{w, h, PlaneValues(static_cast<std::size_t>(w) * h)};
  for (std::size_t i = 0; i < out.size(); ++i) p.v[i] = out[i].real();
  return p;
}

// |cos(π/2 (x0 + 1 − x))| between x0 and x0 + 1, 0 below, 1 above (the square root of the
// raised cosine); `low` gives the power-complementary |sin| part.
double transition(double x, double x0, bool low) {
  double y;
  if (x <= x0)
    y = 0;
  else if (x >= x0 + 1)
    y = 1;
  else
    y = std::cos(std::numbers::pi / 2 * (x0 + 1 - x)), y *= y;
  return std::sqrt(low ? 1 - y : y);
}

}  // namespace

SteerablePyramid steerable_pyramid(const Plane& image, int levels, int orientations,
                                   const std::vector<int>& wanted) {
  const double pi = std::numbers::pi;
  Grid g{image.width, image.height, {}, {}};
  const int cw = g.w / 2, ch = g.h / 2;
  g.log_rad.resize(image.v.size());
  g.angle.resize(image.v.size());
  for (int r = 0; r < g.h; ++r)
    for (int c = 0; c < g.w; ++c) {
      const double x = (c - cw) / (g.w / 2.0), y = (r - ch) / (g.h / 2.0);
      const std::size_t i = static_cast<std::size_t>(r) * g.w + c;
      g.angle[i] = std::atan2(y, x);
      // At DC the radius of its left neighbour, as buildSFpyr does, to keep log2 finite.
      const double rad = (r == ch && c == cw) ? 1.0 / (g.w / 2.0) : std::hypot(x, y);
      g.log_rad[i] = std::log2(rad);
    }
  Spectrum lo = shifted_dft(image);
  double x0 = -1;
  for (std::size_t i = 0; i < lo.size(); ++i) lo[i] *= transition(g.log_rad[i], x0, true);

  const int order = orientations - 1;
  double factorial_order = 1, factorial_2order = 1;
  for (int k = 2; k <= order; ++k) factorial_order *= k;
  for (int k = 2; k <= 2 * order; ++k) factorial_2order *= k;
  const double norm = std::sqrt(std::pow(2.0, 2 * order) * factorial_order * factorial_order /
                                (orientations * factorial_2order));
  // (−i)^order: makes each oriented band real.
  std::complex<double> phase = 1;
  for (int k = 0; k < order; ++k) phase *= std::complex<double>(0, -1);

  SteerablePyramid pyr;
  for (int level = 0; level < levels; ++level) {
    x0 -= 1;
    std::vector<Plane> bands(static_cast<std::size_t>(orientations));
    for (int b = 0; b < orientations; ++b) {
      if (!wanted.empty() && std::find(wanted.begin(), wanted.end(), b) == wanted.end()) continue;
      Spectrum band(lo.size());
      for (std::size_t i = 0; i < lo.size(); ++i) {
        const double hi = transition(g.log_rad[i], x0, false);
        const double c = std::cos(g.angle[i] - pi * b / orientations);
        double a = norm;
        for (int k = 0; k < order; ++k) a *= c;
        band[i] = phase * lo[i] * (a * hi);
      }
      bands[static_cast<std::size_t>(b)] = real_idft(band, g.w, g.h);
    }
    pyr.bands.push_back(std::move(bands));
    if (level + 1 == levels) break;
    // Keep the central half of the spectrum (the band below the new Nyquist limit).
    const int lw = (g.w + 1) / 2, lh = (g.h + 1) / 2;
    const int sx = g.w / 2 - lw / 2, sy = g.h / 2 - lh / 2;
    Grid next{lw, lh, std::vector<double>(static_cast<std::size_t>(lw) * lh),
              std::vector<double>(static_cast<std::size_t>(lw) * lh)};
    Spectrum next_lo(static_cast<std::size_t>(lw) * lh);
    for (int r = 0; r < lh; ++r)
      for (int c = 0; c < lw; ++c) {
        const std::size_t from = static_cast<std::size_t>(r + sy) * g.w + (c + sx);
        const std::size_t to = static_cast<std::size_t>(r) * lw + c;
        next.log_rad[to] = g.log_rad[from];
        next.angle[to] = g.angle[from];
        next_lo[to] = lo[from] * transition(g.log_rad[from], x0, true);
      }
    g = std::move(next);
    lo = std::move(next_lo);
  }
  return pyr;
}

}  // namespace percept::metrics::detail
