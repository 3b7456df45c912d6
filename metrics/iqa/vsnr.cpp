// Visual signal-to-noise ratio (Chandler & Hemami 2007, IEEE TIP 16(9)), with the defaults of
// the authors' vsnr.m (BETA 1.02): sRGB display b = 0, k = 0.02874, γ = 2.2, 96 pixels/inch
// seen from 19.1 inches, a five-level 9/7 DWT with filter gains 2^s, α = 0.04.
//
// Stage 1 (detectability): the distortion's RMS luminance contrast Ce is compared with the
// threshold CTe = ‖Cis / CSNR_t(f)‖ built from the reference's contrast per scale Cis and the
// threshold contrast-to-noise ratios CSNR_t(f) = a0 f^(a2 ln f + a1) of the paper (a0 = 59.8,
// a1 = −0.1258, a2 = −0.1087). Below threshold: +∞ (invisible), unless the mean luminance
// changed by 1 % or more (then Weber's law, as vsnr.m).
// Stage 2 (suprathreshold): perceived contrast d_pc = Ce and the disruption of global
// precedence d_gp = ‖Ce*(s) − Ce(s)‖, where Ce* is the distribution across scales that global
// precedence prefers for the same Ce (found by bisection on the visibility index, as vsnr.m);
// d = α d_pc + (1 − α) d_gp / √2 and VSNR = 20 log10(Ci / d).
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>
#include <span>

#include "percept/core/errors.hpp"
#include "percept/metrics/iqa.hpp"
#include "plane.hpp"
#include "wavelet97.hpp"

namespace percept::metrics {
namespace {

double mean(std::span<const double> v) {
  return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

// Population standard deviation (MATLAB std(x, 1)); exactly 0 for a constant (whose rounded
// mean need not equal the constant).
double pstd(std::span<const double> v) {
  const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
  if (*lo == *hi) return 0;
  const double m = mean(v);
  double s = 0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / static_cast<double>(v.size()));
}

double norm(std::span<const double> v) {
  double s = 0;
  for (double x : v) s += x * x;
  return std::sqrt(s);
}

struct Model {
  const VsnrParams& p;
  std::vector<double> fs;  // centre spatial frequency of each DWT level, cycles/degree

  explicit Model(const VsnrParams& params) : p(params) {
    const double pixels_per_degree = p.resolution * p.distance * std::tan(std::numbers::pi / 180);
    for (int s = 1; s <= p.levels; ++s) fs.push_back(pixels_per_degree * std::pow(2.0, -s));
  }

  // Display model: pixel value (0..255) to luminance, (b + k v)^γ.
  double luminance(double v) const { return std::pow(std::max(0.0, p.b + p.k * v), p.gamma); }

  std::vector<double> luminances(std::span<const double> v) const {
    std::vector<double> out(v.size());
    for (std::size_t i = 0; i < v.size(); ++i) out[i] = luminance(v[i]);
    return out;
  }

  // RMS contrast of each DWT level: √Σ_orientations (std(band) / (ζ · gain_s))².
  std::vector<double> contrasts(const detail::Plane& img, double zeta) const {
    const auto bands = detail::dwt97_details(img, p.levels);
    std::vector<double> c(bands.size(), 0.0);
    for (std::size_t s = 0; s < bands.size(); ++s) {
      const double gain = std::pow(2.0, static_cast<double>(s + 1));
      for (const auto& band : bands[s]) {
        const double v = pstd(band.v) / (zeta * gain);
        c[s] += v * v;
      }
      c[s] = std::sqrt(c[s]);
    }
    return c;
  }

  // CSNRs along the visibility index v ∈ [0, 1]: v = 0 is the detection threshold; the
  // parameters move linearly towards a flat zero as v → 1 (vsnr.m's best_csnrs).
  std::vector<double> best_csnrs(double v) const {
    constexpr double a0 = 59.8, a1 = -0.1258, a2 = -0.1087;
    const double b2 = (-1 - a2) * v + a2, b1 = (1 - a1) * v + a1, b0 = -a0 * v + a0;
    std::vector<double> out;
    for (double f : fs) out.push_back(std::max(0.0, b0 * std::pow(f, b2 * std::log(f) + b1)));
    return out;
  }

  static std::vector<double> divide(const std::vector<double>& a, const std::vector<double>& b) {
    std::vector<double> out(a.size());
    for (std::size_t i = 0; i < a.size(); ++i) out[i] = a[i] / b[i];
    return out;
  }

  // The CSNRs global precedence assigns to a total distortion contrast Ce: bisection on the
  // visibility index, 32 steps or within 1 % of Ce (vsnr.m's find_best_csnrs).
  std::vector<double> find_best_csnrs(const std::vector<double>& cis, double ce) const {
    double lo = 0, hi = 1;
    std::vector<double> csnrs;
    for (int iter = 0; iter < 32; ++iter) {
      const double v = 0.5 * (lo + hi);
      csnrs = best_csnrs(v);
      const double diff = norm(divide(cis, csnrs)) - ce;
      if (std::abs(diff) < 0.01 * ce) break;
      (diff < 0 ? lo : hi) = v;
    }
    return csnrs;
  }
};

}  // namespace

double vsnr(const LumaImage& ref, const LumaImage& dist, const VsnrParams& p) {
  detail::check_pair(ref, dist, 32, "VSNR");
  if (p.levels < 1 || p.levels > 12)
    throw UsageError("VSNR needs between 1 and 12 DWT levels, got " + std::to_string(p.levels));
  if (!(p.alpha >= 0 && p.alpha <= 1))
    throw UsageError("VSNR's alpha must lie in [0, 1], got " + std::to_string(p.alpha));
  const Model model(p);
  // The display model is for 8-bit pixel values: other depths are scaled to 0..255.
  const double to8 = 255.0 / ref.peak();
  detail::Plane x = detail::to_plane(ref), y = detail::to_plane(dist);
  for (auto& v : x.v) v *= to8;
  for (auto& v : y.v) v *= to8;
  if (x.v == y.v) return std::numeric_limits<double>::infinity();

  const double mx = mean(x.v);
  const auto lum_x = model.luminances(x.v);
  const double ml = mean(lum_x);
  if (!(ml > 0)) return std::numeric_limits<double>::quiet_NaN();  // black: no contrast defined
  double ci = pstd(lum_x) / ml;
  // ζ = L / (dL/dv) at the mean pixel value: turns pixel deviations into contrasts.
  const double zeta = ml * std::pow(p.b + p.k * mx, 1 - p.gamma) / (p.k * p.gamma);
  const auto cis = model.contrasts(x, zeta);
  const double cte = norm(Model::divide(cis, model.best_csnrs(0)));

  // The error image offset by the mean and stored as 8 bits, as vsnr.m does
  // (uint8(dst − src + mean(src)): rounded half away from zero, clamped to 0..255).
  detail::Plane e{x.width, x.height, detail::PlaneValues(x.v.size())};
  for (std::size_t i = 0; i < e.v.size(); ++i)
    e.v[i] = std::clamp(std::round(y.v[i] - x.v[i] + mx), 0.0, 255.0);
  const double ce = pstd(model.luminances(e.v)) / ml;

  if (!(ce > cte)) {
    // Sub-threshold contrast. vsnr.m compares the mean luminance of the offset error image
    // with the reference's, which differ by the display gamma's curvature even for identical
    // images; the brightness change meant is the distorted image's (its mean luminance).
    const double lum_diff = std::abs(mean(model.luminances(y.v)) - ml);
    if (lum_diff / ml < 0.01) return std::numeric_limits<double>::infinity();
    ci = std::pow(10.0, ml / lum_diff);  // Weber's law, as vsnr.m
    return 20 * std::log10(ci / 1.5);
  }
  // Ce(s) directly (vsnr.m's Cis ./ (Cis ./ Ces), without its 0/0 for flat reference bands).
  const auto ces_act = model.contrasts(e, zeta);
  const auto ces_str = Model::divide(cis, model.find_best_csnrs(cis, ce));
  double d_gp = 0;
  for (std::size_t s = 0; s < cis.size(); ++s)
    d_gp += (ces_str[s] - ces_act[s]) * (ces_str[s] - ces_act[s]);
  d_gp = std::sqrt(d_gp);
  const double d = p.alpha * ce + (1 - p.alpha) * d_gp / std::sqrt(2.0);
  return 20 * std::log10(ci / d);
}

}  // namespace percept::metrics
