#pragma once
// Up to three co-occurrence matrices counted in one pass over a table of (reference,
// neighbour 1, neighbour 2) triples.
#include <cstdint>

#include "percept/metrics/glcm.hpp"

namespace percept::metrics::detail {

// The table of 8-bit counters (2^(3·⌈log2 G⌉) of them) fits in L1 up to G = 32 (32 KiB).
constexpr int kMaxTripleLevels = 32;

// Adds to m1 and m2 the pair counts of displacements d1 and d2 of the quantised image q
// (values < levels ≤ kMaxTripleLevels; levels² cells each) and, when m12 is not null, those of
// d2 − d1 (the pairs between the two neighbours) to m12. m2 null (with d2 = d1): d1 alone.
void count_triple_pass(const std::uint16_t* q, int width, int height, int levels, Displacement d1,
                       Displacement d2, std::uint64_t* m1, std::uint64_t* m2, std::uint64_t* m12);

}  // namespace percept::metrics::detail
