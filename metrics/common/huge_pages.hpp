#pragma once
// Large std::vector scratch planes (the quality metrics' detail::Plane) filled right after
// allocation: on Linux, ask for transparent huge pages before the first touch. Under a
// hypervisor each 4 KiB page fault costs ~10 µs. Only the 2 MiB-aligned middle of malloc's block
// can become huge pages (an 8 MiB buffer: 5.5 ms to touch instead of 21 ms); buffers whose type
// may change use percept/metrics/large_buffer.hpp instead, which aligns the whole block
// (0.5 ms), as the GLCM's quantised images do.
#include <cstddef>
#include <cstdint>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace percept::metrics::detail {

// A vector of n value-initialised elements whose storage was advised for huge pages (a hint:
// where the kernel ignores it, the vector is the same, only slower to touch).
template <class T>
std::vector<T> huge_page_vector(std::size_t n) {
  std::vector<T> v;
  v.reserve(n);  // allocates (a fresh mapping for large n) without touching the pages
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::uintptr_t huge = std::uintptr_t{2} << 20;
  const auto begin = reinterpret_cast<std::uintptr_t>(v.data());
  const std::uintptr_t first = (begin + huge - 1) & ~(huge - 1);
  const std::uintptr_t last = (begin + n * sizeof(T)) & ~(huge - 1);
  if (last > first) madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
#endif
  v.resize(n);
  return v;
}

}  // namespace percept::metrics::detail
