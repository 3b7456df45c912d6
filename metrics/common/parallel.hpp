#pragma once
// Work sharing over std::thread: tasks are claimed from an atomic counter, so each task runs
// exactly once and results that are stored per task stay independent of the thread count.
#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace percept::metrics::detail {

inline unsigned resolve_threads(unsigned threads) {
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  return threads;
}

// True on the threads of a running parallel_for (the caller's included).
inline bool& inside_parallel_for() {
  thread_local bool inside = false;
  return inside;
}

// Calls task(i) for i in [0, n) on up to `threads` threads (0 = all cores). The first
// exception thrown by a task is rethrown here after all threads stop. Nested calls (a metric's
// own parallel loop inside batch mode's loop over pairs) run on the calling thread: the outer
// loop already uses the cores, and more threads would only compete for them.
template <class Task>
void parallel_for(std::size_t n, unsigned threads, Task&& task) {
  const unsigned workers =
      inside_parallel_for()
          ? 1u
          : static_cast<unsigned>(std::min<std::size_t>(resolve_threads(threads), n));
  if (workers <= 1) {
    for (std::size_t i = 0; i < n; ++i) task(i);
    return;
  }
  std::atomic<std::size_t> next{0};
  std::exception_ptr error;
  std::mutex error_mutex;
  auto work = [&] {
    inside_parallel_for() = true;
    for (std::size_t i; (i = next.fetch_add(1)) < n;) {
      try {
        task(i);
      } catch (...) {
        std::lock_guard lock(error_mutex);
        if (!error) error = std::current_exception();
        next = n;
      }
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < workers; ++t) pool.emplace_back(work);
  work();
  inside_parallel_for() = false;  // the caller's thread leaves the loop
  for (auto& thread : pool) thread.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace percept::metrics::detail
