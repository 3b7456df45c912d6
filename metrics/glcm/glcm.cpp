#include "percept/metrics/glcm.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <utility>

#include "../common/parallel.hpp"
#include "pair_range.hpp"
#include "pass_plan.hpp"
#include "percept/core/errors.hpp"
#include "triple_pass.hpp"

namespace percept::metrics {
namespace {

void check_levels(int levels) {
  if (levels < 2 || levels > 65536)
    throw UsageError("the number of gray levels G must be between 2 and 65536, got " +
                     std::to_string(levels));
}

// The matrices are dense (G² 64-bit counts each): refuse sets that cannot fit in memory
// before allocating them.
void check_memory(int levels, std::size_t matrices) {
  const double bytes = static_cast<double>(levels) * levels * 8.0 * static_cast<double>(matrices);
  constexpr double limit = 4.0 * 1024 * 1024 * 1024;
  if (bytes > limit)
    throw UsageError(std::to_string(matrices) +
                     " co-occurrence matrices of G = " + std::to_string(levels) + " levels need " +
                     std::to_string(static_cast<long long>(bytes / (1024.0 * 1024 * 1024))) +
                     " GiB (more than 4 GiB); use fewer gray levels");
}

using detail::pair_range;

// One unit of work. G ≤ 32 on images of 256² and more: one pass of pass_plan.hpp over one
// image, through a triple table (triple_pass.cpp). Otherwise: the displacements of one image that
// share a row offset dy; all of them read the same two rows, so each reference pixel is loaded once
// and increments K different matrices in turn; consecutive increments of one matrix are K apart,
// which hides the store-to-load latency that runs of equal pairs (flat regions) would otherwise
// expose.
struct Task {
  std::size_t image;
  int dy;
  std::vector<std::size_t> members;  // indices into the displacement list
  bool triple_pass = false;          // members: first[, second[, between]] of a detail::Pass
};

// The thesis set's inner loop with compile-time G and K: matrices lie one after another, the
// K neighbours are consecutive columns, so every address is a register plus an immediate.
template <int L, int K, class Counter>
void fused_kernel(const std::uint32_t* ra, const std::uint16_t* b, int xa, int xb, Counter* local) {
  for (int x = xa; x < xb; ++x) {
    const std::uint32_t r = ra[x];
    const std::uint16_t* n = b + x;
    for (int k = 0; k < K; ++k) ++local[k * L * L + r + n[k]];
  }
}

template <int L, class Counter>
bool fused_levels(const std::uint32_t* ra, const std::uint16_t* b, int xa, int xb, int k_count,
                  Counter* local) {
  switch (k_count) {
    case 9:
      fused_kernel<L, 9>(ra, b, xa, xb, local);
      return true;
    case 4:
      fused_kernel<L, 4>(ra, b, xa, xb, local);
      return true;
    default:
      return false;
  }
}

// True when the fast kernel applied: consecutive dx and a G and K it is compiled for.
template <class Counter>
bool fused(const std::uint32_t* ra, const std::uint16_t* b, int xa, int xb, int levels,
           const std::vector<Displacement>& d, Counter* local) {
  for (std::size_t k = 1; k < d.size(); ++k)
    if (d[k].dx != d[0].dx + static_cast<int>(k)) return false;
  const std::uint16_t* n = b + d[0].dx;
  const int k_count = static_cast<int>(d.size());
  // G = 64: the common choice above the triple passes' G ≤ 32.
  return levels == 64 && fused_levels<64>(ra, n, xa, xb, k_count, local);
}

template <class Counter>
void count_family(const std::uint16_t* q, int width, int height, int levels,
                  const std::vector<Displacement>& all, const Task& task, std::vector<Glcm>& out) {
  const std::size_t cells = static_cast<std::size_t>(levels) * levels;
  const std::size_t k_count = task.members.size();
  std::vector<Displacement> d;
  for (auto m : task.members) d.push_back(all[m]);
  int dx_min = d[0].dx, dx_max = d[0].dx;
  for (const auto& v : d) dx_min = std::min(dx_min, v.dx), dx_max = std::max(dx_max, v.dx);
  const int dy = task.dy;
  const int y0 = std::max(0, -dy), y1 = std::min(height, height - dy);
  // Columns where every member's neighbour is inside; the edges go member by member.
  const int xa = std::max(0, -dx_min), xb = std::min(width, width - dx_max);

  std::vector<Counter> local(cells * k_count, 0);
  const std::uint64_t limit = static_cast<std::uint64_t>(static_cast<Counter>(~Counter{0}));
  const std::uint64_t rows_per_flush =
      std::max<std::uint64_t>(1, limit / static_cast<std::uint64_t>(width));
  std::vector<std::uint32_t> premultiplied(static_cast<std::size_t>(width));
  auto flush = [&] {
    for (std::size_t k = 0; k < k_count; ++k) {
      auto& counts = out[task.members[k]].counts;
      const Counter* src = local.data() + k * cells;
      for (std::size_t c = 0; c < cells; ++c) counts[c] += src[c];
    }
    std::fill(local.begin(), local.end(), Counter{0});
  };
  std::vector<Counter*> mat(k_count);
  std::vector<int> off(k_count);
  for (std::size_t k = 0; k < k_count; ++k) {
    mat[k] = local.data() + k * cells;
    off[k] = d[k].dx;
  }
  std::uint64_t rows = 0;
  for (int y = y0; y < y1; ++y) {
    const std::uint16_t* a = q + static_cast<std::size_t>(y) * width;
    const std::uint16_t* b = q + static_cast<std::size_t>(y + dy) * width;
    for (int x = 0; x < width; ++x) premultiplied[x] = static_cast<std::uint32_t>(a[x]) * levels;
    const std::uint32_t* ra = premultiplied.data();
    // Edges: columns outside [xa, xb) for members whose neighbour is still inside.
    for (std::size_t k = 0; k < k_count; ++k) {
      const int lo = std::max(0, -off[k]), hi = std::min(width, width - off[k]);
      for (int x = lo; x < std::min(hi, xa); ++x) ++mat[k][ra[x] + b[x + off[k]]];
      for (int x = std::max(lo, xb); x < hi; ++x) ++mat[k][ra[x] + b[x + off[k]]];
    }
    if (!fused(ra, b, xa, xb, levels, d, local.data()))
      for (int x = xa; x < xb; ++x) {
        const std::uint32_t r = ra[x];
        for (std::size_t k = 0; k < k_count; ++k) ++mat[k][r + b[x + off[k]]];
      }
    if (++rows == rows_per_flush) {
      flush();
      rows = 0;
    }
  }
  flush();
}

void symmetrise(Glcm& g) {
  const std::size_t n = static_cast<std::size_t>(g.levels);
  for (std::size_t i = 0; i < n; ++i) {
    g.counts[i * n + i] *= 2;
    for (std::size_t j = i + 1; j < n; ++j) {
      const auto s = g.counts[i * n + j] + g.counts[j * n + i];
      g.counts[i * n + j] = s;
      g.counts[j * n + i] = s;
    }
  }
  g.pairs *= 2;
}

}  // namespace

std::vector<double> Glcm::normalised() const {
  std::vector<double> p(counts.size());
  const double n = static_cast<double>(pairs);
  for (std::size_t i = 0; i < counts.size(); ++i) p[i] = static_cast<double>(counts[i]) / n;
  return p;
}

GrayLevels quantise(const LumaImage& image, int levels) {
  check_levels(levels);
  const double scale = levels / image.range();
  const double top = levels - 1;
  GrayLevels q(image.pixels.size());  // first written (and touched) by the threads below
  // floor(v·scale) clamped to [0, G−1]: clamping first makes the conversion a truncation of a
  // non-negative value, which is the floor (and vectorises).
  constexpr std::size_t chunk = 1 << 16;
  detail::parallel_for((q.size() + chunk - 1) / chunk, 0, [&](std::size_t c) {
    const std::size_t end = std::min(q.size(), (c + 1) * chunk);
    for (std::size_t i = c * chunk; i < end; ++i)
      q[i] = static_cast<std::uint16_t>(std::clamp(image.pixels[i] * scale, 0.0, top));
  });
  return q;
}

std::vector<std::vector<Glcm>> glcm_sets(const std::vector<QuantisedImage>& images, int levels,
                                         const std::vector<Displacement>& displacements,
                                         bool symmetric, unsigned threads) {
  check_levels(levels);
  check_memory(levels, images.size() * displacements.size());
  const std::size_t cells = static_cast<std::size_t>(levels) * levels;
  std::vector<std::vector<Glcm>> out(images.size());
  std::vector<Task> tasks;
  std::vector<detail::Pass> plan;
  for (std::size_t i = 0; i < images.size(); ++i) {
    const auto& img = images[i];
    if (!img.levels || img.levels->size() != static_cast<std::size_t>(img.width) * img.height)
      throw UsageError("the quantised image does not hold width × height values");
    out[i].resize(displacements.size());
    for (std::size_t k = 0; k < displacements.size(); ++k) {
      const auto r = pair_range(img.width, img.height, displacements[k]);  // fail before work
      out[i][k].levels = levels;
      out[i][k].pairs = r.count();
      out[i][k].counts.assign(cells, 0);
    }
    if (detail::triple_passes_pay(levels, img.width, img.height)) {
      if (plan.empty()) plan = detail::plan_passes(displacements);
      for (const auto& p : plan) {
        Task task{i, 0, {p.first}, true};
        for (std::size_t k : {p.second, p.between})  // `between` only with `second`
          if (k != detail::Pass::none) task.members.push_back(k);
        tasks.push_back(std::move(task));
      }
      continue;
    }
    std::map<int, std::vector<std::size_t>> by_dy;
    for (std::size_t k = 0; k < displacements.size(); ++k) by_dy[displacements[k].dy].push_back(k);
    // At most 9 matrices per task keeps a task's counters in L1/L2 up to G = 64.
    for (auto& [dy, members] : by_dy)
      for (std::size_t s = 0; s < members.size(); s += 9)
        tasks.push_back(
            {i, dy,
             std::vector<std::size_t>(
                 members.begin() + static_cast<std::ptrdiff_t>(s),
                 members.begin() + static_cast<std::ptrdiff_t>(std::min(members.size(), s + 9)))});
  }
  // Largest tasks first, so the last one to start is small.
  std::stable_sort(tasks.begin(), tasks.end(), [](const Task& a, const Task& b) {
    return a.members.size() > b.members.size();
  });
  detail::parallel_for(tasks.size(), threads, [&](std::size_t t) {
    const auto& task = tasks[t];
    const auto& img = images[task.image];
    if (task.triple_pass) {
      auto& set = out[task.image];
      const auto& m = task.members;
      const auto d2 = displacements[m.size() > 1 ? m[1] : m[0]];
      detail::count_triple_pass(img.levels->data(), img.width, img.height, levels,
                                displacements[m[0]], d2, set[m[0]].counts.data(),
                                m.size() > 1 ? set[m[1]].counts.data() : nullptr,
                                m.size() > 2 ? set[m[2]].counts.data() : nullptr);
    } else if (levels <= 64 && img.width <= 65535)
      count_family<std::uint16_t>(img.levels->data(), img.width, img.height, levels, displacements,
                                  task, out[task.image]);
    else
      count_family<std::uint32_t>(img.levels->data(), img.width, img.height, levels, displacements,
                                  task, out[task.image]);
  });
  if (symmetric)
    for (auto& set : out)
      for (auto& g : set) symmetrise(g);
  return out;
}

std::vector<Glcm> glcm_set(const GrayLevels& quantised, int width, int height, int levels,
                           const std::vector<Displacement>& displacements, bool symmetric,
                           unsigned threads) {
  auto sets = glcm_sets({{&quantised, width, height}}, levels, displacements, symmetric, threads);
  return std::move(sets[0]);  // not a copy of every matrix
}

Glcm glcm(const LumaImage& image, int levels, Displacement d, bool symmetric) {
  const auto q = quantise(image, levels);
  return glcm_set(q, image.width, image.height, levels, {d}, symmetric, 1)[0];
}

}  // namespace percept::metrics
