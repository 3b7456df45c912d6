#pragma once
// Simoncelli's spatial steerable pyramid as matlabPyrTools builds it:
// buildSpyr(im, levels, 'sp5Filters', 'reflect1') with corrDn's 'reflect1' borders.
// Conventions (those of corrDn / convolve.c, rows and columns as MATLAB's):
// - correlation (not convolution): out(r, c) = Σ filt(a, b) · in(r·s + a − h, c·s + b − h),
//   h = ⌊size / 2⌋ (MATLAB's centre ⌊size/2⌋ + 1), s the step;
// - 'reflect1': reflection about the edge sample, which is not repeated (index −1 reads 1,
//   index n reads n − 2);
// - decimation by 2 with start [1 1]: samples 0, 2, 4, … are kept, ⌈n/2⌉ per axis; corrDn
//   computes only those (no full-size intermediate).
// The pyramid: hi0 = corrDn(im, hi0filt), lo = corrDn(im, lo0filt); at each level the 6 band
// filters on lo (full size), then lo = corrDn(lo, lofilt, [2 2]); the last lo is the low-pass
// residual.
#include <vector>

#include "plane.hpp"
#include "sp5_filters.hpp"

namespace percept::metrics::detail {

// corrDn(in, filt, 'reflect1', [step step], [1 1]). Needs each side ≥ ⌊filt.size/2⌋ + 1
// (a single reflection, as corrDn's edge filters assume). Rows in parallel (0 = all cores);
// the result does not depend on the thread count.
Plane corr_dn_reflect1(const Plane& in, const Filter2D& filt, int step, unsigned threads = 0);

// upConv(in, filt, 'reflect1', [step step], [1 1], [height width]) as edges.c's reflect1
// EXPAND case reads: the input upsampled by `step` with zeros onto the width × height grid,
// reflected about the grid's edge samples, convolved with filt (correlation with filt turned
// by a half turn), cropped to the grid. Used by spatial_collapse.
Plane up_conv_reflect1(const Plane& in, const Filter2D& filt, int step, int width, int height);

struct SpatialPyramid {
  Plane highpass;                         // hi0, full size (empty when bands were selected)
  std::vector<std::vector<Plane>> bands;  // bands[level][orientation 0..5], level 0 the finest
  Plane lowpass;                          // residual, ⌈n / 2^levels⌉ (empty when selected)
};

// matlabPyrTools maxPyrHt(size, 9): how many levels buildSpyr allows with sp5Filters.
int spatial_pyramid_max_levels(int width, int height);

// buildSpyr(image, levels, 'sp5Filters', 'reflect1'). `wanted`: the orientations to compute
// (0-based, in buildSpyr's order: band 0 is the horizontal derivative, band 3 the vertical one);
// when not empty, the other bands, the high-pass and the low-pass residual stay empty planes.
// Throws std::invalid_argument above spatial_pyramid_max_levels.
SpatialPyramid spatial_steerable_pyramid(const Plane& image, int levels,
                                         const std::vector<int>& wanted = {});

// reconSpyr: the image back from a full pyramid with up_conv_reflect1 (the sp5 filters are
// designed so that this nearly inverts the analysis).
Plane spatial_collapse(const SpatialPyramid& pyramid);

}  // namespace percept::metrics::detail
