// Counting a co-occurrence matrix is one read-modify-write of a counter per pixel pair, and
// that (about one per cycle) is what bounds its speed. One increment of a triple
// (q(p), q(p + d1), q(p + d2)) counts a pair of d1, of d2 and of d2 − d1 at once: the three
// matrices are the triple table's marginals. Where d2 − d1 is also wanted (pass_plan.cpp finds
// such triangles), a third of the increments.
#include "triple_pass.hpp"

#include <algorithm>
#include <vector>

#include "pair_range.hpp"

namespace percept::metrics::detail {
namespace {

// 8-bit counters keep the table in L1; the rare wrap to 0 (once per 256 increments of one
// triple) adds its 256 pairs to the matrices at once. The codes are taken from four segments
// of the row in turn: a run of equal triples (a flat region) would otherwise chain increments
// of one counter through memory.
void tally(const std::uint16_t* code, std::size_t n, int bits, std::size_t g, std::uint8_t* table,
           std::uint64_t* m1, std::uint64_t* m2, std::uint64_t* m12) {
  const unsigned mask = (1u << bits) - 1;
  auto bump = [&](std::uint16_t c) {
    if (++table[c] == 0) [[unlikely]] {
      const std::size_t a = c >> (2 * bits), b1 = (c >> bits) & mask, b2 = c & mask;
      m1[a * g + b1] += 256;
      if (m2) m2[a * g + b2] += 256;
      if (m12) m12[b1 * g + b2] += 256;
    }
  };
  const std::size_t quarter = n / 4;
  const std::uint16_t* c0 = code;
  const std::uint16_t* c1 = c0 + quarter;
  const std::uint16_t* c2 = c1 + quarter;
  const std::uint16_t* c3 = c2 + quarter;
  for (std::size_t i = 0; i < quarter; ++i) {
    bump(c0[i]);
    bump(c1[i]);
    bump(c2[i]);
    bump(c3[i]);
  }
  for (std::size_t i = 4 * quarter; i < n; ++i) bump(code[i]);
}

// code = a·outer + b1·inner + b2 (3·bits ≤ 15: fits 16 bits). Products by powers of two in
// 16-bit lanes vectorise better than variable shifts (which widen to 32 bits); AVX2 where the
// CPU has it doubles the lanes of the x86-64 baseline.
#if defined(__GNUC__) && defined(__x86_64__) && !defined(__clang__)
__attribute__((target_clones("avx2", "default")))
#endif
void encode(const std::uint16_t* a, const std::uint16_t* b1, const std::uint16_t* b2,
            std::size_t n, std::uint16_t outer, std::uint16_t inner, std::uint16_t* code) {
  for (std::size_t x = 0; x < n; ++x)
    code[x] = static_cast<std::uint16_t>(a[x] * outer + b1[x] * inner + b2[x]);
}

// The pairs of `range` outside `inner`, counted one by one.
void count_outside(const std::uint16_t* q, int width, int levels, Displacement d,
                   const PairRange& range, const PairRange& inner, std::uint64_t* m) {
  auto row = [&](int y, int xa, int xb) {
    const std::uint16_t* a = q + static_cast<std::size_t>(y) * width;
    const std::uint16_t* b = q + static_cast<std::size_t>(y + d.dy) * width + d.dx;
    for (int x = xa; x < xb; ++x) ++m[static_cast<std::size_t>(a[x]) * levels + b[x]];
  };
  for (int y = range.y0; y < range.y1; ++y) {
    if (inner.empty() || y < inner.y0 || y >= inner.y1) {
      row(y, range.x0, range.x1);
    } else {
      row(y, range.x0, inner.x0);
      row(y, inner.x1, range.x1);
    }
  }
}

}  // namespace

int triple_bits(int levels) {
  int bits = 1;
  while ((1 << bits) < levels) ++bits;
  return bits;
}

bool triple_passes_pay(int levels, int width, int height) {
  if (levels > kMaxTripleLevels) return false;
  // A triangle pass costs an increment per pixel plus three sums over the table; counting its
  // three matrices directly costs three increments per pixel.
  const double table = static_cast<double>(std::size_t{1} << (3 * triple_bits(levels)));
  return static_cast<double>(width) * height >= 2 * table;
}

void count_triple_pass(const std::uint16_t* q, int width, int height, int levels, Displacement d1,
                       Displacement d2, std::uint64_t* m1, std::uint64_t* m2, std::uint64_t* m12) {
  const PairRange r1 = pair_range(width, height, d1), r2 = pair_range(width, height, d2);
  // Reference pixels with both neighbours inside: the triples.
  const PairRange both{std::max(r1.x0, r2.x0), std::min(r1.x1, r2.x1), std::max(r1.y0, r2.y0),
                       std::min(r1.y1, r2.y1)};
  const std::size_t g = static_cast<std::size_t>(levels);
  if (!both.empty()) {
    // Code (a, b1, b2) as bit fields, so that the rare carry decodes with shifts.
    const int bits = triple_bits(levels);
    // Per-thread scratch: fresh 32 KiB blocks each call made glibc trim and regrow its heap,
    // and the page faults cost more than counting a small image.
    thread_local std::vector<std::uint8_t> table;
    thread_local std::vector<std::uint16_t> code;
    table.assign(std::size_t{1} << (3 * bits), 0);
    const std::uint16_t inner = static_cast<std::uint16_t>(1u << bits);
    const std::uint16_t outer = static_cast<std::uint16_t>(1u << (2 * bits));
    const std::size_t n = static_cast<std::size_t>(both.x1 - both.x0);
    code.resize(n);
    for (int y = both.y0; y < both.y1; ++y) {
      const std::uint16_t* a = q + static_cast<std::size_t>(y) * width + both.x0;
      const std::uint16_t* b1 = q + static_cast<std::size_t>(y + d1.dy) * width + both.x0 + d1.dx;
      const std::uint16_t* b2 = q + static_cast<std::size_t>(y + d2.dy) * width + both.x0 + d2.dx;
      encode(a, b1, b2, n, outer, inner, code.data());
      tally(code.data(), n, bits, g, table.data(), m1, m2, m12);
    }
    // The marginals: table[a][b1][b2] summed over b2 (m1), b1 (m2) and a (m12).
    for (std::size_t i = 0; i < g; ++i)
      for (std::size_t j = 0; j < g; ++j) {
        const std::size_t base = (i << (2 * bits)) | (j << bits);
        std::uint64_t row = 0;
        for (std::size_t k = 0; k < g; ++k) {
          const std::uint64_t c = table[base + k];
          row += c;
          if (m2) m2[i * g + k] += c;
          if (m12) m12[j * g + k] += c;
        }
        m1[i * g + j] += row;
      }
  }
  count_outside(q, width, levels, d1, r1, both, m1);
  if (m2) count_outside(q, width, levels, d2, r2, both, m2);
  if (m12) {
    // The pairs (p + d1, p + d2) of the triples have their reference at p + d1.
    const Displacement d{d2.dx - d1.dx, d2.dy - d1.dy};
    const PairRange counted = both.empty() ? both
                                           : PairRange{both.x0 + d1.dx, both.x1 + d1.dx,
                                                       both.y0 + d1.dy, both.y1 + d1.dy};
    count_outside(q, width, levels, d, pair_range(width, height, d), counted, m12);
  }
}

}  // namespace percept::metrics::detail
