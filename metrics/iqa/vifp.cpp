// Pixel-domain visual information fidelity (Sheikh & Bovik 2006), following vifp_mscale.m.
#include <array>
#include <cmath>

#include "percept/metrics/iqa.hpp"
#include "plane.hpp"

namespace percept::metrics {

double vifp(const LumaImage& ref, const LumaImage& dist) {
  detail::check_pair(ref, dist, 41, "VIFP");
  constexpr double sigma_nsq = 2.0, eps = 1e-10;
  auto x = detail::to_plane(ref), y = detail::to_plane(dist);
  double num = 0, den = 0;
  for (int scale = 1; scale <= 4; ++scale) {
    const int n = (1 << (4 - scale + 1)) + 1;
    const auto window = detail::gaussian_kernel(n, n / 5.0);
    if (scale > 1) {
      x = detail::decimate(detail::filter_valid(x, window));
      y = detail::decimate(detail::filter_valid(y, window));
    }
    const auto sums = detail::windowed_sum<2>(x, y, window, [&](const detail::Moments& m) {
      double s1 = std::max(0.0, m.mxx - m.mx * m.mx);
      const double s2 = std::max(0.0, m.myy - m.my * m.my);
      const double s12 = m.mxy - m.mx * m.my;
      double g = s12 / (s1 + eps);
      double sv = s2 - g * s12;
      if (s1 < eps) {
        g = 0;
        sv = s2;
        s1 = 0;
      }
      if (s2 < eps) {
        g = 0;
        sv = 0;
      }
      if (g < 0) {
        sv = s2;
        g = 0;
      }
      if (sv <= eps) sv = eps;
      return std::array<double, 2>{std::log10(1 + g * g * s1 / (sv + sigma_nsq)),
                                   std::log10(1 + s1 / sigma_nsq)};
    });
    num += sums[0];
    den += sums[1];
  }
  return num / den;  // NaN for a flat reference (no information to preserve)
}

}  // namespace percept::metrics
