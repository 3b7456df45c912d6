// How ACE and its run time change with G and with (TNX, TNY): a table for docs/metrics.md.
// Distortion family (a stand-in for fractalization): d_α = (1 − α) T(x) + α T(2x), the texture
// blended with its own octave, α = 0 … 0.5. For each setting: run time on a 1024² pair, ACE at
// α = 0.3, Pearson r of ACE(α) with the default setting's ACE(α) (does the setting rank the
// distortions the same way?), and the coefficient of variation of ACE over 8 crops of 256²
// (how stable the value is on less texture).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

#include "bench_images.hpp"
#include "percept/metrics/ace.hpp"

using namespace percept::metrics;

namespace {

LumaImage octave_blend(const LumaImage& t, double alpha) {
  auto d = t;
  for (int y = 0; y < t.height; ++y)
    for (int x = 0; x < t.width; ++x)
      d.pixels[y * t.width + x] = std::round((1 - alpha) * t.at(x, y) +
                                             alpha * t.at((2 * x) % t.width, (2 * y) % t.height));
  return d;
}

LumaImage crop(const LumaImage& img, int x0, int y0, int size) {
  std::vector<double> v;
  for (int y = y0; y < y0 + size; ++y)
    for (int x = x0; x < x0 + size; ++x) v.push_back(img.at(x, y));
  return make_luma(size, size, std::move(v), img.bits);
}

double pearson(const std::vector<double>& a, const std::vector<double>& b) {
  double ma = 0, mb = 0;
  for (std::size_t i = 0; i < a.size(); ++i) ma += a[i], mb += b[i];
  ma /= a.size(), mb /= b.size();
  double sab = 0, saa = 0, sbb = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    sab += (a[i] - ma) * (b[i] - mb), saa += (a[i] - ma) * (a[i] - ma),
        sbb += (b[i] - mb) * (b[i] - mb);
  return sab / std::sqrt(saa * sbb);
}

}  // namespace

int main() {
  const auto texture = percept::bench::smooth_noise(1024, 1024, 7, 3);
  const std::vector<double> alphas = {0.0, 0.1, 0.2, 0.3, 0.4, 0.5};
  std::vector<LumaImage> distorted;
  for (double a : alphas) distorted.push_back(octave_blend(texture, a));

  struct Setting {
    int g, tnx, tny;
  };
  const std::vector<Setting> settings = {{8, 4, 4},   {16, 4, 4},  {32, 4, 4}, {64, 4, 4},
                                         {128, 4, 4}, {256, 4, 4}, {32, 1, 1}, {32, 2, 2},
                                         {32, 3, 3},  {32, 6, 6},  {32, 8, 8}, {32, 4, 0}};
  auto series = [&](const AceOptions& o) {
    std::vector<double> v;
    for (const auto& d : distorted) v.push_back(ace(texture, d, o));
    return v;
  };
  const auto reference = series(AceOptions{});
  std::printf(
      "| G | TNX | TNY | T_NGLC | ms (1024² pair) | ACE α=0.3 | r vs G=32,(4,4) | "
      "crop CV α=0.3 |\n|---|---|---|---|---|---|---|---|\n");
  for (const auto& s : settings) {
    AceOptions o;
    o.levels = s.g, o.tnx = s.tnx, o.tny = s.tny;
    const auto t0 = std::chrono::steady_clock::now();
    constexpr int repeats = 3;
    for (int r = 0; r < repeats; ++r) ace(texture, distorted[3], o);
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count() /
        repeats;
    const auto v = series(o);
    std::vector<double> crops;
    for (int k = 0; k < 8; ++k) {
      const int x0 = (k % 4) * 256, y0 = (k / 4) * 512 + 128;
      crops.push_back(ace(crop(texture, x0, y0, 256), crop(distorted[3], x0, y0, 256), o));
    }
    double m = 0, sd = 0;
    for (double c : crops) m += c;
    m /= crops.size();
    for (double c : crops) sd += (c - m) * (c - m);
    sd = std::sqrt(sd / (crops.size() - 1));
    std::printf("| %d | %d | %d | %d | %.1f | %.4f | %.4f | %.3f |\n", s.g, s.tnx, s.tny,
                2 * s.tnx * s.tny + s.tnx + s.tny, ms, v[3], pearson(v, reference), sd / m);
  }
}
