// Wavelet-domain VIF (Sheikh & Bovik 2006) and IFC (Sheikh, Bovik & de Veciana 2005): the
// Gaussian scale mixture model of vifvec.m / ifcvec.m on steerable-pyramid subbands, with
// 3×3 coefficient vectors (M = 3).
#include <Eigen/Dense>

#include <array>
#include <cmath>

#include "percept/metrics/iqa.hpp"
#include "plane.hpp"
#include "steerable_pyramid.hpp"

namespace percept::metrics {
namespace {

constexpr int M = 3;
constexpr double tol = 1e-15;
// vifvec.m and ifcvec.m evaluate subbands [4 7 10 … 25] of ind2wtree, which lists the pyramid
// coarse to fine with the orientations of each level reversed: orientations 1 and 4 of 6
// (1-based), i.e. 0 and π/2, at each of the 4 levels.
constexpr int kOrientations[] = {0, 3};
constexpr int kLevels = 4;

// Reflection without repeating the edge sample (matlabPyrTools 'reflect1').
int reflect1(int i, int n) {
  if (n == 1) return 0;
  const int period = 2 * (n - 1);
  i %= period;
  if (i < 0) i += period;
  return i < n ? i : period - i;
}

struct BlockField {
  int bw = 0, bh = 0;                  // blocks per row / column
  std::vector<double> g, vv, ss;       // per block
  std::array<double, M * M> lambda{};  // eigenvalues of the reference's covariance
};

// vifsub_est_M + refparams_vecgsm for one subband pair.
BlockField estimate(const detail::Plane& ref, const detail::Plane& dist, int winsize) {
  BlockField f;
  f.bw = ref.width / M;
  f.bh = ref.height / M;
  const int w = f.bw * M, h = f.bh * M;  // cropped to a multiple of M
  const int half = winsize / 2;
  const double n = static_cast<double>(winsize) * winsize;
  const std::size_t blocks = static_cast<std::size_t>(f.bw) * f.bh;
  f.g.resize(blocks);
  f.vv.resize(blocks);
  f.ss.resize(blocks);
  // Distortion channel: gain g and noise variance vv over a winsize² window at each block
  // centre (step M), reflected at the borders of the cropped band.
  for (int by = 0; by < f.bh; ++by)
    for (int bx = 0; bx < f.bw; ++bx) {
      const int cy = by * M + M / 2, cx = bx * M + M / 2;
      double sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
      for (int dy = -half; dy <= half; ++dy) {
        const int yy = reflect1(cy + dy, h);
        for (int dx = -half; dx <= half; ++dx) {
          const int xx = reflect1(cx + dx, w);
          const double a = ref.row(yy)[xx], b = dist.row(yy)[xx];
          sx += a, sy += b, sxx += a * a, syy += b * b, sxy += a * b;
        }
      }
      const double mx = sx / n, my = sy / n;
      const double cov = sxy - n * mx * my;
      double ssx = std::max(0.0, sxx - n * mx * mx);
      const double ssy = std::max(0.0, syy - n * my * my);
      double g = cov / (ssx + tol);
      double vv = (ssy - g * cov) / n;
      if (ssx < tol) g = 0, vv = ssy, ssx = 0;
      if (ssy < tol) g = 0, vv = 0;
      if (g < 0) vv = ssy, g = 0;
      if (vv <= tol) vv = tol;
      const std::size_t i = static_cast<std::size_t>(by) * f.bw + bx;
      f.g[i] = g;
      f.vv[i] = vv;
    }
  // Reference model: covariance of all overlapping M×M vectors, its eigenvalues, and the
  // multiplier s² = YᵀC⁻¹Y / M² of each non-overlapping block.
  using Vec = Eigen::Matrix<double, M * M, 1>;
  using Mat = Eigen::Matrix<double, M * M, M * M>;
  Vec mean = Vec::Zero();
  Mat second = Mat::Zero();
  std::size_t count = 0;
  for (int y = 0; y + M <= h; ++y)
    for (int x = 0; x + M <= w; ++x) {
      Vec v;
      for (int j = 0; j < M; ++j)
        for (int k = 0; k < M; ++k) v[j * M + k] = ref.row(y + k)[x + j];
      mean += v;
      second += v * v.transpose();
      ++count;
    }
  mean /= static_cast<double>(count);
  const Mat cu = second / static_cast<double>(count) - mean * mean.transpose();
  Eigen::SelfAdjointEigenSolver<Mat> eig(cu);
  for (int j = 0; j < M * M; ++j) f.lambda[j] = eig.eigenvalues()[j];
  const auto solver = cu.ldlt();
  for (int by = 0; by < f.bh; ++by)
    for (int bx = 0; bx < f.bw; ++bx) {
      Vec v;
      for (int j = 0; j < M; ++j)
        for (int k = 0; k < M; ++k) v[j * M + k] = ref.row(by * M + k)[bx * M + j];
      f.ss[static_cast<std::size_t>(by) * f.bw + bx] = v.dot(solver.solve(v)) / (M * M);
    }
  return f;
}

// Σ over the blocks away from the border (offset ceil((winsize−1)/2 / M)) of `term`.
template <class Term>
double sum_inner(const BlockField& f, int winsize, Term term) {
  const int offset = ((winsize - 1) / 2 + M - 1) / M;
  double sum = 0;
  for (int by = offset; by < f.bh - offset; ++by)
    for (int bx = offset; bx < f.bw - offset; ++bx) {
      const std::size_t i = static_cast<std::size_t>(by) * f.bw + bx;
      for (double l : f.lambda) sum += term(f.g[i], f.vv[i], f.ss[i], l);
    }
  return sum;
}

}  // namespace

double vif(const LumaImage& ref, const LumaImage& dist) {
  detail::check_pair(ref, dist, 65, "VIF");
  constexpr double sigma_nsq = 0.4;
  const auto pr = detail::steerable_pyramid(detail::to_plane(ref), kLevels, 6);
  const auto pd = detail::steerable_pyramid(detail::to_plane(dist), kLevels, 6);
  double num = 0, den = 0;
  for (int level = 0; level < kLevels; ++level) {
    // 2^lev + 1 with lev = 1 at the coarsest level: 17 at the finest … 3 at the coarsest.
    const int winsize = (1 << (kLevels - level)) + 1;
    for (int b : kOrientations) {
      const auto f = estimate(pr.bands[level][b], pd.bands[level][b], winsize);
      num += sum_inner(f, winsize, [](double g, double vv, double ss, double l) {
        return std::log2(1 + g * g * ss * l / (vv + sigma_nsq));
      });
      den += sum_inner(f, winsize, [](double, double, double ss, double l) {
        return std::log2(1 + ss * l / sigma_nsq);
      });
    }
  }
  return num / den;
}

double ifc(const LumaImage& ref, const LumaImage& dist) {
  detail::check_pair(ref, dist, 65, "IFC");
  const auto pr = detail::steerable_pyramid(detail::to_plane(ref), kLevels, 6);
  const auto pd = detail::steerable_pyramid(detail::to_plane(dist), kLevels, 6);
  double total = 0;
  for (int level = 0; level < kLevels; ++level) {
    const int winsize = (1 << (kLevels - level)) + 1;
    for (int b : kOrientations) {
      const auto f = estimate(pr.bands[level][b], pd.bands[level][b], winsize);
      total += sum_inner(f, winsize, [](double g, double vv, double ss, double l) {
        return std::log2(1 + g * g * ss * l / (vv + 1e-10));  // ifcvec.m's zero-variance guard
      });
    }
  }
  // ifcvec.m: "normalize to size of the image".
  return total / (static_cast<double>(ref.width) * ref.height);
}

}  // namespace percept::metrics
