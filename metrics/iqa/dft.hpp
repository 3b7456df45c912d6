#pragma once
// The 2-D DFTs of WSNR, NQM and the VIF/IFC steerable pyramid: OpenCV's cv::dft, called in the
// dlopen'ed percept-metrics-dft.so so that the metrics without a DFT load no OpenCV (its core
// alone maps ≈20 libraries: BLAS, LAPACK, TBB, X11).
#include <complex>
#include <vector>

namespace percept::metrics::detail {

using Complex = std::complex<double>;

// cv::dft(real h×w, DFT_COMPLEX_OUTPUT): the full h×w spectrum, row-major.
std::vector<Complex> dft_of_real(const double* plane, int h, int w);

// cv::idft(complex h×w, DFT_SCALE | DFT_COMPLEX_OUTPUT), row-major.
std::vector<Complex> scaled_idft(const Complex* spectrum, int h, int w);

}  // namespace percept::metrics::detail

// The module's entry points (dft_module.cpp): `out` holds h·w complex values.
extern "C" void percept_dft_of_real(const double* plane, int h, int w, double* out);
extern "C" void percept_scaled_idft(const double* spectrum, int h, int w, double* out);
