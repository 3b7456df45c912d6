// Fractalization: area minification against an independent exact-overlap reference, the
// anti-aliasing it buys, and the statistics the issue asks for (mean kept to ±0.5/255 by the
// linear blend; std = sqrt(Σ w_i² σ_i²) within 2 % on octaves that are nearly independent;
// the variance-preserving blend of Yu et al. keeps the original's std within ±2 %).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "percept/render/patterns/fractalize.hpp"
#include "percept/render/patterns/gabor_noise.hpp"
#include "percept/render/patterns/gallery.hpp"
#include "percept/render/patterns/image_io.hpp"
#include "percept/render/patterns/random.hpp"

namespace pt = percept::render::patterns;
constexpr double pi = std::numbers::pi;

namespace {

pt::Image random_image(int w, int h, std::uint64_t seed) {
  pt::Image image(w, h);
  pt::Rng rng(seed);
  for (float& v : image.pixels) v = static_cast<float>(rng.uniform());
  return image;
}

// Index of the extension: periodic, or mirrored (period 2n: 0..n-1 then n-1..0).
int extended(long long i, int n, pt::Addressing addressing) {
  const long long period = addressing == pt::Addressing::mirrored ? 2LL * n : n;
  long long m = i % period;
  if (m < 0) m += period;
  return static_cast<int>(m < n ? m : period - 1 - m);
}

// Reference minification written independently: each output pixel sums every source pixel of
// the extension with the area of its overlap with the footprint [f x, f x + f)².
pt::Image reference_minify(const pt::Image& t, double f, pt::Addressing addressing) {
  pt::Image out(t.width, t.height);
  for (int y = 0; y < t.height; ++y) {
    for (int x = 0; x < t.width; ++x) {
      const double x0 = f * x, x1 = f * (x + 1), y0 = f * y, y1 = f * (y + 1);
      double sum = 0.0;
      for (long long j = static_cast<long long>(std::floor(y0)); j < y1; ++j) {
        const double oy = std::min<double>(y1, j + 1) - std::max<double>(y0, j);
        if (oy <= 0) continue;
        for (long long i = static_cast<long long>(std::floor(x0)); i < x1; ++i) {
          const double ox = std::min<double>(x1, i + 1) - std::max<double>(x0, i);
          if (ox <= 0) continue;
          sum +=
              ox * oy * t.at(extended(i, t.width, addressing), extended(j, t.height, addressing));
        }
      }
      out.at(x, y) = static_cast<float>(sum / (f * f));
    }
  }
  return out;
}

double max_abs_diff(const pt::Image& a, const pt::Image& b) {
  double m = 0.0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i)
    m = std::max(m, static_cast<double>(std::abs(a.pixels[i] - b.pixels[i])));
  return m;
}

// Band-limited random-phase noise on the periodic tile: cosines at integer frequency vectors
// with radius in [k0, k1] cycles per tile. With k1 < 2 k0 the octaves T(x), T(2x), T(4x) occupy
// disjoint frequency bands, so they are uncorrelated over the tile (nearly independent).
pt::Image band_noise(int size, double k0, double k1, std::uint64_t seed, double mean = 0.5,
                     double amplitude = 0.05) {
  pt::Image image(size, size, 0.0f);
  std::vector<double> acc(image.pixels.size(), 0.0);
  pt::Rng rng(seed);
  const int kmax = static_cast<int>(std::ceil(k1));
  for (int ky = 0; ky <= kmax; ++ky) {
    for (int kx = -kmax; kx <= kmax; ++kx) {
      if (ky == 0 && kx <= 0) continue;  // one of each ±k pair
      const double r = std::hypot(kx, ky);
      if (r < k0 || r > k1) continue;
      const double phase = rng.uniform(0, 2 * pi);
      for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x)
          acc[y * size + x] += std::cos(2 * pi * (kx * (x + 0.5) + ky * (y + 0.5)) / size + phase);
    }
  }
  double sq = 0.0;
  for (double v : acc) sq += v * v;
  const double scale = amplitude / std::sqrt(sq / static_cast<double>(acc.size()));
  for (std::size_t i = 0; i < acc.size(); ++i)
    image.pixels[i] = static_cast<float>(mean + scale * acc[i]);
  return image;
}

double predicted_linear_std(const pt::Image& t, const pt::FractalizeOptions& o) {
  double s = 0.0;
  for (std::size_t i = 0; i < o.scales.size(); ++i) {
    const double sigma = pt::moments(pt::minify(t, o.scales[i], o.addressing)).stddev;
    s += o.weights[i] * o.weights[i] * sigma * sigma;
  }
  return std::sqrt(s);
}

}  // namespace

TEST(Minify, FactorOneIsIdentity) {
  const pt::Image t = random_image(37, 23, 1);
  EXPECT_EQ(max_abs_diff(pt::minify(t, 1.0, pt::Addressing::periodic), t), 0.0);
  EXPECT_EQ(max_abs_diff(pt::minify(t, 1.0, pt::Addressing::mirrored), t), 0.0);
}

TEST(Minify, MatchesExactOverlapReference) {
  const pt::Image t = random_image(45, 32, 2);
  for (pt::Addressing addressing : {pt::Addressing::periodic, pt::Addressing::mirrored}) {
    for (double f : {2.0, 4.0, 1.5, 2.7, 0.6, 8.0}) {
      EXPECT_LT(max_abs_diff(pt::minify(t, f, addressing), reference_minify(t, f, addressing)),
                2e-6)
          << "f = " << f;
    }
  }
}

TEST(Minify, PowerOfTwoIsTheTiledBlockAverage) {
  const pt::Image t = random_image(32, 32, 3);
  const pt::Image m = pt::minify(t, 2.0, pt::Addressing::periodic);
  for (int y = 0; y < 32; ++y) {
    for (int x = 0; x < 32; ++x) {
      const int sx = (2 * x) % 32, sy = (2 * y) % 32;
      const double block =
          (t.at(sx, sy) + t.at(sx + 1, sy) + t.at(sx, sy + 1) + t.at(sx + 1, sy + 1)) / 4.0;
      ASSERT_NEAR(m.at(x, y), block, 1e-6);
    }
  }
}

TEST(Minify, AreaAveragingDoesNotAliasThinHatches) {
  // One-pixel lines every 3 pixels: minified 4 times their frequency is above Nyquist. Point
  // sampling aliases them into a moiré of full contrast; the box filter of width 4 keeps only
  // its sidelobes (|sinc(4/3)| = 0.21, |sinc(8/3)| = 0.10 of the two harmonics).
  pt::Image t(96, 96, 1.0f);
  for (int y = 0; y < 96; ++y)
    for (int x = 0; x < 96; x += 3) t.at(x, y) = 0.0f;
  const double sigma = pt::moments(t).stddev;
  const double area = pt::moments(pt::minify(t, 4.0, pt::Addressing::periodic)).stddev;
  const double point =
      pt::moments(pt::minify(t, 4.0, pt::Addressing::periodic, pt::Minification::point)).stddev;
  EXPECT_GT(point, 0.9 * sigma);
  EXPECT_LT(area, 0.3 * sigma);
}

TEST(Fractalize, LinearKeepsTheMeanOfEveryGalleryTexture) {
  for (pt::MediumClass medium : pt::all_classes()) {
    for (int variant : {1, 2}) {
      const pt::Image t = pt::quantized(pt::make_medium({medium, variant, 128, 9}));
      const pt::Image f = pt::quantized(pt::fractalize(t, {}));
      EXPECT_NEAR(pt::moments(f).mean, pt::moments(t).mean, 0.5 / 255)
          << pt::class_name(medium) << " S" << variant;
    }
  }
}

TEST(Fractalize, LinearStdIsTheWeightedSumOfIndependentOctaves) {
  const pt::FractalizeOptions o;
  // Sub-octave band-limited noise (octaves in disjoint frequency bands).
  const pt::Image band = band_noise(256, 20, 36, 4, 0.5, 0.1);
  EXPECT_NEAR(pt::moments(pt::fractalize(band, o)).stddev / predicted_linear_std(band, o), 1.0,
              0.02);
  // Narrow-band anisotropic Gabor noise: its octaves are nearly independent too.
  pt::GaborParams p;
  p.frequency = 1.0 / 12;
  p.bandwidth = p.frequency / 6;
  p.orientation = 0.5;
  const pt::GaborNoise2D noise(p, 11, 512);
  const std::vector<double> values = noise.render_tile(512);
  pt::Image gabor(512, 512);
  const double sigma = std::sqrt(noise.variance());
  for (std::size_t i = 0; i < values.size(); ++i)
    gabor.pixels[i] = static_cast<float>(0.5 + 0.12 * values[i] / sigma);
  const double predicted = predicted_linear_std(gabor, o);
  EXPECT_NEAR(pt::moments(pt::fractalize(gabor, o)).stddev / predicted, 1.0, 0.02);
  // And the weighted sum is far from the naive Σ w_i σ_i, which assumes full correlation.
  EXPECT_LT(predicted, 0.8 * pt::moments(gabor).stddev);
}

TEST(Fractalize, VariancePreservingKeepsTheOriginalStd) {
  // Low band (≤ 11 cycles per tile): minifying by 4 barely attenuates it, so each octave keeps
  // the original σ, the premise of Yu et al.'s eq. 6.1.
  const pt::Image t = band_noise(512, 6, 11, 5, 0.45, 0.12);
  pt::FractalizeOptions o;
  o.blend = pt::Blend::variance_preserving;
  const pt::Moments in = pt::moments(t), out = pt::moments(pt::fractalize(t, o));
  EXPECT_NEAR(out.stddev / in.stddev, 1.0, 0.02);
  EXPECT_NEAR(out.mean, in.mean, 0.5 / 255);
  // The linear blend loses contrast on the same input: sqrt(Σ w²) = 0.62.
  o.blend = pt::Blend::linear;
  EXPECT_NEAR(pt::moments(pt::fractalize(t, o)).stddev / in.stddev, 0.624, 0.02);
}

TEST(Fractalize, MirroredRepeatHasNoSeamForANonTileableRamp) {
  // A horizontal ramp does not wrap; with mirrored repeat, T(2x) is the ramp then its mirror,
  // so the octave is continuous (no jump from 1 to 0 in the middle).
  pt::Image ramp(64, 8);
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 64; ++x) ramp.at(x, y) = static_cast<float>((x + 0.5) / 64);
  const pt::Image mirrored = pt::minify(ramp, 2.0, pt::Addressing::mirrored);
  const pt::Image periodic = pt::minify(ramp, 2.0, pt::Addressing::periodic);
  double jump_m = 0.0, jump_p = 0.0;
  for (int x = 0; x + 1 < 64; ++x) {
    jump_m =
        std::max(jump_m, static_cast<double>(std::abs(mirrored.at(x + 1, 0) - mirrored.at(x, 0))));
    jump_p =
        std::max(jump_p, static_cast<double>(std::abs(periodic.at(x + 1, 0) - periodic.at(x, 0))));
  }
  EXPECT_LT(jump_m, 0.04);
  EXPECT_GT(jump_p, 0.9);
}

TEST(Fractalize, RefusesInconsistentOptions) {
  const pt::Image t = random_image(8, 8, 6);
  pt::FractalizeOptions o;
  o.weights = {0.5, 0.5};
  EXPECT_THROW(pt::fractalize(t, o), std::invalid_argument);
  o.weights = {0.5, 0.3, 0.3};
  EXPECT_THROW(pt::fractalize(t, o), std::invalid_argument);
  o.weights = {0.5, 0.25, 0.25};
  o.scales = {1, -2, 4};
  EXPECT_THROW(pt::fractalize(t, o), std::invalid_argument);
  EXPECT_EQ(pt::blend_from_string("variance-preserving"), pt::Blend::variance_preserving);
  EXPECT_THROW(pt::blend_from_string("cubic"), std::invalid_argument);
}
