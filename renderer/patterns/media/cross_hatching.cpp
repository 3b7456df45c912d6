// Cross-hatching: the product of two (S2: three) hatch layers, as the thesis's cross-hatching
// style composes its strokes (Appendix B: stroke1 * stroke2).
#include "media/hatching_layer.hpp"

namespace percept::render::patterns::media {

Image make_cross_hatching(int size, int variant, std::uint64_t seed) {
  std::vector<HatchLayer> layers;
  if (variant == 1) {
    layers = {{40.0, 0.12, pi / 4, 0.03, 0.5, 0.12}, {40.0, 0.12, -pi / 4, 0.03, 0.5, 0.12}};
  } else {
    layers = {{56.0, 0.18, 0.0, 0.05, 0.65, 0.15},
              {50.0, 0.18, pi / 3, 0.05, 0.65, 0.15},
              {46.0, 0.18, 2 * pi / 3, 0.05, 0.7, 0.15}};
  }
  Image image(size, size, 0.97f);
  for (std::size_t k = 0; k < layers.size(); ++k) {
    const std::vector<double> ink =
        hatch_ink(size, layers[k], hash_combine({seed, static_cast<std::uint64_t>(k)}));
    for (std::size_t p = 0; p < ink.size(); ++p)
      image.pixels[p] *= static_cast<float>(1.0 - 0.88 * ink[p]);
  }
  return image;
}

}  // namespace percept::render::patterns::media
