#include "pair_range.hpp"

#include <algorithm>
#include <string>

#include "percept/core/errors.hpp"

namespace percept::metrics::detail {

PairRange pair_range(int width, int height, Displacement d) {
  const PairRange r{std::max(0, -d.dx), std::min(width, width - d.dx), std::max(0, -d.dy),
                    std::min(height, height - d.dy)};
  if (r.empty())
    throw UsageError("the displacement (dx = " + std::to_string(d.dx) +
                     ", dy = " + std::to_string(d.dy) + ") leaves no pixel pair inside a " +
                     std::to_string(width) + "×" + std::to_string(height) + " image");
  return r;
}

}  // namespace percept::metrics::detail
