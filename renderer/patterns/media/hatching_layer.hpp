#pragma once
// One layer of hatches, shared by hatching and cross-hatching.
#include <vector>

#include "media/media_common.hpp"

namespace percept::render::patterns::media {

struct HatchLayer {
  double cycles;              // hatches per tile, across them
  double relative_bandwidth;  // a / F0: small gives long regular hatches
  double orientation;         // ω0: direction across the hatches
  double spread;              // orientation jitter of the kernels
  double threshold;           // cos of the local phase above which the paper is inked
  double softness;            // half-width of the smooth step
};

// Ink coverage in [0, 1] per pixel. Thresholding the Gabor noise itself leaves blank patches
// where its envelope is low; thresholding the cosine of its local phase (the noise over the
// amplitude of the quadrature pair, same impulses) keeps the hatches' contrast even while their
// course, spacing and endings stay those of the noise.
inline std::vector<double> hatch_ink(int size, const HatchLayer& layer, std::uint64_t seed) {
  const std::vector<double> c = gabor_tile(size, layer.cycles, layer.relative_bandwidth,
                                           layer.orientation, layer.spread, seed, 40, 0.0);
  const std::vector<double> q = gabor_tile(size, layer.cycles, layer.relative_bandwidth,
                                           layer.orientation, layer.spread, seed, 40, -pi / 2);
  std::vector<double> ink(c.size());
  for (std::size_t p = 0; p < c.size(); ++p) {
    const double amplitude = std::sqrt(c[p] * c[p] + q[p] * q[p]) + 1e-9;
    // Hatches thin out (and end) where the envelope is weak, as a stroke lifts off.
    const double t = layer.threshold + 0.4 * smoothstep(0.9, 0.1, amplitude);
    ink[p] = smoothstep(t - layer.softness, t + layer.softness, c[p] / amplitude);
  }
  return ink;
}

}  // namespace percept::render::patterns::media
