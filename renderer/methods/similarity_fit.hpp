#pragma once
// Dynamic 2D patterns (Breslav et al. 2007): the 2D similarity x ↦ s R(θ) x + t that best
// fits, in weighted least squares, the screen motion of sample points. The scale is the
// symmetric estimate s = sqrt(Σw|q − q̄|² / Σw|p − p̄|²) (the geometric mean of the forward and
// backward least-squares scales), so that noise in the samples does not shrink the fit; θ and t
// are the least-squares rotation and translation given s. Exact for an exact similarity.
#include <vector>

#include <Eigen/Core>

namespace percept::render {

struct Similarity {
  double scale = 1, angle = 0;  // radians, counter-clockwise in the coordinates given
  Eigen::Vector2d translation = Eigen::Vector2d::Zero();
  Eigen::Vector2d apply(const Eigen::Vector2d& p) const;
  Eigen::Matrix3d matrix() const;  // homogeneous
  // (this ∘ first)(p) = this(first(p)).
  Similarity after(const Similarity& first) const;
};

// Throws std::invalid_argument with fewer than two samples of positive weight or when all
// samples coincide.
Similarity fit_similarity(const std::vector<Eigen::Vector2d>& from,
                          const std::vector<Eigen::Vector2d>& to,
                          const std::vector<double>& weights);

// Scale folding: k = ⌊log₂ s⌋, f = log₂ s − k; the pattern is sampled at the two octaves
// 2^k and 2^(k+1) with weights 1 − f and f (screen size 2^f and 2^(f−1) of the tile's).
struct OctaveFold {
  int k;
  double f;
};
OctaveFold fold_scale(double scale);

}  // namespace percept::render
