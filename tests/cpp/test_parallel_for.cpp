// core/parallel_for.hpp: each index once on any thread count, the lowest index's exception rethrown,
// `stop` honoured, and the study's per-clip work independent of the thread count.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

#include "core/error.hpp"
#include "core/parallel_for.hpp"

using namespace lieshape;

TEST(ParallelFor, RunsEveryIndexOnceOnAnyThreadCount) {
  for (const int threads : {0, 1, 2, 3, 64}) {
    for (const std::size_t n : {0u, 1u, 7u, 1000u}) {
      std::vector<std::atomic<int>> hits(n);
      parallel_for(n, threads, [&](std::size_t i) { ++hits[i]; });
      for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(hits[i].load(), 1) << "index " << i << ", " << threads << " threads";
    }
  }
  // One thread: in order, on the calling thread.
  std::vector<std::size_t> order;
  parallel_for(5, 1, [&](std::size_t i) { order.push_back(i); });
  EXPECT_EQ(order, (std::vector<std::size_t>{0, 1, 2, 3, 4}));
  EXPECT_THROW(parallel_for(3, -1, [](std::size_t) {}), InvalidArgument);
}

TEST(ParallelFor, RethrowsTheLowestIndexsErrorAndStopsHandingOutIndices) {
  for (const int threads : {1, 2, 4}) {
    std::atomic<int> ran{0};
    try {
      parallel_for(1000000, threads, [&](std::size_t i) {
        ++ran;
        // Later indices take a while, so that a worker descheduled between taking index 5 and
        // throwing (4 threads on a loaded 2-core machine: 1,169 indices had run) cannot let
        // the others run a large share of them.
        if (i > 5) std::this_thread::sleep_for(std::chrono::microseconds(10));
        if (i == 5) throw InvalidArgument("index 5 is bad");
        if (i == 3) {
          // Thrown after index 5's on more than one thread: the lowest index's error still wins.
          if (threads > 1) std::this_thread::sleep_for(std::chrono::milliseconds(20));
          throw InvalidArgument("index 3 is bad");
        }
      });
      ADD_FAILURE() << "expected the body's error";
    } catch (const InvalidArgument& e) {
      EXPECT_STREQ(e.what(), "index 3 is bad");
    }
    // The other workers finish their current index and take no more (far fewer than 1,000,000:
    // 100,000 of them take at least 0.25 s on 4 threads).
    EXPECT_LT(ran.load(), 100000) << threads << " threads";
  }
  // stop: no further index once it says so, and no exception.
  std::atomic<int> ran{0};
  parallel_for(10000, 2, [&](std::size_t) { ++ran; }, [&] { return ran.load() >= 10; });
  EXPECT_GE(ran.load(), 10);
  EXPECT_LT(ran.load(), 100);
}
