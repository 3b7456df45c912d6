#pragma once
// How seamlessly a texture wraps: the gradient energy across the wrap-around seam compared with
// the same energy between every pair of interior neighbouring columns (rows).
#include <vector>

#include "percept/render/patterns/image.hpp"

namespace percept::render::patterns {

struct SeamStatistics {
  double seam = 0.0;             // mean squared difference across the seam (last → first)
  double interior_median = 0.0;  // median over the interior neighbour pairs
  double interior_max = 0.0;     // largest interior neighbour pair
  double interior_p99 = 0.0;     // 99th percentile of the interior pairs
};

// columns: pairs of columns (x, x+1) and the seam (W−1, 0); otherwise rows.
SeamStatistics seam_statistics(const Image& image, bool columns);

// The seam is no rougher than the roughest interior neighbour pair, in both directions.
bool looks_tileable(const Image& image);

}  // namespace percept::render::patterns
