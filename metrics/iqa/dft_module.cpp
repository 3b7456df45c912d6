// percept-metrics-dft.so: OpenCV's DFT for the metrics (dft.hpp), loaded only when one needs it.
#include <cstring>

#include <opencv2/core.hpp>

#include "dft.hpp"

namespace {

void copy_out(const cv::Mat& result, int h, int w, double* out) {
  for (int r = 0; r < h; ++r)
    std::memcpy(out + static_cast<std::size_t>(r) * w * 2, result.ptr<double>(r),
                sizeof(double) * 2 * w);
}

}  // namespace

extern "C" __attribute__((visibility("default"))) void percept_dft_of_real(const double* plane,
                                                                           int h, int w,
                                                                           double* out) {
  cv::Mat in(h, w, CV_64F), spectrum;
  for (int r = 0; r < h; ++r)
    std::memcpy(in.ptr<double>(r), plane + static_cast<std::size_t>(r) * w, sizeof(double) * w);
  cv::dft(in, spectrum, cv::DFT_COMPLEX_OUTPUT);
  copy_out(spectrum, h, w, out);
}

extern "C" __attribute__((visibility("default"))) void percept_scaled_idft(const double* spectrum,
                                                                           int h, int w,
                                                                           double* out) {
  cv::Mat in(h, w, CV_64FC2), back;
  for (int r = 0; r < h; ++r)
    std::memcpy(in.ptr<double>(r), spectrum + static_cast<std::size_t>(r) * w * 2,
                sizeof(double) * 2 * w);
  cv::idft(in, back, cv::DFT_SCALE | cv::DFT_COMPLEX_OUTPUT);
  copy_out(back, h, w, out);
}
