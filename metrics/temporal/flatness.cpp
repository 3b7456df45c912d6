// Flatness: how far the local statistics of the pattern in the image depart from those of the
// 2D reference pattern (docs/temporal-metrics.md §Flatness). Local frequency and orientation
// come from the structure tensor by normalised convolution inside the mask (so the background
// never enters a window); local ACE compares block GLCMs to the reference's.
#include <opencv2/imgproc.hpp>

#include "percept/metrics/glcm.hpp"
#include "percept/metrics/temporal.hpp"
#include "structure_tensor.hpp"

namespace percept::metrics::temporal {
namespace {

constexpr double kPi = 3.14159265358979323846;

cv::Mat blur(const cv::Mat& m, double sigma) {
  cv::Mat out;
  cv::GaussianBlur(m, out, cv::Size(0, 0), sigma, sigma, cv::BORDER_CONSTANT);
  return out;
}

cv::Mat erode_px(const cv::Mat& mask, int px) {
  if (px <= 0) return mask.clone();
  cv::Mat out;
  const auto kernel = cv::getStructuringElement(cv::MORPH_ELLIPSE, {2 * px + 1, 2 * px + 1});
  cv::erode(mask, out, kernel, {-1, -1}, 1, cv::BORDER_REPLICATE);
  return out;
}

std::vector<std::vector<double>> block_glcms(const cv::Mat& image, cv::Rect r, const Options& o) {
  GrayLevels q(static_cast<std::size_t>(r.area()));
  for (int y = 0; y < r.height; ++y)
    for (int x = 0; x < r.width; ++x) {
      const double v = image.at<float>(r.y + y, r.x + x);
      q[static_cast<std::size_t>(y) * r.width + x] = static_cast<std::uint16_t>(
          std::clamp(static_cast<int>(std::floor(v * o.ace_levels)), 0, o.ace_levels - 1));
    }
  const auto sets = glcm_set(q, r.width, r.height, o.ace_levels,
                             thesis_displacements(o.ace_tnx, o.ace_tny), false, 1);
  std::vector<std::vector<double>> out;
  for (const auto& g : sets) out.push_back(g.normalised());
  return out;
}

double ace_between(const std::vector<std::vector<double>>& a,
                   const std::vector<std::vector<double>>& b) {
  double sum = 0;
  for (std::size_t d = 0; d < a.size(); ++d)
    for (std::size_t k = 0; k < a[d].size(); ++k) sum += std::abs(a[d][k] - b[d][k]);
  return sum / static_cast<double>(a.size());
}

// Mean local ACE over the blocks that lie wholly inside the mask.
std::pair<double, int> local_ace(const cv::Mat& image, const cv::Mat& mask,
                                 const std::vector<std::vector<double>>& ref, const Options& o) {
  double sum = 0;
  int n = 0;
  for (int y = 0; y + o.ace_block <= image.rows; y += o.ace_block)
    for (int x = 0; x + o.ace_block <= image.cols; x += o.ace_block) {
      const cv::Rect r(x, y, o.ace_block, o.ace_block);
      if (cv::countNonZero(mask(r)) != r.area()) continue;
      sum += ace_between(block_glcms(image, r, o), ref);
      ++n;
    }
  return {n ? sum / n : NAN, n};
}

}  // namespace

LocalStats local_stats(const cv::Mat& image, const cv::Mat& mask, const Options& o) {
  // Mirrored at the image border (zeros would fake an edge); the mask handles object edges.
  cv::Mat smooth, gx, gy;
  cv::GaussianBlur(image, smooth, cv::Size(0, 0), o.sigma_d, o.sigma_d, cv::BORDER_REFLECT);
  cv::Sobel(smooth, gx, CV_32F, 1, 0, 1, 0.5);  // central differences
  cv::Sobel(smooth, gy, CV_32F, 0, 1, 1, 0.5);
  // Gradients only where the derivative stencil stays on the object.
  cv::Mat md;
  erode_px(mask, static_cast<int>(std::ceil(3 * o.sigma_d)) + 1).convertTo(md, CV_32F, 1 / 255.0);
  const cv::Mat w = blur(md, o.sigma_w) + 1e-12;
  auto mean = [&](const cv::Mat& q) -> cv::Mat { return blur(md.mul(q), o.sigma_w) / w; };
  const cv::Mat jxx = mean(gx.mul(gx)), jyy = mean(gy.mul(gy)), jxy = mean(gx.mul(gy));
  const cv::Mat mu = mean(smooth), var = mean(smooth.mul(smooth)) - mu.mul(mu);
  LocalStats s;
  s.frequency.create(image.size(), CV_32F);
  s.orientation.create(image.size(), CV_32F);
  s.coherence.create(image.size(), CV_32F);
  s.valid = cv::Mat::zeros(image.size(), CV_8U);
  for (int y = 0; y < image.rows; ++y)
    for (int x = 0; x < image.cols; ++x) {
      const double a = jxx.at<float>(y, x), b = jyy.at<float>(y, x), c = jxy.at<float>(y, x);
      const double v = var.at<float>(y, x), trace = a + b;
      s.frequency.at<float>(y, x) =
          static_cast<float>(std::sqrt(std::max(trace, 0.0) / std::max(v, 1e-30)) / (2 * kPi));
      s.orientation.at<float>(y, x) = static_cast<float>(0.5 * std::atan2(2 * c, a - b));
      s.coherence.at<float>(y, x) =
          static_cast<float>(trace > 0 ? std::sqrt((a - b) * (a - b) + 4 * c * c) / trace : 0.0);
      s.valid.at<std::uint8_t>(y, x) =
          mask.at<std::uint8_t>(y, x) && w.at<float>(y, x) >= 0.5 && v > 1e-8 && trace > 0 ? 255
                                                                                           : 0;
    }
  return s;
}

ReferenceStats reference_stats(const cv::Mat& reference, const Options& o) {
  const cv::Mat all(reference.size(), CV_8U, cv::Scalar(255));
  const auto s = local_stats(reference, all, o);
  std::vector<float> f;
  double cx = 0, cy = 0, c = 0;
  for (int y = 0; y < reference.rows; ++y)
    for (int x = 0; x < reference.cols; ++x) {
      if (!s.valid.at<std::uint8_t>(y, x)) continue;
      f.push_back(s.frequency.at<float>(y, x));
      const double k = s.coherence.at<float>(y, x), t = 2.0 * s.orientation.at<float>(y, x);
      cx += k * std::cos(t);
      cy += k * std::sin(t);
      c += k;
    }
  ReferenceStats r;
  if (f.empty()) return r;
  std::nth_element(f.begin(), f.begin() + static_cast<long>(f.size() / 2), f.end());
  r.frequency = f[f.size() / 2];
  r.orientation = 0.5 * std::atan2(cy, cx);
  r.anisotropy = c / static_cast<double>(f.size());
  const int side = std::min(reference.cols, reference.rows);
  r.glcms = block_glcms(reference, cv::Rect(0, 0, reference.cols, reference.rows), o);
  r.ace_floor = side >= o.ace_block ? local_ace(reference, all, r.glcms, o).first : NAN;
  return r;
}

FlatnessFrame flatness(const cv::Mat& frame, const cv::Mat& mask, const ReferenceStats& ref,
                       const Options& o) {
  const cv::Mat region = erode_px(mask, o.erode);
  const auto s = local_stats(frame, region, o);
  FlatnessFrame out;
  double n = 0;
  for (int y = 0; y < frame.rows; ++y)
    for (int x = 0; x < frame.cols; ++x) {
      if (!s.valid.at<std::uint8_t>(y, x)) continue;
      out.scale += std::abs(std::log2(s.frequency.at<float>(y, x) / ref.frequency));
      double d = std::fmod(std::abs(s.orientation.at<float>(y, x) - ref.orientation), kPi);
      out.orientation += std::min(d, kPi - d) * 180 / kPi;
      out.anisotropy += std::abs(s.coherence.at<float>(y, x) - ref.anisotropy);
      ++n;
    }
  if (n == 0) {
    out.scale = out.orientation = out.anisotropy = NAN;
  } else {
    out.scale /= n;
    out.orientation /= n;
    out.anisotropy /= n;
  }
  std::tie(out.ace, out.ace_blocks) = local_ace(frame, region, ref.glcms, o);
  return out;
}

}  // namespace percept::metrics::temporal
