#pragma once
// Blending weights of the infinite-zoom mechanisms (thesis ch. 6), on the CPU for tests and
// mirrored in the shaders.
#include <array>
#include <cmath>

namespace percept::render {

// Dynamic solid textures: the four octave weights α₁..α₄(s) of §6.2 for the zoom-cycle
// position s = log₂ z − ⌊log₂ z⌋ ∈ [0, 1). They sum to 1, α₁(0) = α₄(1) = 0 and
// αᵢ(1) = αᵢ₊₁(0).
inline std::array<double, 4> dst_weights(double s) {
  return {s / 2.0, 0.5 - s / 6.0, 1.0 / 3.0 - s / 6.0, 1.0 / 6.0 - s / 6.0};
}

// Zoom cycle of a distance (or scale) z > 0: k = ⌊log₂ z⌋ and s = log₂ z − k, computed from
// the binary exponent so that z far from 1 (1e-6 .. 1e6 and beyond) keeps s exact.
struct ZoomCycle {
  int k;
  double s;
};
inline ZoomCycle zoom_cycle(double z) {
  int e = 0;
  const double m = std::frexp(z, &e);  // z = m 2^e, m ∈ [0.5, 1)
  double s = std::log2(m) + 1.0;       // ∈ [0, 1)
  int k = e - 1;
  if (s >= 1.0) {
    s -= 1.0;
    ++k;
  }
  return {k, s};
}

// Yu et al. 2010 (thesis eq. 6.1) for zero-mean layers: Σ wᵢ Rᵢ / sqrt(Σ wᵢ²) keeps the variance
// of the layers; this is the factor 1 / sqrt(Σ wᵢ²).
template <std::size_t N>
double variance_preserving_factor(const std::array<double, N>& w) {
  double sum = 0;
  for (double v : w) sum += v * v;
  return 1.0 / std::sqrt(sum);
}

}  // namespace percept::render
