#pragma once
// The taps of matlabPyrTools' sp5Filters.m (E. P. Simoncelli, 6/96): the steerable pyramid of
// Simoncelli & Freeman 1995 with 6 orientation bands (derivatives of order 5), filters
// designed as in Karasaridis & Simoncelli 1996. Published data, kept once in sp5_filters.cpp
// (tests/fixtures/metrics/make_vif_metrix_fixtures.py reads the same file).
#include <array>
#include <vector>

namespace percept::metrics::detail {

// A square filter; taps[r * size + c] is MATLAB's filt(r + 1, c + 1) (row r, column c).
struct Filter2D {
  int size = 0;
  std::vector<double> taps;
  double at(int r, int c) const { return taps[static_cast<std::size_t>(r) * size + c]; }
};

struct Sp5Filters {
  Filter2D lo0;                  // 5×5 initial low-pass
  Filter2D hi0;                  // 9×9 high-pass residual
  Filter2D lo;                   // 9×9 low-pass before each decimation (2× the listed taps)
  std::array<Filter2D, 6> band;  // 7×7 orientation bands 1..6 (0-based here)
};

const Sp5Filters& sp5_filters();

}  // namespace percept::metrics::detail
