#pragma once
// An allocator for large buffers that are written right after allocation (quantised images, the
// quality metrics' planes). Under a hypervisor each 4 KiB page fault costs ~10 µs: touching a
// fresh 8 MiB buffer took 21 ms with 4 KiB pages, 5.5 ms with huge pages only where malloc's
// block happened to be aligned, 0.5 ms when the whole buffer is 2 MiB-aligned huge pages.
// Zeroed = false: elements are default-initialised, so `resize(n)` leaves them unspecified
// until written (no zeroing pass); true: value-initialised, as with std::allocator.
#include <cstddef>
#include <cstdlib>
#include <new>
#include <utility>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace percept::metrics {

template <class T, bool Zeroed = false>
struct LargeBufferAllocator {
  using value_type = T;
  template <class U>
  struct rebind {
    using other = LargeBufferAllocator<U, Zeroed>;
  };
  static constexpr std::size_t kHugePage = std::size_t{2} << 20;

  LargeBufferAllocator() = default;
  template <class U>
  LargeBufferAllocator(const LargeBufferAllocator<U, Zeroed>&) noexcept {}

  T* allocate(std::size_t n) {
    const std::size_t bytes = n * sizeof(T);
    if (bytes < kHugePage) return static_cast<T*>(::operator new(bytes));
    const std::size_t rounded = (bytes + kHugePage - 1) / kHugePage * kHugePage;
    void* p = std::aligned_alloc(kHugePage, rounded);
    if (!p) throw std::bad_alloc();
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    madvise(p, rounded, MADV_HUGEPAGE);  // a hint: where ignored, only slower to touch
#endif
    return static_cast<T*>(p);
  }
  void deallocate(T* p, std::size_t n) noexcept {
    if (n * sizeof(T) < kHugePage)
      ::operator delete(p);
    else
      std::free(p);
  }

  template <class U>
  void construct(U* p) noexcept(noexcept(U())) {
    if constexpr (Zeroed)
      ::new (static_cast<void*>(p)) U();
    else
      ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }

  friend bool operator==(const LargeBufferAllocator&, const LargeBufferAllocator&) { return true; }
};

}  // namespace percept::metrics
