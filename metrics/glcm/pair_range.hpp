#pragma once
// The reference pixels of one displacement whose neighbour lies inside the image (no wrap).
#include <cstdint>

#include "percept/metrics/glcm.hpp"

namespace percept::metrics::detail {

// Reference pixels x in [x0, x1), y in [y0, y1).
struct PairRange {
  int x0, x1, y0, y1;
  bool empty() const { return x1 <= x0 || y1 <= y0; }
  std::uint64_t count() const {
    return empty() ? 0 : static_cast<std::uint64_t>(x1 - x0) * static_cast<std::uint64_t>(y1 - y0);
  }
};

// Throws UsageError when the displacement leaves no pair inside a width × height image.
PairRange pair_range(int width, int height, Displacement d);

}  // namespace percept::metrics::detail
