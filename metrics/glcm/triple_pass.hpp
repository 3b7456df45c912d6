#pragma once
// Up to three co-occurrence matrices counted in one pass over a table of (reference,
// neighbour 1, neighbour 2) triples.
#include <cstdint>

#include "percept/metrics/glcm.hpp"

namespace percept::metrics::detail {

// The table of 8-bit counters (2^(3·bits) of them, bits = ⌈log2 G⌉) fits in L1 up to G = 32
// (32 KiB).
constexpr int kMaxTripleLevels = 32;
int triple_bits(int levels);

// Whether triple passes beat counting each matrix directly: G ≤ 32 and an image large against
// the table (about 2 table sizes of pixels: 256×256 for G = 32).
bool triple_passes_pay(int levels, int width, int height);

// Adds to m1 and m2 the pair counts of displacements d1 and d2 of the quantised image q
// (values < levels ≤ kMaxTripleLevels; levels² cells each) and, when m12 is not null, those of
// d2 − d1 (the pairs between the two neighbours) to m12. m2 null (with d2 = d1): d1 alone.
void count_triple_pass(const std::uint16_t* q, int width, int height, int levels, Displacement d1,
                       Displacement d2, std::uint64_t* m1, std::uint64_t* m2, std::uint64_t* m12);

}  // namespace percept::metrics::detail
