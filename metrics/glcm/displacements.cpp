#include <string>

#include "percept/core/errors.hpp"
#include "percept/metrics/glcm.hpp"

namespace percept::metrics {

std::vector<Displacement> thesis_displacements(int tnx, int tny) {
  if (tnx < 0 || tny < 0 || tnx + tny == 0)
    throw UsageError("TNX and TNY must be >= 0 and not both 0, got " + std::to_string(tnx) + ", " +
                     std::to_string(tny));
  std::vector<Displacement> set;
  for (int dx = 1; dx <= tnx; ++dx) set.push_back({dx, 0});
  for (int dy = 1; dy <= tny; ++dy)
    for (int dx = -tnx; dx <= tnx; ++dx) set.push_back({dx, dy});
  return set;
}

}  // namespace percept::metrics
