#include "dft.hpp"

#include "percept/core/companion.hpp"

namespace percept::metrics::detail {
namespace {

using Entry = void (*)(const double*, int, int, double*);

struct Module {
  Entry dft, idft;
};

// Loaded at the first DFT (thread-safe: batch runs metrics in parallel).
const Module& module() {
  static const Module loaded{
      reinterpret_cast<Entry>(companion_symbol("percept-metrics-dft.so", "percept_dft_of_real")),
      reinterpret_cast<Entry>(companion_symbol("percept-metrics-dft.so", "percept_scaled_idft"))};
  return loaded;
}

}  // namespace

std::vector<Complex> dft_of_real(const double* plane, int h, int w) {
  std::vector<Complex> out(static_cast<std::size_t>(h) * w);
  module().dft(plane, h, w, reinterpret_cast<double*>(out.data()));
  return out;
}

std::vector<Complex> scaled_idft(const Complex* spectrum, int h, int w) {
  std::vector<Complex> out(static_cast<std::size_t>(h) * w);
  module().idft(reinterpret_cast<const double*>(spectrum), h, w,
                reinterpret_cast<double*>(out.data()));
  return out;
}

}  // namespace percept::metrics::detail
