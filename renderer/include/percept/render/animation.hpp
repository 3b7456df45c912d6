#pragma once
// Keyframed curves of vectors: linear or smooth (C1 Catmull-Rom with non-uniform key times),
// clamped outside the keys or looping with a period. A looping curve continues cyclically:
// value(t + period) = value(t) + (last − first), so a 0° → 360° turn loops seamlessly too.
#include <vector>

#include <Eigen/Core>

namespace percept::render {

enum class Interpolation { linear, smooth };

class Curve {
 public:
  Curve() = default;
  // `times` strictly increasing; with loop, times must span exactly [0, period].
  Curve(std::vector<double> times, std::vector<Eigen::VectorXd> values, Interpolation mode,
        bool loop, double period);

  bool empty() const { return values_.empty(); }
  Eigen::VectorXd at(double t) const;

 private:
  Eigen::VectorXd key(long i) const;  // extended cyclically (loop) or clamped
  double time(long i) const;

  std::vector<double> times_;
  std::vector<Eigen::VectorXd> values_;
  Interpolation mode_ = Interpolation::linear;
  bool loop_ = false;
  double period_ = 0;
};

}  // namespace percept::render
