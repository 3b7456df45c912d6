#pragma once
// 2D sparse-convolution Gabor noise (Lagae, Lefebvre, Drettakis, Dutré 2009; thesis eq. 7.1-7.2):
//
//   n(x) = Σ_i w_i g(x − x_i),   g(x) = K exp(−π a² |x|²) cos(2π F0 (x cos ω + y sin ω) + φ)
//
// (φ = 0 in the thesis; φ = −π/2 gives the quadrature (sine) noise of the same impulses, whose
// pair with φ = 0 yields the local phase used for hatches of even contrast.)
// with impulse positions x_i a Poisson process of density λ, weights w_i uniform in [−1, 1]
// and ω drawn per impulse uniformly in [ω0 − spread, ω0 + spread] (spread 0: anisotropic;
// spread π: isotropic). Kernels are truncated where the envelope falls below `truncation`
// (radius r = sqrt(−ln(truncation)/π)/a), and λ = impulses_per_kernel / (π r²).
//
// Units are the caller's (pixels, texture units, screen units); F0 in cycles per unit, a in
// 1/unit. With a period P > 0 the noise is exactly periodic in x and y: the impulses live on a
// grid of cells whose indices are taken modulo the grid size (P is an integer number of cells),
// so a P×P tile wraps seamlessly whatever F0 and ω are. Every cell draws its impulses from its
// own PCG32 stream seeded by (seed, cell): the same seed gives the same noise on every machine.
#include <cstdint>
#include <vector>

#include "percept/render/patterns/image.hpp"

namespace percept::render::patterns {

struct GaborParams {
  double frequency = 0.0625;        // F0, cycles per unit
  double bandwidth = 0.03;          // a, 1/unit (smaller: longer, more regular stripes)
  double orientation = 0.0;         // ω0, radians (0: stripes vary along x)
  double orientation_spread = 0.0;  // half-width of the uniform range of ω; π: isotropic
  double impulses_per_kernel = 32;  // N': mean number of kernels overlapping a point
  double truncation = 0.05;         // envelope value at the kernel radius
  double magnitude = 1.0;           // K
  double phase = 0.0;               // φ, radians
};

struct GaborImpulse {
  double x, y;       // position (in [0, P) when periodic)
  double weight;     // w_i
  double cos_omega;  // cos ω_i
  double sin_omega;  // sin ω_i
};

class GaborNoise2D {
 public:
  // period <= 0: not periodic (cells indexed without wrap-around).
  GaborNoise2D(const GaborParams& params, std::uint64_t seed, double period = 0.0);

  // The noise at a point (sums the kernels of the cells around it).
  double operator()(double x, double y) const;

  // Renders one period as a size×size image sampled at pixel centres ((i + 0.5) P / size) by
  // splatting every kernel, with wrap-around. Same values as operator() up to rounding, much
  // faster. Requires a periodic noise. Values are the raw noise (not normalised).
  std::vector<double> render_tile(int size) const;

  // Var[n] = λ E[w²] ∫ g² = λ (1/3) K² (1 + cos(2φ) exp(−2π F0²/a²)) / (4 a²)  (LLDD09, eq. 10
  // with the phase; the truncation removes less than 0.3 % of it at the default 0.05).
  double variance() const;
  double radius() const { return radius_; }
  double density() const { return density_; }
  double period() const { return period_; }
  const GaborParams& params() const { return params_; }

  // The impulses of one cell (cell indices are wrapped when periodic), for tests and splatting.
  std::vector<GaborImpulse> cell_impulses(long long cx, long long cy) const;

 private:
  double kernel(const GaborImpulse& impulse, double dx, double dy) const;

  GaborParams params_;
  std::uint64_t seed_;
  double period_;
  double radius_;
  double density_;
  double cell_size_;
  long long cells_;  // cells per period (0 when not periodic)
  int reach_;        // neighbour cells to visit on each side
};

}  // namespace percept::render::patterns
