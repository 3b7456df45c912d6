#pragma once
// Two co-occurrence matrices counted in one pass over a table of (reference, neighbour 1,
// neighbour 2) triples.
#include <cstdint>

#include "percept/metrics/glcm.hpp"

namespace percept::metrics::detail {

// The table of 8-bit counters (2^(3·⌈log2 G⌉) of them) fits in L1 up to G = 32 (32 KiB).
constexpr int kMaxTripleLevels = 32;

// Adds the pair counts of displacements d1 and d2 of the quantised image q (values < levels
// ≤ kMaxTripleLevels) to m1 and m2 (levels² cells each).
void count_two(const std::uint16_t* q, int width, int height, int levels, Displacement d1,
               Displacement d2, std::uint64_t* m1, std::uint64_t* m2);

}  // namespace percept::metrics::detail
