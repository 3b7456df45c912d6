#pragma once
// Local statistics of a pattern from its structure tensor, by normalised convolution inside a
// mask (docs/temporal-metrics.md §Flatness). Shared by flatness and the aperture-robust
// (normal) coherence.
#include <opencv2/core.hpp>

#include "percept/metrics/temporal.hpp"

namespace percept::metrics::temporal {

struct LocalStats {
  cv::Mat frequency, orientation, coherence;  // CV_32F: cycles/px, radians, [0, 1]
  cv::Mat valid;                              // CV_8U
};
LocalStats local_stats(const cv::Mat& image, const cv::Mat& mask, const Options& options);

}  // namespace percept::metrics::temporal
