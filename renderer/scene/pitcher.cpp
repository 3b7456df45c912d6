// The pitcher of the coherent-motion stimuli (thesis Fig. 11.3): a hollow body of revolution
// with a spout and a handle, so that it occludes itself while it turns.
#include <algorithm>

#include "percept/render/mesh.hpp"

namespace percept::render {

Mesh make_pitcher(int detail) {
  const int d = std::max(1, detail);
  using P = Eigen::Vector2d;
  // (radius, height): outer wall from the centre of the base up to the lip, then the inner
  // wall (2 cm thick) down to the inner bottom.
  const std::vector<P> profile = {
      {0.00, 0.00}, {0.28, 0.00}, {0.33, 0.03}, {0.38, 0.12}, {0.41, 0.25}, {0.41, 0.40},
      {0.38, 0.55}, {0.32, 0.70}, {0.28, 0.80}, {0.29, 0.90}, {0.32, 0.97}, {0.33, 1.00},
      {0.31, 1.00}, {0.30, 0.97}, {0.27, 0.90}, {0.26, 0.80}, {0.30, 0.70}, {0.36, 0.55},
      {0.39, 0.40}, {0.39, 0.25}, {0.36, 0.12}, {0.30, 0.05}, {0.00, 0.04}};
  Mesh pitcher;
  pitcher.append(make_lathe(profile, 48 * d), "body");
  // The spout leaves the neck on +x and rises outward; its root is buried in the wall.
  pitcher.append(
      make_sweep({{0.22, 0.74, 0.0}, {0.36, 0.84, 0.0}, {0.48, 0.95, 0.0}, {0.56, 1.04, 0.0}},
                 0.085, 0.035, 16 * d, 16 * d),
      "spout");
  // The handle: a C on −x, both ends buried in the body, leaving a gap one can see through.
  pitcher.append(make_sweep({{-0.26, 0.80, 0.0},
                             {-0.45, 0.82, 0.0},
                             {-0.60, 0.70, 0.0},
                             {-0.63, 0.50, 0.0},
                             {-0.56, 0.30, 0.0},
                             {-0.36, 0.18, 0.0}},
                            0.045, 0.045, 24 * d, 12 * d),
                 "handle");
  return pitcher;
}

}  // namespace percept::render
