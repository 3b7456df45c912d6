#include "pass_plan.hpp"

#include <algorithm>
#include <cstdint>
#include <functional>
#include <unordered_map>

namespace percept::metrics::detail {
namespace {

struct Triangle {
  std::size_t u, v, sum;  // set[sum] = set[u] + set[v]
};

std::vector<Triangle> all_triangles(const std::vector<Displacement>& set) {
  auto key = [](int dx, int dy) {
    return (static_cast<std::int64_t>(dx) << 32) ^ static_cast<std::uint32_t>(dy);
  };
  std::unordered_map<std::int64_t, std::vector<std::size_t>> where;
  for (std::size_t k = 0; k < set.size(); ++k) where[key(set[k].dx, set[k].dy)].push_back(k);
  std::vector<Triangle> out;
  for (std::size_t u = 0; u < set.size(); ++u)
    for (std::size_t v = u + 1; v < set.size(); ++v) {
      const auto it = where.find(key(set[u].dx + set[v].dx, set[u].dy + set[v].dy));
      if (it == where.end()) continue;
      for (std::size_t s : it->second)
        if (s != u && s != v) {
          out.push_back({u, v, s});
          break;
        }
    }
  return out;
}

// Disjoint triangles taken in turn, those whose displacements lie in the fewest triangles
// first.
std::vector<std::size_t> greedy_triangles(const std::vector<Triangle>& triangles,
                                          const std::vector<std::vector<std::size_t>>& touching) {
  auto degree = [&](const Triangle& t) {
    return touching[t.u].size() + touching[t.v].size() + touching[t.sum].size();
  };
  std::vector<std::size_t> order(triangles.size());
  for (std::size_t t = 0; t < order.size(); ++t) order[t] = t;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return degree(triangles[a]) < degree(triangles[b]);
  });
  std::vector<char> used(touching.size(), 0);
  std::vector<std::size_t> chosen;
  for (std::size_t t : order) {
    const auto& tr = triangles[t];
    if (used[tr.u] || used[tr.v] || used[tr.sum]) continue;
    used[tr.u] = used[tr.v] = used[tr.sum] = 1;
    chosen.push_back(t);
  }
  return chosen;
}

// Maximum set of disjoint triangles: the greedy choice, improved by an exact-cover search
// (branch on the free displacement with the fewest free triangles, or leave it out) that
// stops after a fixed amount of work (≈ 1 ms), so that large sets stay fast and the plan does
// not depend on timing. The thesis set (4, 4) is covered perfectly (13 triangles) at once.
std::vector<Triangle> disjoint_triangles(std::size_t n, const std::vector<Triangle>& triangles) {
  std::vector<std::vector<std::size_t>> touching(n);
  for (std::size_t t = 0; t < triangles.size(); ++t)
    for (std::size_t d : {triangles[t].u, triangles[t].v, triangles[t].sum})
      touching[d].push_back(t);
  std::vector<char> free_(n, 1);
  std::vector<std::size_t> chosen, best = greedy_triangles(triangles, touching);
  std::size_t work = 0, remaining = n;
  constexpr std::size_t kWorkBudget = std::size_t{1} << 19;
  auto is_free = [&](const Triangle& t) { return free_[t.u] && free_[t.v] && free_[t.sum]; };
  auto set_free = [&](const Triangle& t, char f) { free_[t.u] = free_[t.v] = free_[t.sum] = f; };
  std::function<bool()> search = [&]() -> bool {
    if (chosen.size() > best.size()) best = chosen;
    if (best.size() == n / 3) return true;  // perfect: stop
    if (work > kWorkBudget || chosen.size() + remaining / 3 <= best.size()) return false;
    std::size_t pick = n, pick_options = SIZE_MAX;
    for (std::size_t d = 0; d < n; ++d) {
      if (!free_[d]) continue;
      work += touching[d].size() + 1;
      std::size_t options = 0;
      for (std::size_t t : touching[d]) options += is_free(triangles[t]);
      if (options < pick_options) pick = d, pick_options = options;
    }
    if (pick == n) return false;
    for (std::size_t t : touching[pick]) {
      if (!is_free(triangles[t])) continue;
      set_free(triangles[t], 0);
      chosen.push_back(t);
      remaining -= 3;
      const bool done = search();
      remaining += 3;
      chosen.pop_back();
      set_free(triangles[t], 1);
      if (done) return true;
    }
    free_[pick] = 0;  // or no triangle covers `pick`
    --remaining;
    const bool done = search();
    ++remaining;
    free_[pick] = 1;
    return done;
  };
  search();
  std::vector<Triangle> out;
  for (std::size_t t : best) out.push_back(triangles[t]);
  return out;
}

}  // namespace

std::vector<Pass> plan_passes(const std::vector<Displacement>& set) {
  std::vector<Pass> passes;
  std::vector<char> covered(set.size(), 0);
  for (const auto& t : disjoint_triangles(set.size(), all_triangles(set))) {
    passes.push_back({t.u, t.sum, t.v});  // neighbours p + u and p + u + v: v between them
    covered[t.u] = covered[t.v] = covered[t.sum] = 1;
  }
  std::vector<std::size_t> rest;
  for (std::size_t k = 0; k < set.size(); ++k)
    if (!covered[k]) rest.push_back(k);
  // Neighbours in (dy, dx) order share most of their rows and columns.
  std::stable_sort(rest.begin(), rest.end(), [&](std::size_t a, std::size_t b) {
    return set[a].dy != set[b].dy ? set[a].dy < set[b].dy : set[a].dx < set[b].dx;
  });
  for (std::size_t s = 0; s < rest.size(); s += 2)
    passes.push_back({rest[s], s + 1 < rest.size() ? rest[s + 1] : Pass::none, Pass::none});
  return passes;
}

}  // namespace percept::metrics::detail
