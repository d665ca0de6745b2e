// scenarios/src/parallel.hpp, the pool and ticker of the batch commands (suite, sweep,
// compare-observers, tune, the main job): every index run exactly once on a valid worker slot,
// one worker runs in order on the calling thread, the first exception comes back after every
// index ran, and a ticker ticks until it is destroyed, never after.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

#include "../../scenarios/src/parallel.hpp"

namespace fd = footfall::scenarios::detail;

TEST(ParallelFor, RunsEveryIndexOnceOnAValidSlot) {
  for (int threads : {1, 2, 3, 8}) {
    constexpr std::size_t kN = 1000;
    std::vector<std::atomic<int>> hits(kN);
    std::atomic<int> bad_slot{0};
    fd::parallel_for(kN, threads, [&](std::size_t i, int slot) {
      ++hits[i];
      if (slot < 0 || slot >= threads) ++bad_slot;
    });
    for (std::size_t i = 0; i < kN; ++i) ASSERT_EQ(hits[i].load(), 1) << i << ", " << threads;
    EXPECT_EQ(bad_slot.load(), 0);
  }
  int calls = 0;
  fd::parallel_for(0, 4, [&](std::size_t, int) { ++calls; });
  EXPECT_EQ(calls, 0);
}

TEST(ParallelFor, OneWorkerRunsInOrderOnTheCallingThread) {
  std::vector<std::size_t> order;
  const auto caller = std::this_thread::get_id();
  bool same_thread = true;
  fd::parallel_for(5, 1, [&](std::size_t i, int slot) {
    order.push_back(i);
    same_thread = same_thread && std::this_thread::get_id() == caller && slot == 0;
  });
  EXPECT_EQ(order, (std::vector<std::size_t>{0, 1, 2, 3, 4}));
  EXPECT_TRUE(same_thread);
}

TEST(ParallelFor, RethrowsAfterEveryIndexRan) {
  std::atomic<int> ran{0};
  EXPECT_THROW(fd::parallel_for(50, 4,
                                [&](std::size_t i, int) {
                                  ++ran;
                                  if (i % 10 == 3) throw std::runtime_error("index " + std::to_string(i));
                                }),
               std::runtime_error);
  EXPECT_EQ(ran.load(), 50);
}

TEST(Ticker, TicksUntilDestroyedAndNeverAfter) {
  std::atomic<int> ticks{0};
  {
    fd::Ticker t(std::chrono::milliseconds(1), std::chrono::milliseconds(1), [&] { ++ticks; });
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (ticks.load() < 3 && std::chrono::steady_clock::now() < deadline)
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  const int at_destruction = ticks.load();
  EXPECT_GE(at_destruction, 3);
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  EXPECT_EQ(ticks.load(), at_destruction);
  // A ticker whose first tick is far away is destroyed at once, without ticking.
  std::atomic<int> none{0};
  const auto t0 = std::chrono::steady_clock::now();
  { fd::Ticker t(std::chrono::hours(1), std::chrono::hours(1), [&] { ++none; }); }
  EXPECT_EQ(none.load(), 0);
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(5));
}
