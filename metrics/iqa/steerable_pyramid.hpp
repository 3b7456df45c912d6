#pragma once
// The real steerable pyramid built in the frequency domain (Simoncelli & Freeman 1995; the
// construction of matlabPyrTools' buildSFpyr): raised-cosine radial bands one octave apart,
// angular masks cos^(K−1)(θ − πb/K). Works on any size (no padding); level 0 is full size,
// each next level ceil(size / 2).
#include <vector>

#include "plane.hpp"

namespace percept::metrics::detail {

struct SteerablePyramid {
  std::vector<std::vector<Plane>> bands;  // bands[level][orientation], level 0 the finest
};

// `wanted`: the orientations to compute (all when empty); the others stay empty planes.
SteerablePyramid steerable_pyramid(const Plane& image, int levels, int orientations,
                                   const std::vector<int>& wanted = {});

}  // namespace percept::metrics::detail
