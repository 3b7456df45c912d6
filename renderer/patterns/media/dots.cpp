// Dots: stipples at Poisson-disk (blue-noise) positions on the torus, each an ink dot with a
// slightly irregular rim. S1 small dense stipples; S2 larger, sparser dots of varied size.
#include "media/media_common.hpp"
#include "percept/render/patterns/poisson_disk.hpp"

namespace percept::render::patterns::media {

Image make_dots(int size, int variant, std::uint64_t seed) {
  const double spacing = size * (variant == 1 ? 0.024 : 0.052);
  const double rmin = spacing * (variant == 1 ? 0.26 : 0.18);
  const double rmax = spacing * (variant == 1 ? 0.36 : 0.44);
  Image image(size, size, 0.96f);
  Rng rng(hash_combine({seed, 7}));
  for (const Point2& p : periodic_poisson_disk(size, spacing, seed)) {
    const double radius = rng.uniform(rmin, rmax);
    const double ink = rng.uniform(0.78, 0.95);
    const double ph1 = rng.uniform(0, 2 * pi), ph2 = rng.uniform(0, 2 * pi);
    const double bump = variant == 1 ? 0.12 : 0.08;
    const double reach = radius * (1 + 2 * bump) + 1;
    for_box(image, p.x - reach, p.y - reach, p.x + reach, p.y + reach,
            [&](float& pixel, double cx, double cy) {
              const double dx = cx - p.x, dy = cy - p.y;
              const double phi = std::atan2(dy, dx);
              const double rim = radius * (1 + bump * std::sin(3 * phi + ph1) +
                                           0.6 * bump * std::sin(5 * phi + ph2));
              const double cover = std::clamp(rim - std::sqrt(dx * dx + dy * dy) + 0.5, 0.0, 1.0);
              pixel = static_cast<float>(pixel * (1.0 - ink * cover));
            });
  }
  return image;
}

}  // namespace percept::render::patterns::media
