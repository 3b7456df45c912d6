#pragma once
// Shapiro–Wilk normality test (Royston 1995, algorithm AS R94, in double precision as R's
// shapiro.test; scipy 1.10's copy runs in single precision) and normal Q-Q plot data (Fig. 10.5).
#include <span>
#include <vector>

namespace percept::analysis {

struct ShapiroWilk {
  double W = 1, p = 1;
};
// 3 ≤ n ≤ 5000 finite values, not all identical; otherwise a RuntimeError that says why.
ShapiroWilk shapiro_wilk(std::span<const double> x);

// Normal Q-Q points as R's qqnorm: sample sorted ascending against the standard normal
// quantiles of ppoints(n) = (i − a)/(n + 1 − 2a), a = 3/8 for n ≤ 10, else 1/2; plus the line
// through the first and third quartiles (R's qqline).
struct QQPlot {
  std::vector<double> theoretical, sample;
  double line_slope = 0, line_intercept = 0;
};
QQPlot normal_qq(std::span<const double> x);

}  // namespace percept::analysis
