// Validation of the opaque instance handles an importer passes in. The FMU's only
// process-wide data: the set of live handles of this shared library (so a NULL, foreign or
// freed handle is refused without touching freed memory) and a short list of recently freed
// handles with their logger (so a call on a freed instance, e.g. a double free, is still
// reported through the importer's callback). Guarded by a mutex; the instances themselves
// share nothing.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <functional>
#include <mutex>
#include <string>
#include <unordered_set>

namespace footfall::fmu {

class HandleRegistry {
 public:
  using Report = std::function<void(const std::string&)>;

  void add(void* h) {
    std::lock_guard<std::mutex> lock(m_);
    live_.insert(h);
    for (auto it = freed_.begin(); it != freed_.end();) {
      it = it->handle == h ? freed_.erase(it) : std::next(it);
    }
  }
  // Hot path (every FMI call): a per-thread cache of the last handle found live, valid while
  // no handle has been retired since (generation counter), avoids the lock.
  bool live(void* h) {
    if (h == nullptr) return false;
    thread_local void* cached = nullptr;
    thread_local std::uint64_t cached_generation = 0;
    const std::uint64_t g = generation_.load(std::memory_order_acquire);
    if (h == cached && cached_generation == g) return true;
    std::lock_guard<std::mutex> lock(m_);
    const bool ok = live_.count(h) != 0;
    if (ok) {
      cached = h;
      cached_generation = generation_.load(std::memory_order_relaxed);
    }
    return ok;
  }
  // Removes h from the live set; `report` may be called later for misuse of h.
  // Returns false if h was not live.
  bool retire(void* h, Report report) {
    std::lock_guard<std::mutex> lock(m_);
    if (live_.erase(h) == 0) return false;
    generation_.fetch_add(1, std::memory_order_acq_rel);
    freed_.push_back({h, std::move(report)});
    if (freed_.size() > kKeepFreed) freed_.pop_front();
    return true;
  }
  // Reports a call on a dead handle through its old logger, if it is remembered.
  void report_dead(void* h, const std::string& message) {
    Report r;
    {
      std::lock_guard<std::mutex> lock(m_);
      for (const auto& f : freed_) {
        if (f.handle == h) r = f.report;
      }
    }
    if (r) r(message);
  }

 private:
  static constexpr std::size_t kKeepFreed = 64;
  struct Freed {
    void* handle;
    Report report;
  };
  std::mutex m_;
  std::atomic<std::uint64_t> generation_{1};
  std::unordered_set<void*> live_;
  std::deque<Freed> freed_;
};

// One registry per shared library (function-local static: constructed on first use).
inline HandleRegistry& handle_registry() {
  static HandleRegistry r;
  return r;
}

}  // namespace footfall::fmu
