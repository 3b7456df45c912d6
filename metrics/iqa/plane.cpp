#include "plane.hpp"

#include <cmath>

#include "percept/core/errors.hpp"

namespace percept::metrics::detail {

Plane to_plane(const LumaImage& image) {
  return Plane{image.width, image.height, PlaneValues(image.pixels.begin(), image.pixels.end())};
}

std::vector<double> gaussian_kernel(int taps, double sigma) {
  std::vector<double> k(static_cast<std::size_t>(taps));
  const double centre = (taps - 1) / 2.0;
  double sum = 0;
  for (int i = 0; i < taps; ++i) {
    const double d = i - centre;
    k[i] = std::exp(-d * d / (2 * sigma * sigma));
    sum += k[i];
  }
  for (double& v : k) v /= sum;
  return k;
}

Plane filter_valid(const Plane& in, const std::vector<double>& k) {
  const int n = static_cast<int>(k.size());
  const int ow = in.width - n + 1, oh = in.height - n + 1;
  Plane h{ow, in.height, PlaneValues(static_cast<std::size_t>(ow) * in.height)};
  for (int r = 0; r < in.height; ++r) {
    const double* p = in.row(r);
    double* o = h.row(r);
    for (int c = 0; c < ow; ++c) {
      double s = 0;
      for (int t = 0; t < n; ++t) s += k[t] * p[c + t];
      o[c] = s;
    }
  }
  Plane out{ow, oh, PlaneValues(static_cast<std::size_t>(ow) * oh, 0.0)};
  for (int r = 0; r < oh; ++r) {
    double* o = out.row(r);
    for (int t = 0; t < n; ++t) {
      const double* p = h.row(r + t);
      for (int c = 0; c < ow; ++c) o[c] += k[t] * p[c];
    }
  }
  return out;
}

Plane decimate(const Plane& in) {
  const int ow = (in.width + 1) / 2, oh = (in.height + 1) / 2;
  Plane out{ow, oh, PlaneValues(static_cast<std::size_t>(ow) * oh)};
  for (int r = 0; r < oh; ++r)
    for (int c = 0; c < ow; ++c) out.row(r)[c] = in.row(2 * r)[2 * c];
  return out;
}

void check_pair(const LumaImage& ref, const LumaImage& dist, int min_side, const char* metric) {
  if (ref.width != dist.width || ref.height != dist.height)
    throw UsageError(std::string(metric) + " compares images of the same size, got " +
                     std::to_string(ref.width) + "×" + std::to_string(ref.height) + " and " +
                     std::to_string(dist.width) + "×" + std::to_string(dist.height));
  if (ref.width < min_side || ref.height < min_side)
    throw UsageError(std::string(metric) + " needs images of at least " + std::to_string(min_side) +
                     "×" + std::to_string(min_side) + ", got " + std::to_string(ref.width) + "×" +
                     std::to_string(ref.height));
}

}  // namespace percept::metrics::detail
