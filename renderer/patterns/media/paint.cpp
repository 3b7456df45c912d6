// Paint: overlapping brush strokes laid in order, each of one tone with bristle streaks along
// it and dry-brush breaks where the paint runs out. S1 long strokes in one general direction;
// S2 short broad dabs in every direction.
#include "media/media_common.hpp"

namespace percept::render::patterns::media {

Image make_paint(int size, int variant, std::uint64_t seed) {
  const double s = size / 512.0;
  Image image(size, size, 0.78f);
  Rng rng(hash_combine({seed, 21}));
  const int strokes = variant == 1 ? 420 : 900;
  constexpr int bristles = 48;
  for (int k = 0; k < strokes; ++k) {
    const double length = s * (variant == 1 ? rng.uniform(70, 170) : rng.uniform(26, 52));
    const double width = s * (variant == 1 ? rng.uniform(9, 18) : rng.uniform(12, 22));
    const double angle = variant == 1 ? 0.45 + 0.22 * rng.normal() : rng.uniform(0, pi);
    const double bend = rng.uniform(-0.25, 0.25);
    const double tone = variant == 1 ? rng.uniform(0.15, 0.85) : rng.uniform(0.25, 0.9);
    const double dry = rng.uniform(0.1, 0.6);
    const double cx = rng.uniform() * size, cy = rng.uniform() * size;
    // Bristle profile across the stroke: smoothed random values in [0, 1].
    double raw[bristles + 2];
    for (double& r : raw) r = rng.uniform();
    double profile[bristles];
    for (int b = 0; b < bristles; ++b) profile[b] = (raw[b] + 2 * raw[b + 1] + raw[b + 2]) / 4;
    const double dx = std::cos(angle), dy = std::sin(angle);
    const double reach = length / 2 + width;
    for_box(image, cx - reach, cy - reach, cx + reach, cy + reach,
            [&](float& pixel, double px, double py) {
              const double ox = px - cx, oy = py - cy;
              const double u = (ox * dx + oy * dy) / (length / 2);
              if (std::abs(u) >= 1) return;
              const double v = (-ox * dy + oy * dx) / (width / 2) - bend * u * u;
              if (std::abs(v) >= 1) return;
              const int b = std::clamp(static_cast<int>((v + 1) / 2 * bristles), 0, bristles - 1);
              const double fibre = profile[b];
              // Paint thins towards the end of the stroke (u = 1): the weak bristles break.
              const double load = dry * (u + 1) / 2;
              double alpha = smoothstep(1.0, 0.8, std::abs(v)) * smoothstep(1.0, 0.75, std::abs(u));
              alpha *= smoothstep(load - 0.08, load + 0.08, fibre);
              const double value = std::clamp(tone * (0.8 + 0.4 * fibre), 0.0, 1.0);
              pixel = static_cast<float>(mix(pixel, value, alpha));
            });
  }
  return image;
}

}  // namespace percept::render::patterns::media
