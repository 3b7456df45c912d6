// Irregular pattern: S1 flagstones (periodic Worley cells of varied gray, dark joints between
// them); S2 an organic camouflage of three tones (two thresholded fractal noises).
#include "media/media_common.hpp"
#include "percept/render/patterns/tileable_noise.hpp"

namespace percept::render::patterns::media {

Image make_irregular(int size, int variant, std::uint64_t seed) {
  Image image(size, size);
  if (variant == 1) {
    const PeriodicWorley cells(9, seed, 0.9);
    const PeriodicFbm warp_x(4, 3, 0.5, hash_combine({seed, 1}));
    const PeriodicFbm warp_y(4, 3, 0.5, hash_combine({seed, 2}));
    const PeriodicFbm grain(16, 3, 0.5, hash_combine({seed, 3}));
    const double joint = 3.0 / size;  // joint half-width, tile units
    for (int y = 0; y < size; ++y) {
      for (int x = 0; x < size; ++x) {
        double u = (x + 0.5) / size, v = (y + 0.5) / size;
        const double wu = u + 0.025 * warp_x(u, v), wv = v + 0.025 * warp_y(u, v);
        const WorleySample w = cells(wu, wv);
        const double tone = 0.45 + 0.4 * static_cast<double>(mix64(w.id + seed) >> 40) / 16777216.0;
        const double gap = w.f2 - w.f1;
        const double stone = smoothstep(joint, 2.2 * joint, gap);
        const double value = mix(0.12, tone * (0.92 + 0.08 * grain(u, v)), stone);
        image.at(x, y) = static_cast<float>(value);
      }
    }
    return image;
  }
  const PeriodicFbm light(5, 4, 0.55, hash_combine({seed, 4}));
  const PeriodicFbm dark(6, 4, 0.55, hash_combine({seed, 5}));
  const double edge = 1.5 / size * 8;  // soft edge, in noise units
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      const double u = (x + 0.5) / size, v = (y + 0.5) / size;
      double value = 0.88;
      value = mix(value, 0.55, smoothstep(0.05 - edge, 0.05 + edge, light(u, v)));
      value = mix(value, 0.18, smoothstep(0.2 - edge, 0.2 + edge, dark(u, v)));
      image.at(x, y) = static_cast<float>(value);
    }
  }
  return image;
}

}  // namespace percept::render::patterns::media
