// Wavelet-domain VIF (Sheikh & Bovik 2006) and IFC (Sheikh, Bovik & de Veciana 2005): the
// Gaussian scale mixture model of vifvec.m / ifcvec.m on steerable-pyramid subbands, with
// 3×3 coefficient vectors (M = 3). The pyramid is a parameter: the frequency-domain
// construction (steerable_pyramid.hpp, the default) or, for VifVariant::metrix, the spatial
// sp5Filters pyramid that vifvec.m and MeTriX MuX build (spatial_steerable_pyramid.hpp).
#include <Eigen/Dense>

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "percept/metrics/iqa.hpp"
#include "plane.hpp"
#include "spatial_steerable_pyramid.hpp"
#include "steerable_pyramid.hpp"

namespace percept::metrics {
namespace {

constexpr int M = 3;
constexpr double tol = 1e-15;
// vifvec.m and ifcvec.m evaluate subbands [4 7 10 … 25] of ind2wtree, which reverses the whole
// buildSpyr list [hi0, level 1 bands 1..6, …, level 4 bands 1..6, residual]: index 26 − 6(L − 1)
// − b for band b of level L (1-based, level 1 the finest), so 4, 7, … pick bands 4 and 1 of every
// level, i.e. 0-based orientations 3 and 0. In buildSpyr's sp5 order band 1 is the horizontal
// derivative and band 4 the vertical one; in the frequency pyramid they are the 0 and π/2 bands.
const std::vector<int> kOrientations = {0, 3};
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
  // centre (step M), reflected at the borders of the cropped band. The window sums are
  // separable: first along rows at the centre columns, then down the columns at the centre rows.
  std::vector<int> cols(static_cast<std::size_t>(f.bw) * winsize);
  for (int bx = 0; bx < f.bw; ++bx)
    for (int t = 0; t < winsize; ++t)
      cols[static_cast<std::size_t>(bx) * winsize + t] = reflect1(bx * M + M / 2 + t - half, w);
  // [row][bx][quantity]; huge pages: at the finest level this is 5/3 of the band's size.
  auto rows = detail::PlaneValues(static_cast<std::size_t>(h) * f.bw * 5);
  for (int y = 0; y < h; ++y) {
    const double* a = ref.row(y);
    const double* b = dist.row(y);
    double* out = rows.data() + static_cast<std::size_t>(y) * f.bw * 5;
    for (int bx = 0; bx < f.bw; ++bx) {
      double sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
      const int* idx = cols.data() + static_cast<std::size_t>(bx) * winsize;
      for (int t = 0; t < winsize; ++t) {
        const double p = a[idx[t]], q = b[idx[t]];
        sx += p, sy += q, sxx += p * p, syy += q * q, sxy += p * q;
      }
      double* o = out + static_cast<std::size_t>(bx) * 5;
      o[0] = sx, o[1] = sy, o[2] = sxx, o[3] = syy, o[4] = sxy;
    }
  }
  for (int by = 0; by < f.bh; ++by) {
    const int cy = by * M + M / 2;
    for (int bx = 0; bx < f.bw; ++bx) {
      double m5[5] = {0, 0, 0, 0, 0};
      for (int dy = -half; dy <= half; ++dy) {
        const double* o =
            rows.data() + (static_cast<std::size_t>(reflect1(cy + dy, h)) * f.bw + bx) * 5;
        for (int q = 0; q < 5; ++q) m5[q] += o[q];
      }
      const double sx = m5[0], sy = m5[1], sxx = m5[2], syy = m5[3], sxy = m5[4];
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
      for (int r = 0; r < M * M; ++r)
        for (int c = r; c < M * M; ++c) second(r, c) += v[r] * v[c];
      ++count;
    }
  mean /= static_cast<double>(count);
  second = second.selfadjointView<Eigen::Upper>();
  const Mat cu = second / static_cast<double>(count) - mean * mean.transpose();
  Eigen::SelfAdjointEigenSolver<Mat> eig(cu);
  for (int j = 0; j < M * M; ++j) f.lambda[j] = eig.eigenvalues()[j];
  const Mat cu_inv = cu.ldlt().solve(Mat::Identity());
  for (int by = 0; by < f.bh; ++by)
    for (int bx = 0; bx < f.bw; ++bx) {
      Vec v;
      for (int j = 0; j < M; ++j)
        for (int k = 0; k < M; ++k) v[j * M + k] = ref.row(by * M + k)[bx * M + j];
      f.ss[static_cast<std::size_t>(by) * f.bw + bx] = v.dot(cu_inv * v) / (M * M);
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

// The subbands vifvec.m evaluates (bands[level][b] for b in kOrientations), of either pyramid.
std::vector<std::vector<detail::Plane>> subbands(const LumaImage& image, VifVariant variant) {
  const auto plane = detail::to_plane(image);
  if (variant == VifVariant::metrix)
    return detail::spatial_steerable_pyramid(plane, kLevels, kOrientations).bands;
  return detail::steerable_pyramid(plane, kLevels, 6, kOrientations).bands;
}

// Checks the pair, then calls visit(field, winsize) for each subband pair, finest level first.
// The fields are estimated in parallel (one subband per task) and visited in that fixed order,
// so the sums do not depend on the thread count.
// The metrix variant needs 72×72: buildSpyr's maxPyrHt allows 4 sp5 levels from ⌊n/8⌋ ≥ 9 on.
template <class Visit>
void for_each_subband(const LumaImage& ref, const LumaImage& dist, VifVariant variant,
                      const char* metric, Visit visit) {
  const bool metrix = variant == VifVariant::metrix;
  detail::check_pair(ref, dist, metrix ? 72 : 65,
                     metrix ? (std::string(metric) + " (metrix)").c_str() : metric);
  const auto br = subbands(ref, variant), bd = subbands(dist, variant);
  // 2^lev + 1 with lev = 1 at the coarsest level: 17 at the finest … 3 at the coarsest.
  auto winsize = [](std::size_t task) { return (1 << (kLevels - static_cast<int>(task) / 2)) + 1; };
  std::vector<BlockField> fields(kLevels * kOrientations.size());
  detail::parallel_for(fields.size(), 0, [&](std::size_t task) {
    const std::size_t level = task / kOrientations.size();
    const int b = kOrientations[task % kOrientations.size()];
    fields[task] = estimate(br[level][b], bd[level][b], winsize(task));
  });
  for (std::size_t task = 0; task < fields.size(); ++task) visit(fields[task], winsize(task));
}

}  // namespace

double vif(const LumaImage& ref, const LumaImage& dist, VifVariant variant) {
  constexpr double sigma_nsq = 0.4;
  double num = 0, den = 0;
  for_each_subband(ref, dist, variant, "VIF", [&](const BlockField& f, int winsize) {
    num += sum_inner(f, winsize, [](double g, double vv, double ss, double l) {
      return std::log2(1 + g * g * ss * l / (vv + sigma_nsq));
    });
    den += sum_inner(f, winsize, [](double, double, double ss, double l) {
      return std::log2(1 + ss * l / sigma_nsq);
    });
  });
  return num / den;
}

double ifc(const LumaImage& ref, const LumaImage& dist, VifVariant variant) {
  double total = 0;
  for_each_subband(ref, dist, variant, "IFC", [&](const BlockField& f, int winsize) {
    total += sum_inner(f, winsize, [](double g, double vv, double ss, double l) {
      return std::log2(1 + g * g * ss * l / (vv + 1e-10));  // ifcvec.m's zero-variance guard
    });
  });
  // ifcvec.m: "normalize to size of the image".
  return total / (static_cast<double>(ref.width) * ref.height);
}

}  // namespace percept::metrics
