// Noise quality measure (Damera-Venkata, Kite, Geisler, Evans & Bovik 2000), following
// MeTriX MuX's nqm_modified.m / metrix_nqm.m: Peli's contrast pyramid from a cosine-log filter
// bank (a low-pass and five octave bands centred on 2, 4, 8, 16, 32 cycles/image), contrast
// masking, CSF detection thresholds at a viewing angle of 1/3.5 rad (3.5 picture heights),
// then the SNR of the reconstructed band-pass images.
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "dft.hpp"
#include "percept/metrics/iqa.hpp"
#include "plane.hpp"

namespace percept::metrics {
namespace {

// Contrast threshold: the inverse of 200 × the Mannos–Sakrison CSF (ctf.m).
double ctf(double f) {
  return 1.0 / (200 * 2.6 * (0.0192 + 0.114 * f) * std::exp(-std::pow(0.114 * f, 1.1)));
}

// Filter k of the bank at radial grid distance r (cycles per image). Filter 0 is the
// low-pass, filters 1..5 the octave bands; outside its support each filter is 0.
double bank(int k, double r) {
  const double pi = std::numbers::pi;
  if (k == 0) {
    const double u = r + 2;
    return (u >= 1 && u <= 4) ? 0.5 * (1 + std::cos(pi * std::log2(u) - pi)) : 0.0;
  }
  const double lo = std::ldexp(1.0, k - 1), hi = std::ldexp(1.0, k + 1);
  if (r < lo || r > hi) return 0.0;
  // Odd bands use cos(π log2 r − π), even bands cos(π log2 r): both peak at r = 2^k.
  return 0.5 * (1 + std::cos(pi * std::log2(r) - (k % 2 ? pi : 0.0)));
}

struct Bands {
  std::array<std::vector<double>, 6> a;  // a[0] the low-pass l_0, a[1..5] the band-pass images
};

// The six filtered images of both inputs; the filter bank is evaluated once per frequency.
std::array<Bands, 2> decompose(const LumaImage& ref, const LumaImage& dist) {
  const int w = ref.width, h = ref.height;
  std::vector<detail::Complex> spectra[2];
  for (int m = 0; m < 2; ++m) {
    const LumaImage& img = m == 0 ? ref : dist;
    std::vector<double> in(static_cast<std::size_t>(w) * h);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) in[static_cast<std::size_t>(y) * w + x] = img.at(x, y);
    spectra[m] = detail::dft_of_real(in.data(), h, w);
  }
  // Radial grid distance of nqm_modified.m (−W/2 … W/2 − 1), laid out as fftshift places it.
  std::vector<double> radius(static_cast<std::size_t>(w) * h);
  for (int y = 0; y < h; ++y) {
    const double gy = -h / 2.0 + ((y - h / 2) % h + h) % h;
    for (int x = 0; x < w; ++x) {
      const double gx = -w / 2.0 + ((x - w / 2) % w + w) % w;
      radius[static_cast<std::size_t>(y) * w + x] = std::hypot(gx, gy);
    }
  }
  std::array<Bands, 2> out;
  std::vector<detail::Complex> filtered(radius.size());
  for (int k = 0; k < 6; ++k) {
    std::vector<double> gain(radius.size());
    for (std::size_t i = 0; i < radius.size(); ++i) gain[i] = bank(k, radius[i]);
    for (int m = 0; m < 2; ++m) {
      for (std::size_t i = 0; i < filtered.size(); ++i) filtered[i] = spectra[m][i] * gain[i];
      const auto back = detail::scaled_idft(filtered.data(), h, w);
      out[m].a[k].resize(back.size());
      for (std::size_t i = 0; i < back.size(); ++i) out[m].a[k][i] = back[i].real();
    }
  }
  return out;
}

}  // namespace

double nqm(const LumaImage& ref, const LumaImage& dist) {
  detail::check_pair(ref, dist, 8, "NQM");
  const double viewing_angle = 1 / 3.5 * 180 / std::numbers::pi;  // degrees
  const auto both = decompose(ref, dist);
  const Bands& o = both[0];
  const Bands& d = both[1];
  const int n = ref.width * ref.height;
  std::vector<double> y1(static_cast<std::size_t>(n), 0.0), y2(y1.size(), 0.0);
  std::vector<double> lo_o(y1.size()), lo_d(y1.size());
  for (int i = 0; i < n; ++i) {
    lo_o[i] = o.a[0][i];
    lo_d[i] = d.a[0][i];
  }
  for (int k = 1; k <= 5; ++k) {
    const double* a = o.a[k].data();
    const double* ai = d.a[k].data();
    const double detect = ctf(std::ldexp(1.0, k) / viewing_angle);
    const double ct = ctf(k);  // nqm.m's masking uses ctf of the band index, kept as is
    for (int i = 0; i < n; ++i) {
      const double c = a[i] / lo_o[i];  // Peli contrast: band over everything below it
      const double ci = ai[i] / lo_d[i];
      // Suprathreshold masking (cmaskn): a distorted contrast close enough to the original's
      // is replaced by the original band value.
      const double ci_clipped = std::abs(ci) > 1 ? 1.0 : ci;
      const double t = ct * (0.86 * (c / ct - 1) + 0.3);
      const double masked = (std::abs(ci_clipped - c) - t < 0) ? a[i] : ai[i];
      // Detection thresholds (gthresh): invisible contrasts are dropped.
      y1[i] += std::abs(c) < detect ? 0.0 : a[i];
      y2[i] += std::abs(ci) < detect ? 0.0 : masked;
      lo_o[i] += a[i];
      lo_d[i] += ai[i];
    }
  }
  long double signal = 0, noise = 0;
  for (int i = 0; i < n; ++i) {
    signal += static_cast<long double>(y1[i]) * y1[i];
    const long double e = static_cast<long double>(y1[i]) - y2[i];
    noise += e * e;
  }
  if (noise == 0) return std::numeric_limits<double>::infinity();
  return 10 * std::log10(static_cast<double>(signal / noise));
}

}  // namespace percept::metrics
