#pragma once
// Helpers of the method and style GL tests: one context per process, scenes from JSON, the raw
// pattern read back from the "raw" style (16-bit: n = 8 (v − 0.5)), warping frame t+1 into t,
// and the spectral centroid of a crop (OpenCV's DFT).
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "gl_scene_support.hpp"
#include "percept/render/frame_renderer.hpp"

namespace percept::render::methods_test {

using test::gl_context;  // one context per process, shared with the core GL tests
using test::scene_from;

// The raw pattern (first layer) of method 0: n per pixel, rows top first.
inline std::vector<double> raw_pattern(const FrameRenderer& renderer) {
  const Image image = renderer.read_color(0);
  EXPECT_EQ(image.bits, 16);
  std::vector<double> n(static_cast<std::size_t>(image.width) *
                        static_cast<std::size_t>(image.height));
  for (std::size_t i = 0; i < n.size(); ++i) n[i] = 8.0 * (image.data16[4 * i] / 65535.0 - 0.5);
  return n;
}

struct Frame {
  std::vector<double> pattern;
  GBufferImages gbuffer;
};
inline Frame render_frame(FrameRenderer& renderer, double t) {
  renderer.render(t);
  return {raw_pattern(renderer), renderer.read_gbuffer({Buffer::object_id, Buffer::motion_next})};
}

// RMS (in units of the pattern's standard deviation, 1) between frame a and frame b warped back
// along a's next-frame motion, over pixels visible in both whose landing 2x2 neighbourhood lies
// on the same object, `margin` pixels inside the image; only object `only` when it is not 0.
inline double warp_rms(const Frame& a, const Frame& b, int margin = 2, std::uint32_t only = 0) {
  const int w = a.gbuffer.width, h = a.gbuffer.height;
  double sum = 0;
  std::size_t count = 0;
  for (int y = margin; y < h - margin; ++y)
    for (int x = margin; x < w - margin; ++x) {
      const auto i = a.gbuffer.index(x, y);
      const auto id = a.gbuffer.object_id[i];
      if (id == 0 || (only != 0 && id != only) || a.gbuffer.motion_next[3 * i + 2] < 0.5f) continue;
      const double fx = x + a.gbuffer.motion_next[3 * i], fy = y + a.gbuffer.motion_next[3 * i + 1];
      const int x0 = static_cast<int>(std::floor(fx)), y0 = static_cast<int>(std::floor(fy));
      if (x0 < margin || y0 < margin || x0 + 1 >= w - margin || y0 + 1 >= h - margin) continue;
      bool same = true;
      for (int k = 0; k < 4; ++k)
        same = same && b.gbuffer.object_id[b.gbuffer.index(x0 + (k & 1), y0 + (k >> 1))] == id;
      if (!same) continue;
      const double ax = fx - x0, ay = fy - y0;
      auto at = [&](int xx, int yy) { return b.pattern[b.gbuffer.index(xx, yy)]; };
      const double there = (1 - ay) * ((1 - ax) * at(x0, y0) + ax * at(x0 + 1, y0)) +
                           ay * ((1 - ax) * at(x0, y0 + 1) + ax * at(x0 + 1, y0 + 1));
      sum += (a.pattern[i] - there) * (a.pattern[i] - there);
      ++count;
    }
  EXPECT_GT(count, 200u) << "too few pixels to compare";
  return std::sqrt(sum / static_cast<double>(std::max<std::size_t>(count, 1)));
}

// Mean radial frequency (cycles per pixel) of the power spectrum of a size×size crop centred in
// the image (mean removed, Hann window against edge leakage), and the crop's variance.
struct Spectrum {
  double centroid = 0, variance = 0;
};
inline Spectrum spectrum(const std::vector<double>& image, int width, int height, int size) {
  cv::Mat crop(size, size, CV_64F);
  const int x0 = (width - size) / 2, y0 = (height - size) / 2;
  double mean = 0;
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      crop.at<double>(y, x) = image[static_cast<std::size_t>((y0 + y) * width + x0 + x)];
      mean += crop.at<double>(y, x) / (size * size);
    }
  Spectrum s;
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      crop.at<double>(y, x) -= mean;
      s.variance += crop.at<double>(y, x) * crop.at<double>(y, x) / (size * size);
    }
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x)
      crop.at<double>(y, x) *=
          std::sin(M_PI * (x + 0.5) / size) * std::sin(M_PI * (x + 0.5) / size) *
          std::sin(M_PI * (y + 0.5) / size) * std::sin(M_PI * (y + 0.5) / size);
  cv::Mat spectrum;
  cv::dft(crop, spectrum, cv::DFT_COMPLEX_OUTPUT);
  double power = 0, weighted = 0;
  for (int v = 0; v < size; ++v)
    for (int u = 0; u < size; ++u) {
      const auto c = spectrum.at<cv::Vec2d>(v, u);
      const double p = c[0] * c[0] + c[1] * c[1];
      const double fu = (u <= size / 2 ? u : u - size) / static_cast<double>(size);
      const double fv = (v <= size / 2 ? v : v - size) / static_cast<double>(size);
      power += p;
      weighted += p * std::hypot(fu, fv);
    }
  s.centroid = power > 0 ? weighted / power : 0;
  return s;
}

// Dominant orientation (radians mod π, image x right, y down) of the DFT of a width × height
// image (cv::dft's complex output): half the angle of the power-weighted mean of e^(2iφ) over
// the frequencies at least `min_frequency` cycles per pixel from DC (DC always left out).
inline double spectrum_orientation(const cv::Mat& spectrum, double min_frequency = 0) {
  const int w = spectrum.cols, h = spectrum.rows;
  double c = 0, s = 0;
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      const double fu = (u <= w / 2 ? u : u - w) / static_cast<double>(w);
      const double fv = (v <= h / 2 ? v : v - h) / static_cast<double>(h);
      if ((fu == 0 && fv == 0) || std::hypot(fu, fv) < min_frequency) continue;
      const auto z = spectrum.at<cv::Vec2d>(v, u);
      const double p = z[0] * z[0] + z[1] * z[1], a = 2 * std::atan2(fv, fu);
      c += p * std::cos(a);
      s += p * std::sin(a);
    }
  return 0.5 * std::atan2(s, c);
}

}  // namespace percept::render::methods_test
