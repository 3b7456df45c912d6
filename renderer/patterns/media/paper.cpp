// Paper: a relief lit from the upper left. S1 drawing paper: a fine felt of fibres (random-walk
// curves, the spot noise of Kaplan and Cohen's dynamic canvas) over a soft formation cloud;
// S2 rough watercolour paper: cellular bumps (Worley) with fewer, larger fibres.
#include "media/media_common.hpp"
#include "percept/render/patterns/tileable_noise.hpp"

namespace percept::render::patterns::media {
namespace {

void draw_fibres(Image& height, Rng& rng, int count, double length, double width, double amp) {
  const int size = height.width;
  for (int f = 0; f < count; ++f) {
    const double len = length * rng.uniform(0.5, 1.5);
    const auto curve = random_curve(rng, rng.uniform() * size, rng.uniform() * size,
                                    rng.uniform(0, 2 * pi), len, 0.75, 0.12);
    const double w = width * rng.uniform(0.7, 1.3);
    const double a = amp * rng.uniform(0.5, 1.0) * (rng.uniform() < 0.25 ? -0.6 : 1.0);
    const double reach = 2.5 * w;
    for (const auto& pt : curve) {
      for_box(height, pt[0] - reach, pt[1] - reach, pt[0] + reach, pt[1] + reach,
              [&](float& h, double cx, double cy) {
                const double d2 = (cx - pt[0]) * (cx - pt[0]) + (cy - pt[1]) * (cy - pt[1]);
                const double profile = a * std::exp(-d2 / (2 * w * w));
                if (std::abs(profile) > std::abs(h)) h = static_cast<float>(profile);
              });
    }
  }
}

}  // namespace

Image make_paper(int size, int variant, std::uint64_t seed) {
  const double s = size / 512.0;
  Image fibres(size, size, 0.0f);
  Rng rng(hash_combine({seed, 11}));
  if (variant == 1)
    draw_fibres(fibres, rng, static_cast<int>(3200 * s * s), 36 * s, 0.55 * s, 1.0);
  else
    draw_fibres(fibres, rng, static_cast<int>(500 * s * s), 70 * s, 1.1 * s, 0.7);
  const PeriodicFbm formation(6, 5, 0.55, hash_combine({seed, 12}));
  const PeriodicFbm fine(64, 2, 0.5, hash_combine({seed, 13}));
  const PeriodicWorley bumps(26, hash_combine({seed, 14}), 1.0);
  std::vector<double> height(static_cast<std::size_t>(size) * size);
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      const double u = (x + 0.5) / size, v = (y + 0.5) / size;
      double h = 0.6 * fibres.at(x, y) + 0.15 * fine(u, v);
      if (variant == 2) {
        const WorleySample w = bumps(u, v);
        h += 4.0 * std::sqrt(w.f1 * 26.0) * 0.5 + 0.6 * formation(u, v);
      }
      height[static_cast<std::size_t>(y) * size + x] = h;
    }
  }
  Image image(size, size);
  const double relief = (variant == 1 ? 0.13 : 0.2) / s;
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      auto h = [&](int i, int j) {
        return height[static_cast<std::size_t>(wrap_index(j, size)) * size + wrap_index(i, size)];
      };
      const double gx = h(x + 1, y) - h(x - 1, y), gy = h(x, y + 1) - h(x, y - 1);
      const double u = (x + 0.5) / size, v = (y + 0.5) / size;
      const double cloud = variant == 1 ? 0.035 * formation(u, v) : 0.0;
      image.at(x, y) = static_cast<float>(0.8 + cloud - relief * (gx + gy));
    }
  }
  return image;
}

}  // namespace percept::render::patterns::media
