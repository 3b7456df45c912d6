#pragma once
// Which displacements to count together in one pass over an image (triple_pass.hpp).
#include <cstddef>
#include <vector>

#include "percept/metrics/glcm.hpp"

namespace percept::metrics::detail {

// Indices into the displacement set: `first` alone; `first` and `second` from one reference
// pixel; or a triangle, where the displacement `between` equals second − first and is
// counted between the two neighbours.
struct Pass {
  static constexpr std::size_t none = static_cast<std::size_t>(-1);
  std::size_t first = none, second = none, between = none;
};

// Every displacement in exactly one pass, as few passes as found: as many disjoint triangles
// (u, v, u + v all in the set) as a bounded exact-cover search finds (13 for the 40 vectors of
// (4, 4), i.e. 14 passes instead of 40), the rest two by two in (dy, dx) order. Deterministic.
std::vector<Pass> plan_passes(const std::vector<Displacement>& set);

}  // namespace percept::metrics::detail
