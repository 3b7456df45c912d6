// Pigments on canvas: a woven canvas (S1 plain weave, S2 twill with its diagonal ribs) whose
// threads wobble slightly, under a watercolour-like wash whose pigments settle in the valleys of
// the weave (granulation) plus fine pigment grains. Thread counts are even integers, so the
// weave wraps exactly.
#include "media/media_common.hpp"
#include "percept/render/patterns/tileable_noise.hpp"

namespace percept::render::patterns::media {

Image make_pigments(int size, int variant, std::uint64_t seed) {
  const int threads = variant == 1 ? 56 : 40;
  const double pitch = static_cast<double>(size) / threads;
  const PeriodicFbm wobble_x(8, 3, 0.5, hash_combine({seed, 31}));
  const PeriodicFbm wobble_y(8, 3, 0.5, hash_combine({seed, 32}));
  const PeriodicFbm wash(variant == 1 ? 3 : 2, 5, 0.6, hash_combine({seed, 33}));
  // Fibre streaks along each thread direction: noise stretched along it.
  const PeriodicPerlin streak_v(threads * 6, threads / 2, hash_combine({seed, 34}));
  const PeriodicPerlin streak_h(threads / 2, threads * 6, hash_combine({seed, 35}));
  const std::vector<double> grains =
      gabor_tile(size, size / 6.0, 0.9, 0.0, pi, hash_combine({seed, 36}), 24);
  Image image(size, size);
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      const double u = (x + 0.5) / size, v = (y + 0.5) / size;
      const double wx = (x + 0.5) / pitch + 0.18 * wobble_x(u, v);
      const double wy = (y + 0.5) / pitch + 0.18 * wobble_y(u, v);
      const double i = std::floor(wx), j = std::floor(wy);
      const double tx = wx - i, ty = wy - j;
      const long long parity = static_cast<long long>(i) + static_cast<long long>(j);
      const bool warp_on_top = variant == 1 ? (parity % 2 == 0) : (((parity % 4) + 4) % 4 < 2);
      const double warp = std::sqrt(std::sin(pi * tx)) * (0.7 + 0.3 * std::sin(pi * ty));
      const double weft = std::sqrt(std::sin(pi * ty)) * (0.7 + 0.3 * std::sin(pi * tx));
      double height = warp_on_top ? std::max(warp, 0.55 * weft) : std::max(weft, 0.55 * warp);
      height *= 1.0 + 0.12 * (warp_on_top ? streak_v(u * threads * 6, v * threads / 2)
                                          : streak_h(u * threads / 2, v * threads * 6));
      const double canvas = 0.5 + 0.42 * height;
      const double density = std::clamp(0.5 + 1.1 * wash(u, v), 0.05, 1.4);
      const double grain = grains[static_cast<std::size_t>(y) * size + x];
      const double absorb =
          (variant == 1 ? 0.9 : 0.75) * density * (0.45 + 0.75 * (1.0 - height)) + 0.12 * grain;
      image.at(x, y) = static_cast<float>(canvas * std::exp(-std::max(absorb, 0.0)));
    }
  }
  return image;
}

}  // namespace percept::render::patterns::media
