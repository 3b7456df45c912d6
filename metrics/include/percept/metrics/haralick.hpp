#pragma once
// Haralick features of a normalised GLCM, with scikit-image 0.19 graycoprops conventions
// (i = row = reference level, j = column = neighbour level).
#include <vector>

namespace percept::metrics {

struct HaralickFeatures {
  double contrast = 0;       // Σ P (i-j)²
  double dissimilarity = 0;  // Σ P |i-j|
  double homogeneity = 0;    // Σ P / (1 + (i-j)²)
  double asm_ = 0;           // angular second moment Σ P²
  double energy = 0;         // sqrt(ASM)
  double correlation = 0;    // Σ P (i-μi)(j-μj) / (σi σj); 1 when σi or σj < 1e-15 (skimage)
  double entropy = 0;        // -Σ P ln P over P > 0 (natural log; not in skimage 0.19)
};

// `p` is a levels×levels matrix; like graycoprops it is first divided by its sum.
HaralickFeatures haralick(const std::vector<double>& p, int levels);

}  // namespace percept::metrics
