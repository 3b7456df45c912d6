#include "percept/metrics/glcm.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "../common/parallel.hpp"
#include "percept/core/errors.hpp"

namespace percept::metrics {
namespace {

void check_levels(int levels) {
  if (levels < 2 || levels > 65536)
    throw UsageError("the number of gray levels G must be between 2 and 65536, got " +
                     std::to_string(levels));
}

// The pixel pairs of one displacement: reference pixels x in [x0, x1), y in [y0, y1).
struct PairRange {
  int x0, x1, y0, y1;
  std::uint64_t count() const {
    return static_cast<std::uint64_t>(x1 - x0) * static_cast<std::uint64_t>(y1 - y0);
  }
};

PairRange pair_range(int width, int height, Displacement d) {
  PairRange r{std::max(0, -d.dx), std::min(width, width - d.dx), std::max(0, -d.dy),
              std::min(height, height - d.dy)};
  if (r.x1 <= r.x0 || r.y1 <= r.y0)
    throw UsageError("the displacement (dx = " + std::to_string(d.dx) +
                     ", dy = " + std::to_string(d.dy) + ") leaves no pixel pair inside a " +
                     std::to_string(width) + "×" + std::to_string(height) + " image");
  return r;
}

// Counting into several interleaved sub-histograms breaks the store-to-load dependency that a
// run of equal pairs (flat texture regions) creates on a single counter.
template <int Lanes>
void count_pairs(const std::uint16_t* q, int width, int levels, Displacement d, PairRange r,
                 std::vector<std::uint32_t>& lanes, std::vector<std::uint64_t>& out) {
  const std::size_t cells = static_cast<std::size_t>(levels) * levels;
  lanes.assign(cells * Lanes, 0);
  std::uint32_t* h = lanes.data();
  std::uint64_t in_lanes = 0;
  const int n = r.x1 - r.x0;
  auto flush = [&] {
    for (std::size_t c = 0; c < cells; ++c) {
      std::uint64_t s = 0;
      for (int l = 0; l < Lanes; ++l) s += h[c * Lanes + l];
      out[c] += s;
    }
    std::fill(lanes.begin(), lanes.end(), 0u);
    in_lanes = 0;
  };
  for (int y = r.y0; y < r.y1; ++y) {
    const std::uint16_t* a = q + static_cast<std::size_t>(y) * width + r.x0;
    const std::uint16_t* b = q + static_cast<std::size_t>(y + d.dy) * width + r.x0 + d.dx;
    int x = 0;
    for (; x + Lanes <= n; x += Lanes)
      for (int l = 0; l < Lanes; ++l)
        ++h[(static_cast<std::size_t>(a[x + l]) * levels + b[x + l]) * Lanes + l];
    for (; x < n; ++x) ++h[(static_cast<std::size_t>(a[x]) * levels + b[x]) * Lanes];
    in_lanes += static_cast<std::uint64_t>(n);
    // A 32-bit lane cannot overflow before 2^32 pairs have gone in.
    if (in_lanes > 0xF0000000ull - static_cast<std::uint64_t>(n)) flush();
  }
  flush();
}

Glcm count_one(const std::uint16_t* q, int width, int height, int levels, Displacement d,
               bool symmetric, std::vector<std::uint32_t>& scratch) {
  const PairRange r = pair_range(width, height, d);
  Glcm g;
  g.levels = levels;
  g.counts.assign(static_cast<std::size_t>(levels) * levels, 0);
  if (levels <= 128)
    count_pairs<4>(q, width, levels, d, r, scratch, g.counts);
  else
    count_pairs<1>(q, width, levels, d, r, scratch, g.counts);
  g.pairs = r.count();
  if (symmetric) {
    for (int i = 0; i < levels; ++i)
      for (int j = i; j < levels; ++j) {
        auto& a = g.counts[static_cast<std::size_t>(i) * levels + j];
        auto& b = g.counts[static_cast<std::size_t>(j) * levels + i];
        if (i == j) {
          a *= 2;
        } else {
          const auto s = a + b;
          a = s;
          b = s;
        }
      }
    g.pairs *= 2;
  }
  return g;
}

}  // namespace

std::vector<double> Glcm::normalised() const {
  std::vector<double> p(counts.size());
  const double n = static_cast<double>(pairs);
  for (std::size_t i = 0; i < counts.size(); ++i) p[i] = static_cast<double>(counts[i]) / n;
  return p;
}

std::vector<std::uint16_t> quantise(const LumaImage& image, int levels) {
  check_levels(levels);
  const double scale = levels / image.range();
  const double top = levels - 1;
  std::vector<std::uint16_t> q(image.pixels.size());
  for (std::size_t i = 0; i < q.size(); ++i) {
    const double level = std::floor(image.pixels[i] * scale);
    q[i] = static_cast<std::uint16_t>(std::clamp(level, 0.0, top));
  }
  return q;
}

Glcm glcm(const LumaImage& image, int levels, Displacement d, bool symmetric) {
  const auto q = quantise(image, levels);
  std::vector<std::uint32_t> scratch;
  return count_one(q.data(), image.width, image.height, levels, d, symmetric, scratch);
}

std::vector<Glcm> glcm_set(const std::vector<std::uint16_t>& quantised, int width, int height,
                           int levels, const std::vector<Displacement>& displacements,
                           bool symmetric, unsigned threads) {
  check_levels(levels);
  if (quantised.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height))
    throw UsageError("the quantised image does not hold width × height values");
  for (const auto& d : displacements) pair_range(width, height, d);  // fail before any work
  std::vector<Glcm> out(displacements.size());
  detail::parallel_for(displacements.size(), threads, [&](std::size_t k) {
    thread_local std::vector<std::uint32_t> scratch;
    out[k] =
        count_one(quantised.data(), width, height, levels, displacements[k], symmetric, scratch);
  });
  return out;
}

}  // namespace percept::metrics
