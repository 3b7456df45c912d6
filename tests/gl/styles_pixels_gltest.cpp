// The styles of appendix B, pixel by pixel: the real style shader is run on a 64×64 grid of known
// pattern layers and surfaces (plus a row of background), and every output pixel is compared
// with a CPU twin of the appendix's formulas written here from the thesis text (Listing B.1's
// erf threshold by std::erf, the x-toon map as the threshold with μ moving with shading, sampled
// bilinearly like a GL texture, alphaBlend / overlay / overlayAlpha verbatim).
#include <algorithm>
#include <array>
#include <cmath>
#include <functional>

#include <gtest/gtest.h>

#include "gl/objects.hpp"
#include "gl/readback.hpp"
#include "gl_scene_support.hpp"
#include "styles/style.hpp"

namespace percept::render {
namespace {

using Color = std::array<double, 3>;
constexpr int kW = 64, kH = 65;  // row 64 (GL) is background

struct Pixel {
  double p[4];     // pattern layers as the appendix sees them, p = 0.5 + n/6
  double diffuse;  // shading
  Color color;     // albedo
  bool background;
};

// Pattern values at the x-toon map's texel centres (256 columns), shading at its row centres.
Pixel input(int x, int y) {
  Pixel px;
  const int columns[4] = {4 * x + 2, (37 * x + 11 * y) % 256, (53 * x + 29 * y + 7) % 256,
                          (17 * x + 61 * y + 3) % 256};
  for (int l = 0; l < 4; ++l) px.p[l] = (columns[l] + 0.5) / 256;
  px.diffuse = (std::min(y, 63) + 0.5) / 64;
  px.color = {0.2 + 0.6 * x / 63.0, 0.9 - 0.5 * std::min(y, 63) / 63.0, 0.5};
  px.background = y == 64;
  return px;
}

double thr(double p, double sigma, double mu) { return (std::erf(sigma * (p - mu)) + 1) / 2; }

Color operator*(Color a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }
Color mul(Color a, Color b) { return {a[0] * b[0], a[1] * b[1], a[2] * b[2]}; }
Color add(Color a, Color b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
Color grey(double v) { return {v, v, v}; }
Color one_minus(Color a) { return {1 - a[0], 1 - a[1], 1 - a[2]}; }

Color alphaBlend(Color init, Color blend, double alpha) {
  return add(init * (1 - alpha), blend * alpha);
}
Color overlay(Color init, Color over, double factor) {
  return mul(init * factor, one_minus(mul(one_minus(init), one_minus(over))));
}
Color overlayAlpha(Color back, Color init, Color over, double factor, double alpha) {
  return add(back * (1 - alpha), mul(init * (alpha * factor),
                                     one_minus(mul(one_minus(init * alpha), one_minus(over)))));
}

// The x-toon map of `style` at (p, d): its 256×64 texels hold thr(p_i, σ, μ + range (0.5 − d_j))
// at the texel centres; GL samples them bilinearly, clamped at the edges.
double xtoon(const StyleSpec& s, double p, double d) {
  auto texel = [&](int i, int j) {
    i = std::clamp(i, 0, 255);
    j = std::clamp(j, 0, 63);
    return thr((i + 0.5) / 256, s.sigma, s.mu + s.tone_range * (0.5 - (j + 0.5) / 64));
  };
  const double u = p * 256 - 0.5, v = d * 64 - 0.5;
  const int i = static_cast<int>(std::floor(u)), j = static_cast<int>(std::floor(v));
  const double a = u - i, b = v - j;
  return (1 - b) * ((1 - a) * texel(i, j) + a * texel(i + 1, j)) +
         b * ((1 - a) * texel(i, j + 1) + a * texel(i + 1, j + 1));
}

const Color kBackground = {0.3, 0.6, 0.9};

// The appendix's formulas for one pixel (ink black, paper white unless the style says).
Color twin(const StyleSpec& s, const Pixel& px) {
  const double d = px.diffuse, *p = px.p;
  const Color c = px.color;
  auto strokes = [&](double v) {
    const Color paper = s.use_color ? c : Color{1, 1, 1};
    return add(Color{0, 0, 0} * (1 - v), paper * v);
  };
  Color out{};
  switch (s.kind) {
    case StyleKind::threshold:
      out = px.background ? kBackground : strokes(thr(p[0], s.sigma, s.mu));
      break;
    case StyleKind::xtoon:
    case StyleKind::stippling:
      out = px.background ? kBackground : strokes(xtoon(s, p[0], d));
      break;
    case StyleKind::cross_hatching:
      out = px.background ? kBackground : strokes(xtoon(s, p[0], d) * xtoon(s, p[1], d));
      break;
    case StyleKind::graphite:
    case StyleKind::chalk: {
      const double s1 = xtoon(s, (p[0] + p[2]) / 2, d), s2 = xtoon(s, (p[1] + p[2]) / 2, d);
      const double g = 1 - (1 - s1 * s2) * p[2];
      out = grey(s.kind == StyleKind::graphite ? g : 1 - g);
      if (px.background) out = grey(s.kind == StyleKind::graphite ? 0.8 : 0.0);
      break;
    }
    case StyleKind::color_strokes: {
      const Color background = {0.99, 0.96, 0.9};
      out = background;
      out = alphaBlend(out, overlay(c * 0.85, grey(p[0]), 1.2), thr(p[0], 25, 0.5));
      out = alphaBlend(out, overlay(c, grey(p[1]), 1.0), thr(p[1], 25, 0.5));
      if (px.background) out = background;
      break;
    }
    case StyleKind::ink_on_canvas:
      out = c;
      out = alphaBlend(out, overlay(c * 0.9, grey(p[2]), 1.0), thr(p[2], 25, 0.5));
      out = alphaBlend(out, overlay(c * 0.95, grey(p[1]), 1.0), thr(p[1], 25, 0.5));
      out = alphaBlend(out, overlay(c * 1.05, grey(p[0]), 1.0), thr(p[0], 25, 0.5));
      out = overlay(out, grey(p[3]), 1.2);
      if (px.background) out = {0.17, 0.1, 0.017};
      break;
    case StyleKind::painterly: {
      out = overlay(c, grey(p[2]), 0.7);
      const Color stroke1 = overlayAlpha(out, c * 0.8, grey(p[3]), 1.2, thr(p[0], 25, 0.5));
      out = overlayAlpha(stroke1, c * 0.9, grey(p[2]), 1.2, thr(p[1], 25, 0.5));
      if (px.background) out = {0.96, 0.78, 0.5};
      break;
    }
    case StyleKind::watercolor: {
      // Pigment density (Bousseau et al. 2006): C' = C − (C − C²)(density − 1).
      const double density = 1 + 0.6 * (p[0] - 0.5) + 0.4 * (p[1] - 0.5) + 0.6 * (1 - d);
      for (int k = 0; k < 3; ++k) {
        const double pigment = 0.2 + 0.8 * c[static_cast<std::size_t>(k)];
        out[static_cast<std::size_t>(k)] = pigment - (pigment - pigment * pigment) * (density - 1);
      }
      if (px.background) out = {1, 1, 1};
      break;
    }
    case StyleKind::collage: {
      const int tone = d < 0.4 ? 0 : (d < 0.75 ? 1 : 2);
      const double mu = tone == 0 ? 0.65 : (tone == 1 ? 0.5 : 0.35);
      out = px.background ? kBackground : strokes(thr(p[tone], s.sigma, mu));
      break;
    }
    case StyleKind::raw:
      break;
  }
  for (auto& v : out) v = std::clamp(v, 0.0, 1.0);
  return out;
}

// Runs the style shader over the grid; RGBA floats, GL rows (row 0 at the bottom).
std::vector<float> shade(const StyleSpec& style) {
  test::gl_context();
  std::vector<float> pattern(4 * kW * kH), surface(4 * kW * kH);
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const Pixel px = input(x, y);
      const auto k = static_cast<std::size_t>(4 * (y * kW + x));
      for (std::size_t l = 0; l < 4; ++l) pattern[k + l] = static_cast<float>(6 * (px.p[l] - 0.5));
      for (std::size_t l = 0; l < 3; ++l) surface[k + l] = static_cast<float>(px.color[l]);
      surface[k + 3] = px.background ? -1.0f : static_cast<float>(px.diffuse);
    }
  auto upload = [](const std::vector<float>& data) {
    auto t = gl::make_texture(GL_RGBA32F, kW, kH);
    glTextureSubImage2D(t.id(), 0, 0, 0, kW, kH, GL_RGBA, GL_FLOAT, data.data());
    return t;
  };
  const auto pattern_texture = upload(pattern), surface_texture = upload(surface);
  const auto target = gl::make_texture(GL_RGBA32F, kW, kH);
  const auto framebuffer = gl::make_framebuffer({target.id()}, 0);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer.id());
  glViewport(0, 0, kW, kH);
  StylePass pass(style);
  pass.draw(pattern_texture.id(), surface_texture.id(), Eigen::Vector3f(0.3f, 0.6f, 0.9f));
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  gl::check_error("styling the grid");
  auto top_first = gl::read_texture<float>(target.id(), kW, kH, 4);
  std::vector<float> out(top_first.size());
  for (int y = 0; y < kH; ++y)
    std::copy_n(top_first.begin() + 4 * (kH - 1 - y) * kW, 4 * kW, out.begin() + 4 * y * kW);
  return out;
}

// Largest |shader − twin| over the grid.
double largest_error(const StyleSpec& style) {
  const auto out = shade(style);
  double largest = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const Color expected = twin(style, input(x, y));
      for (std::size_t k = 0; k < 3; ++k)
        largest = std::max(
            largest, std::abs(out[static_cast<std::size_t>(4 * (y * kW + x)) + k] - expected[k]));
    }
  return largest;
}

StyleSpec style(StyleKind kind, double mu = 0.5, double sigma = 25, bool color = false) {
  StyleSpec s;
  s.kind = kind;
  s.mu = mu;
  s.sigma = sigma;
  s.use_color = color;
  return s;
}

// Direct erf thresholds: the shader's erf (Abramowitz & Stegun 7.1.26, |error| < 1.5e-7) in
// float. Through the x-toon map: GL's bilinear weights have 8 fractional bits on llvmpipe, so a
// sample between texels may be off by 1/512 of a texel step (< 1e-3 at σ = 25).
constexpr double kErf = 2e-6, kMap = 2e-3;

TEST(StylePixels, ThresholdIsTheErfSigmoid) {
  for (double mu : {0.3, 0.5, 0.7})
    for (double sigma : {2.0, 25.0, 200.0})
      EXPECT_LT(largest_error(style(StyleKind::threshold, mu, sigma)), kErf) << mu << " " << sigma;
}

TEST(StylePixels, XToonIsIndexedByShading) {
  for (double mu : {0.4, 0.6}) {
    EXPECT_LT(largest_error(style(StyleKind::xtoon, mu, 25)), kErf * 10) << mu;
    EXPECT_LT(largest_error(style(StyleKind::stippling, mu, 25)), kErf * 10) << mu;
  }
  // Darker shading, more ink: along a row of fixed pattern the output rises with the shading.
  const auto out = shade(style(StyleKind::xtoon, 0.5, 5));
  for (int x = 0; x < kW; x += 9)
    for (int y = 1; y < 64; ++y)
      EXPECT_GE(out[static_cast<std::size_t>(4 * (y * kW + x))],
                out[static_cast<std::size_t>(4 * ((y - 1) * kW + x))])
          << x << " " << y;
}

TEST(StylePixels, CrossHatchingIsTheProductOfTwoLayers) {
  EXPECT_LT(largest_error(style(StyleKind::cross_hatching)), kMap);
  EXPECT_LT(largest_error(style(StyleKind::cross_hatching, 0.5, 25, true)), kMap);
}

TEST(StylePixels, GraphiteAndChalk) {
  EXPECT_LT(largest_error(style(StyleKind::graphite)), kMap);
  EXPECT_LT(largest_error(style(StyleKind::chalk)), kMap);
}

TEST(StylePixels, CompositingStylesFollowAppendixB) {
  // alphaBlend + overlay (colour strokes, ink on canvas), overlayAlpha (painterly).
  EXPECT_LT(largest_error(style(StyleKind::color_strokes)), 1e-5);
  EXPECT_LT(largest_error(style(StyleKind::ink_on_canvas)), 1e-5);
  EXPECT_LT(largest_error(style(StyleKind::painterly)), 1e-5);
}

TEST(StylePixels, WatercolorPigmentDensity) {
  EXPECT_LT(largest_error(style(StyleKind::watercolor)), 1e-5);
}

TEST(StylePixels, CollagePicksALayerPerTone) {
  EXPECT_LT(largest_error(style(StyleKind::collage)), kErf);
}

}  // namespace
}  // namespace percept::render
