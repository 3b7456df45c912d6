#include "percept/render/patterns/tileability.hpp"

#include <algorithm>

namespace percept::render::patterns {

SeamStatistics seam_statistics(const Image& image, bool columns) {
  SeamStatistics s;
  const int n = columns ? image.width : image.height;
  const int m = columns ? image.height : image.width;
  if (n < 3 || m < 1) return s;
  std::vector<double> energy(n);  // energy[k]: pair (k, k+1 mod n)
  for (int k = 0; k < n; ++k) {
    double sum = 0.0;
    for (int t = 0; t < m; ++t) {
      const double a = columns ? image.at(k, t) : image.at(t, k);
      const double b = columns ? image.at((k + 1) % n, t) : image.at(t, (k + 1) % n);
      sum += (a - b) * (a - b);
    }
    energy[k] = sum / m;
  }
  s.seam = energy[n - 1];
  std::vector<double> interior(energy.begin(), energy.end() - 1);
  std::sort(interior.begin(), interior.end());
  s.interior_median = interior[interior.size() / 2];
  s.interior_max = interior.back();
  s.interior_p99 =
      interior[static_cast<std::size_t>(0.99 * static_cast<double>(interior.size() - 1))];
  return s;
}

bool looks_tileable(const Image& image) {
  const SeamStatistics c = seam_statistics(image, true), r = seam_statistics(image, false);
  return c.seam <= c.interior_max && r.seam <= r.interior_max;
}

}  // namespace percept::render::patterns
