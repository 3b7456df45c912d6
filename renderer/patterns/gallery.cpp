#include "percept/render/patterns/gallery.hpp"

#include <stdexcept>

#include "media/media_common.hpp"

namespace percept::render::patterns {

const std::vector<MediumClass>& all_classes() {
  static const std::vector<MediumClass> classes = {
      MediumClass::pigments,     MediumClass::paint,          MediumClass::paper,
      MediumClass::hatching,     MediumClass::cross_hatching, MediumClass::dots,
      MediumClass::near_regular, MediumClass::irregular,      MediumClass::noise,
      MediumClass::grid};
  return classes;
}

std::string class_name(MediumClass medium) {
  switch (medium) {
    case MediumClass::pigments:
      return "pigments";
    case MediumClass::paint:
      return "paint";
    case MediumClass::paper:
      return "paper";
    case MediumClass::hatching:
      return "hatching";
    case MediumClass::cross_hatching:
      return "cross-hatching";
    case MediumClass::dots:
      return "dots";
    case MediumClass::near_regular:
      return "near-regular";
    case MediumClass::irregular:
      return "irregular";
    case MediumClass::noise:
      return "noise";
    case MediumClass::grid:
      return "grid";
  }
  return "unknown";
}

std::string class_label(MediumClass medium) {
  switch (medium) {
    case MediumClass::pigments:
      return "Pigments on canvas";
    case MediumClass::paint:
      return "Paint";
    case MediumClass::paper:
      return "Paper";
    case MediumClass::hatching:
      return "Hatching";
    case MediumClass::cross_hatching:
      return "Cross-hatching";
    case MediumClass::dots:
      return "Dots";
    case MediumClass::near_regular:
      return "Near-regular pattern";
    case MediumClass::irregular:
      return "Irregular pattern";
    case MediumClass::noise:
      return "Noise";
    case MediumClass::grid:
      return "Grid";
  }
  return "Unknown";
}

MediumClass class_from_name(const std::string& name) {
  std::string names;
  for (MediumClass c : all_classes()) {
    if (class_name(c) == name) return c;
    names += (names.empty() ? "" : ", ") + class_name(c);
  }
  throw std::invalid_argument("unknown texture class '" + name + "' (expected one of " + names +
                              ")");
}

std::uint64_t class_seed(std::uint64_t set_seed, MediumClass medium) {
  return hash_combine({set_seed, 0x6761'6c6c'6572'79ull, static_cast<std::uint64_t>(medium)});
}

Image make_medium(const MediumRequest& r) {
  if (r.variant != 1 && r.variant != 2)
    throw std::invalid_argument("a texture variant is 1 (set S1) or 2 (set S2)");
  if (r.size < 16) throw std::invalid_argument("a gallery texture is at least 16 pixels wide");
  Image image;
  switch (r.medium) {
    case MediumClass::pigments:
      image = media::make_pigments(r.size, r.variant, r.seed);
      break;
    case MediumClass::paint:
      image = media::make_paint(r.size, r.variant, r.seed);
      break;
    case MediumClass::paper:
      image = media::make_paper(r.size, r.variant, r.seed);
      break;
    case MediumClass::hatching:
      image = media::make_hatching(r.size, r.variant, r.seed);
      break;
    case MediumClass::cross_hatching:
      image = media::make_cross_hatching(r.size, r.variant, r.seed);
      break;
    case MediumClass::dots:
      image = media::make_dots(r.size, r.variant, r.seed);
      break;
    case MediumClass::near_regular:
      image = media::make_near_regular(r.size, r.variant, r.seed);
      break;
    case MediumClass::irregular:
      image = media::make_irregular(r.size, r.variant, r.seed);
      break;
    case MediumClass::noise:
      image = media::make_noise(r.size, r.variant, r.seed);
      break;
    case MediumClass::grid:
      image = media::make_grid(r.size, r.variant, r.seed);
      break;
  }
  clamp_unit(image);
  return image;
}

}  // namespace percept::render::patterns
