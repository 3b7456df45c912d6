#pragma once
// The procedural gallery of the fractalization study (thesis ch. 10, Fig. 10.2): one tileable
// grayscale texture per class of NPR medium, in two exemplars (variant 1 for set S1, variant 2
// for S2: other parameters and other seeds, not copies). Every texture is exactly periodic on
// its size×size tile (all its randomness lives on integer lattices taken modulo the tile, or is
// splatted with wrap-around) and depends only on (class, variant, size, seed).
#include <cstdint>
#include <string>
#include <vector>

#include "percept/render/patterns/image.hpp"

namespace percept::render::patterns {

enum class MediumClass {
  pigments,  // pigments on canvas
  paint,
  paper,
  hatching,
  cross_hatching,
  dots,
  near_regular,
  irregular,
  noise,
  grid,
};

// The ten classes in the thesis's order (§10.1).
const std::vector<MediumClass>& all_classes();
std::string class_name(MediumClass medium);   // "cross-hatching", "near-regular", ...
std::string class_label(MediumClass medium);  // "Cross-hatching", "Near-regular pattern", ...
// Throws std::invalid_argument listing the names when `name` is none of them.
MediumClass class_from_name(const std::string& name);

struct MediumRequest {
  MediumClass medium = MediumClass::noise;
  int variant = 1;  // 1 (S1) or 2 (S2)
  int size = 512;   // the tile is size×size pixels; features scale with it
  std::uint64_t seed = 1;
};

// Values in [0, 1]. Throws std::invalid_argument for a variant other than 1 or 2 or a size < 16.
Image make_medium(const MediumRequest& request);

// The seed of one class in a set: distinct streams per class from one set seed.
std::uint64_t class_seed(std::uint64_t set_seed, MediumClass medium);

}  // namespace percept::render::patterns
