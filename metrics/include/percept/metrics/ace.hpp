#pragma once
// Average co-occurrence error of Copeland et al. (thesis §10.3.2):
//   ACE = 1/T_NGLC Σ_{d∈D} Σ_ij |P¹_d(i,j) − P²_d(i,j)|
// over the thesis displacement set D(TNX, TNY). P are normalised GLCMs (sum 1), so images of
// different sizes compare; ACE lies in [0, 2]. raw_counts uses the formula as printed in the
// thesis, with P the raw pair counts (same-size images only; the value scales with image area).
#include "percept/metrics/luma_image.hpp"

namespace percept::metrics {

struct AceOptions {
  int levels = 32;
  int tnx = 4;
  int tny = 4;
  bool raw_counts = false;
  bool symmetric = false;
  unsigned threads = 0;  // 0 = all cores
};

double ace(const LumaImage& a, const LumaImage& b, const AceOptions& options = {});

}  // namespace percept::metrics
