// Validation of the opaque instance handles an importer passes in. Process-wide data of this
// shared library (besides the cache of parsed URDFs in estimator_model.cpp): the set of live
// handles (so a NULL, foreign or freed handle is refused without touching freed memory) and
// a short list of recently freed handles with their logger (so a call on a freed instance,
// e.g. a double free, is still reported through the importer's callback). Guarded by a
// mutex; the instances themselves share nothing.
#pragma once

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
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
    for (Freed& f : freed_) {
      if (f.handle == h) f = Freed{};  // the address is live again
    }
  }
  // Hot path (every FMI call): a per-thread cache of the last handle found live, valid while
  // no handle has been retired since (generation counter), avoids the lock.
  bool live(void* h) {
    if (h == nullptr) return false;
    // One thread-local object: one TLS lookup (__tls_get_addr in a shared library) per call.
    struct Cached {
      void* handle = nullptr;
      std::uint64_t generation = 0;
    };
    thread_local Cached cached;
    Cached& c = cached;
    const std::uint64_t g = generation_.load(std::memory_order_acquire);
    if (h == c.handle && c.generation == g) return true;
    std::lock_guard<std::mutex> lock(m_);
    const bool ok = live_.count(h) != 0;
    if (ok) c = {h, generation_.load(std::memory_order_relaxed)};
    return ok;
  }
  // Removes h from the live set; `report` may be called later for misuse of h.
  // Returns false if h was not live.
  bool retire(void* h, Report report) {
    std::lock_guard<std::mutex> lock(m_);
    if (live_.erase(h) == 0) return false;
    generation_.fetch_add(1, std::memory_order_acq_rel);
    freed_[next_freed_] = Freed{h, std::move(report)};  // replaces the oldest
    next_freed_ = (next_freed_ + 1) % kKeepFreed;
    return true;
  }
  // Reports a call on a dead handle through its old logger, if it is remembered.
  void report_dead(void* h, const std::string& message) {
    Report r;
    {
      std::lock_guard<std::mutex> lock(m_);
      for (const Freed& f : freed_) {
        if (f.handle == h && h != nullptr) r = f.report;
      }
    }
    if (r) r(message);
  }

 private:
  static constexpr std::size_t kKeepFreed = 64;
  struct Freed {
    void* handle = nullptr;
    Report report;
  };
  std::mutex m_;
  std::atomic<std::uint64_t> generation_{1};
  std::unordered_set<void*> live_;
  // A ring of the last kKeepFreed retired handles (fixed storage: no allocation per free
  // beyond the report itself).
  std::array<Freed, kKeepFreed> freed_{};
  std::size_t next_freed_ = 0;
};

// One registry per shared library (function-local static: constructed on first use).
inline HandleRegistry& handle_registry() {
  static HandleRegistry r;
  return r;
}

}  // namespace footfall::fmu
