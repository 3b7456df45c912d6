// PSNR, SNR and MSE: sums in long double so identical inputs give exactly 0 error.
#include <cmath>
#include <limits>

#include "percept/metrics/iqa.hpp"
#include "plane.hpp"

namespace percept::metrics {

double mse(const LumaImage& ref, const LumaImage& dist) {
  detail::check_pair(ref, dist, 1, "MSE");
  long double sum = 0;
  for (std::size_t i = 0; i < ref.size(); ++i) {
    const long double d = static_cast<long double>(ref.pixels[i]) - dist.pixels[i];
    sum += d * d;
  }
  return static_cast<double>(sum / static_cast<long double>(ref.size()));
}

double psnr(const LumaImage& ref, const LumaImage& dist) {
  detail::check_pair(ref, dist, 1, "PSNR");
  const double e = mse(ref, dist);
  if (e == 0) return std::numeric_limits<double>::infinity();
  const double l = ref.peak();
  return 10.0 * std::log10(l * l / e);
}

double snr(const LumaImage& ref, const LumaImage& dist) {
  detail::check_pair(ref, dist, 1, "SNR");
  long double signal = 0, noise = 0;
  for (std::size_t i = 0; i < ref.size(); ++i) {
    const long double r = ref.pixels[i];
    const long double d = r - dist.pixels[i];
    signal += r * r;
    noise += d * d;
  }
  if (noise == 0) return std::numeric_limits<double>::infinity();
  if (signal == 0) return -std::numeric_limits<double>::infinity();
  return 10.0 * std::log10(static_cast<double>(signal / noise));
}

}  // namespace percept::metrics
