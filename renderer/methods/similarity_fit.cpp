#include "methods/similarity_fit.hpp"

#include <cmath>
#include <stdexcept>

#include "methods/octave_weights.hpp"

namespace percept::render {

Eigen::Vector2d Similarity::apply(const Eigen::Vector2d& p) const {
  const double c = std::cos(angle), s = std::sin(angle);
  return scale * Eigen::Vector2d(c * p.x() - s * p.y(), s * p.x() + c * p.y()) + translation;
}

Eigen::Matrix3d Similarity::matrix() const {
  const double c = scale * std::cos(angle), s = scale * std::sin(angle);
  Eigen::Matrix3d m;
  m << c, -s, translation.x(), s, c, translation.y(), 0, 0, 1;
  return m;
}

Similarity Similarity::after(const Similarity& first) const {
  Similarity r;
  r.scale = scale * first.scale;
  r.angle = std::remainder(angle + first.angle, 2 * 3.14159265358979323846);
  r.translation = apply(first.translation);
  return r;
}

Similarity fit_similarity(const std::vector<Eigen::Vector2d>& from,
                          const std::vector<Eigen::Vector2d>& to,
                          const std::vector<double>& weights) {
  if (from.size() != to.size() || from.size() != weights.size())
    throw std::invalid_argument("similarity fit: samples and weights differ in number");
  double total = 0;
  Eigen::Vector2d cp = Eigen::Vector2d::Zero(), cq = Eigen::Vector2d::Zero();
  int used = 0;
  for (std::size_t i = 0; i < from.size(); ++i) {
    if (!(weights[i] > 0)) continue;
    total += weights[i];
    cp += weights[i] * from[i];
    cq += weights[i] * to[i];
    ++used;
  }
  if (used < 2) throw std::invalid_argument("similarity fit: fewer than two weighted samples");
  cp /= total;
  cq /= total;
  double spread_p = 0, spread_q = 0, dot = 0, cross = 0;
  for (std::size_t i = 0; i < from.size(); ++i) {
    if (!(weights[i] > 0)) continue;
    const Eigen::Vector2d p = from[i] - cp, q = to[i] - cq;
    spread_p += weights[i] * p.squaredNorm();
    spread_q += weights[i] * q.squaredNorm();
    dot += weights[i] * p.dot(q);
    cross += weights[i] * (p.x() * q.y() - p.y() * q.x());
  }
  if (!(spread_p > 0) || !(spread_q > 0))
    throw std::invalid_argument("similarity fit: the samples coincide");
  Similarity s;
  s.scale = std::sqrt(spread_q / spread_p);
  s.angle = std::atan2(cross, dot);
  s.translation = cq - Similarity{s.scale, s.angle, Eigen::Vector2d::Zero()}.apply(cp);
  return s;
}

OctaveFold fold_scale(double scale) {
  const auto cycle = zoom_cycle(scale);
  return {cycle.k, cycle.s};
}

}  // namespace percept::render
