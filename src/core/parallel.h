// A parallel loop over independent indices, for sweeps whose iterations write only their own
// slots (frequency lines, frames). Results are the same bytes for any thread count: each index
// runs the same code on the same inputs, whichever thread takes it.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace nvh {

// Threads for a sweep: the cores, at least 1.
inline int SweepThreads() {
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

// body(i) for i in [0, n), on up to `threads` threads (the calling one included), indices handed
// out one at a time. The first exception thrown by a body stops the hand-out and is rethrown here
// after every thread has finished.
template <typename Body>
void ParallelFor(size_t n, int threads, const Body& body) {
  const size_t workers = std::min<size_t>(n, static_cast<size_t>(std::max(1, threads)));
  if (workers <= 1) {
    for (size_t i = 0; i < n; ++i) body(i);
    return;
  }
  std::atomic<size_t> next{0};
  std::atomic<bool> stop{false};
  std::exception_ptr error;
  std::mutex error_mutex;
  auto work = [&] {
    for (size_t i = next++; i < n && !stop; i = next++) {
      try {
        body(i);
      } catch (...) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
        stop = true;
      }
    }
  };
  std::vector<std::thread> pool;
  for (size_t t = 1; t < workers; ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace nvh
