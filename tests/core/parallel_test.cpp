// ParallelFor: every index exactly once for any thread count, the first exception rethrown after
// all threads stop, and a sequential run for one thread or one index.
#include "core/parallel.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

namespace nvh {
namespace core_parallel_test {

TEST(ParallelFor, EveryIndexOnceForAnyThreadCount) {
  for (int threads : {1, 2, 3, 8}) {
    for (size_t n : {size_t{0}, size_t{1}, size_t{7}, size_t{1000}}) {
      std::vector<std::atomic<int>> hits(n);
      ParallelFor(n, threads, [&](size_t i) { ++hits[i]; });
      for (size_t i = 0; i < n; ++i) EXPECT_EQ(hits[i].load(), 1) << threads << " " << i;
    }
  }
}

TEST(ParallelFor, FirstExceptionIsRethrownAfterTheOthersStop) {
  // Bodies that take a while (0.2 ms each, 0.1 s for all on 4 threads): the hand-out stops
  // within a few of them of the failure, even allowing for a first throw's slow unwinding.
  std::atomic<int> ran{0};
  EXPECT_THROW(ParallelFor(2000, 4,
                           [&](size_t i) {
                             ++ran;
                             std::this_thread::sleep_for(std::chrono::microseconds(200));
                             if (i == 10) throw std::runtime_error("line 10 failed");
                           }),
               std::runtime_error);
  EXPECT_LT(ran.load(), 2000);  // the hand-out stopped
  EXPECT_GE(SweepThreads(), 1);
}

}  // namespace core_parallel_test
}  // namespace nvh
