// Noise: band-limited Gabor noise around mid-gray. S1 isotropic (a ring in the spectrum),
// S2 lower and broader in frequency, loosely oriented.
#include "media/media_common.hpp"

namespace percept::render::patterns::media {

Image make_noise(int size, int variant, std::uint64_t seed) {
  const std::vector<double> n = variant == 1 ? gabor_tile(size, 40.0, 0.45, 0.0, pi, seed, 48)
                                             : gabor_tile(size, 22.0, 0.7, pi / 5, 0.7, seed, 48);
  const double contrast = variant == 1 ? 0.16 : 0.15;
  Image image(size, size);
  for (std::size_t p = 0; p < n.size(); ++p)
    image.pixels[p] = static_cast<float>(0.5 + contrast * n[p]);
  return image;
}

}  // namespace percept::render::patterns::media
