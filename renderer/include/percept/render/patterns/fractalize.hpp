#pragma once
// Static 2D fractalization (thesis ch. 6 and §10.1): T'(x) = Σ_i w_i T(f_i x), the octaves
// T(f x) minified by exact area averaging (box filter over each output pixel's footprint, on
// the periodic or mirrored extension of T), blended linearly (thesis) or with the
// variance-preserving blend of Yu et al. 2010 (thesis eq. 6.1):
//   R' = Σ w_i (R_i − R̂) / sqrt(Σ w_i²) + R̂,   R̂ the mean of the original.
#include <string>
#include <vector>

#include "percept/render/patterns/image.hpp"

namespace percept::render::patterns {

enum class Addressing { periodic, mirrored };
enum class Blend { linear, variance_preserving };
enum class Minification { area, point };  // point: no filtering (for comparisons only)

struct FractalizeOptions {
  // Frequency factors f_i and weights w_i; defaults: α2, α3, α4 of thesis §6.2 at s = 0.
  std::vector<double> scales{1.0, 2.0, 4.0};
  std::vector<double> weights{1.0 / 2.0, 1.0 / 3.0, 1.0 / 6.0};
  Blend blend = Blend::linear;
  Minification minification = Minification::area;
  Addressing addressing = Addressing::periodic;  // mirrored: input not tileable
};

// T(f x) on the same pixel grid as T: pixel (x, y) is the average of the extension of T over
// [f x, f x + f) × [f y, f y + f). Exact for any f > 0 (piecewise-constant T, prefix sums).
Image minify(const Image& texture, double factor, Addressing addressing,
             Minification minification = Minification::area);

// Resamples to width×height by exact area averaging (thumbnails, contact sheets).
Image resize_area(const Image& image, int width, int height);

// Throws std::invalid_argument with one sentence when the options are inconsistent.
void validate(const FractalizeOptions& options);
Image fractalize(const Image& texture, const FractalizeOptions& options);

std::string to_string(Blend blend);
Blend blend_from_string(const std::string& name);  // "linear", "variance-preserving"

}  // namespace percept::render::patterns
