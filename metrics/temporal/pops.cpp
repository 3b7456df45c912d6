// Popping: block energies of the motion-compensated residual that are high in absolute terms
// and high against the same block's temporal median (docs/temporal-metrics.md §Popping).
#include <algorithm>
#include <functional>

#include "percept/metrics/temporal.hpp"

namespace percept::metrics::temporal {

std::vector<PopEvent> detect_pops(const std::vector<std::vector<double>>& e, int cols, int rows,
                                  bool loop, const Options& o,
                                  std::vector<std::vector<bool>>* pop_blocks) {
  const int n = static_cast<int>(e.size());
  std::vector<std::vector<bool>> pops(static_cast<std::size_t>(n),
                                      std::vector<bool>(static_cast<std::size_t>(cols * rows)));
  for (int t = 0; t < n; ++t)
    for (int k = 0; k < cols * rows; ++k) {
      const double v = e[t][k];
      if (!(v > o.pop_energy)) continue;  // NaN (invalid block) is never a pop
      std::vector<double> around;
      for (int d = -o.pop_window; d <= o.pop_window; ++d) {
        if (d == 0) continue;
        int u = t + d;
        if (loop) u = ((u % n) + n) % n;
        if (u < 0 || u >= n || u == t) continue;
        if (!std::isnan(e[u][k])) around.push_back(e[u][k]);
      }
      double median = 0;
      if (!around.empty()) {
        std::sort(around.begin(), around.end());
        const auto m = around.size();
        median = m % 2 ? around[m / 2] : 0.5 * (around[m / 2 - 1] + around[m / 2]);
      }
      pops[t][k] = v > o.pop_ratio * median;
    }
  std::vector<PopEvent> events;
  for (int t = 0; t < n; ++t) {
    std::vector<bool> seen(static_cast<std::size_t>(cols * rows));
    for (int k = 0; k < cols * rows; ++k) {
      if (!pops[t][k] || seen[k]) continue;
      PopEvent ev{t, (k % cols) * o.block + o.block / 2, (k / cols) * o.block + o.block / 2, 0};
      std::vector<int> stack{k};
      seen[k] = true;
      while (!stack.empty()) {  // 8-connected flood fill
        const int b = stack.back();
        stack.pop_back();
        ++ev.blocks;
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            const int x = b % cols + dx, y = b / cols + dy;
            if (x < 0 || y < 0 || x >= cols || y >= rows) continue;
            const int j = y * cols + x;
            if (pops[t][j] && !seen[j]) {
              seen[j] = true;
              stack.push_back(j);
            }
          }
      }
      events.push_back(ev);
    }
  }
  if (pop_blocks) *pop_blocks = std::move(pops);
  return events;
}

}  // namespace percept::metrics::temporal
