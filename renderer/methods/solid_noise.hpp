#pragma once
// A periodic solid (3D) Gabor noise on a size³ raster, synthesised from the same Gabor
// parameters as the 2D pattern (frequency and bandwidth rescaled from pixels to voxels):
// g(x) = exp(−π a² |x|²) cos(2π F0 d·x) with d = (cos ω, sin ω, 0) for anisotropic noise or a
// random unit vector for isotropic noise. The kernel is separable as the real part of a product
// of three complex 1D factors, which makes splatting cheap. Normalised to zero mean and unit
// variance per layer; interleaved RGBA (one layer per channel).
#include <cstdint>
#include <vector>

#include "methods/pattern_spec.hpp"

namespace percept::render {

std::vector<float> solid_noise(const PatternSpec& spec, int size, int layers, bool isotropic,
                               std::uint64_t seed);

}  // namespace percept::render
