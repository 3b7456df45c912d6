// Universal quality index (Wang & Bovik 2002), following img_qi.m.
#include <array>
#include <cmath>

#include "percept/metrics/iqa.hpp"
#include "plane.hpp"

namespace percept::metrics {

double uqi(const LumaImage& ref, const LumaImage& dist) {
  detail::check_pair(ref, dist, 8, "UQI");
  const std::vector<double> box(8, 1.0 / 8.0);
  const auto sums = detail::windowed_sum<1>(
      detail::to_plane(ref), detail::to_plane(dist), box, [](const detail::Moments& m) {
        const double vx = m.mxx - m.mx * m.mx, vy = m.myy - m.my * m.my;
        const double vxy = m.mxy - m.mx * m.my;
        const double means = m.mx * m.mx + m.my * m.my;
        // Variances below rounding level of the second moments count as 0 (a flat window):
        // img_qi.m tests exact zeros on integer sums.
        double variances = vx + vy;
        if (variances <= 1e-12 * (m.mxx + m.myy)) variances = 0;
        double q = 1;
        if (variances == 0 && means != 0)
          q = 2 * m.mx * m.my / means;
        else if (variances != 0 && means != 0)
          q = 4 * vxy * m.mx * m.my / (variances * means);
        return std::array<double, 1>{q};
      });
  const double n = static_cast<double>(ref.width - 7) * static_cast<double>(ref.height - 7);
  return sums[0] / n;
}

}  // namespace percept::metrics
