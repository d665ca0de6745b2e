// Work sharing for footfall's batch commands (the suite, compare-observers, the main job,
// tune): one pool and one periodic ticker instead of one of each per command. Private to
// scenarios/src.
//
// parallel_for(n, threads, body) calls body(i, slot) exactly once for every i in [0, n), on
// min(threads, n) workers (at least one; the calling thread is worker 0), slot being the
// worker's index (for per-worker counters). Indices are handed out in increasing order, so with
// one worker they run 0, 1, 2, ... on the calling thread. An exception from a body is caught;
// the other indices still run, and the first exception caught is rethrown once all workers have
// finished. A body that must stop early (an interrupt) returns at once for the remaining
// indices.
//
// Ticker calls tick() on its own thread at first, first + period, first + 2 period, ...
// (measured from its construction) until it is destroyed; the destructor wakes and joins it,
// so tick() never runs after the Ticker is gone. tick() must not throw.
#pragma once

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <utility>
#include <vector>

namespace footfall::scenarios::detail {

template <class Body>
void parallel_for(std::size_t n, int threads, Body&& body) {
  if (n == 0) return;
  const int workers = static_cast<int>(std::min<std::size_t>(n, static_cast<std::size_t>(std::max(1, threads))));
  std::atomic<std::size_t> next{0};
  std::exception_ptr first_error;
  std::mutex error_mu;
  const auto work = [&](int slot) {
    for (std::size_t i; (i = next.fetch_add(1)) < n;) {
      try {
        body(i, slot);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(error_mu);
        if (!first_error) first_error = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  pool.reserve(static_cast<std::size_t>(workers - 1));
  for (int slot = 1; slot < workers; ++slot) pool.emplace_back(work, slot);
  work(0);
  for (std::thread& t : pool) t.join();
  if (first_error) std::rethrow_exception(first_error);
}

class Ticker {
 public:
  using clock = std::chrono::steady_clock;
  Ticker(clock::duration first, clock::duration period, std::function<void()> tick)
      : thread_([this, first, period, tick = std::move(tick)] {
          auto due = clock::now() + first;
          std::unique_lock<std::mutex> lock(mu_);
          while (!cv_.wait_until(lock, due, [this] { return stop_; })) {
            lock.unlock();
            tick();
            lock.lock();
            due += period;
          }
        }) {}
  ~Ticker() {
    {
      const std::lock_guard<std::mutex> lock(mu_);
      stop_ = true;
    }
    cv_.notify_all();
    thread_.join();
  }
  Ticker(const Ticker&) = delete;
  Ticker& operator=(const Ticker&) = delete;

 private:
  std::mutex mu_;
  std::condition_variable cv_;
  bool stop_ = false;
  std::thread thread_;  // last: started after the members it uses
};

}  // namespace footfall::scenarios::detail
