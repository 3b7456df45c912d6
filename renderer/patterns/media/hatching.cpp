// Hatching: thresholded anisotropic Gabor noise (thesis §8.1, Fig. 8.1e): the frequency sets the
// spacing of the hatches, the bandwidth their length and regularity, the threshold the ink.
#include "media/hatching_layer.hpp"

namespace percept::render::patterns::media {

Image make_hatching(int size, int variant, std::uint64_t seed) {
  const HatchLayer layer = variant == 1 ? HatchLayer{44.0, 0.14, pi / 4, 0.04, 0.50, 0.12}
                                        : HatchLayer{60.0, 0.22, 0.42 * pi, 0.06, 0.55, 0.15};
  Image image(size, size, 1.0f);
  const std::vector<double> ink = hatch_ink(size, layer, seed);
  for (std::size_t p = 0; p < ink.size(); ++p)
    image.pixels[p] = static_cast<float>(0.97 - 0.9 * ink[p]);
  return image;
}

}  // namespace percept::render::patterns::media
