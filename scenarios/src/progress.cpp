#include "footfall/scenarios/progress.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdlib>

namespace footfall::scenarios {

bool progress_wanted(int flag) {
  if (flag != 0) return flag > 0;
  return ::isatty(STDERR_FILENO) != 0;
}

ProgressTiming progress_timing(bool tty) {
  using clock = std::chrono::steady_clock;
  const char* v = std::getenv("FOOTFALL_PROGRESS_PERIOD_S");
  if (v != nullptr && *v != '\0') {
    char* end = nullptr;
    const double s = std::strtod(v, &end);
    if (*end == '\0' && s > 0 && s <= 60) {
      const auto d = std::chrono::duration_cast<clock::duration>(std::chrono::duration<double>(s));
      return {d, d};
    }
  }
  return {std::chrono::seconds(1), tty ? clock::duration(std::chrono::milliseconds(250))
                                       : clock::duration(std::chrono::milliseconds(5000))};
}

ProgressLine::ProgressLine(std::string label, long long total, double dt, bool enabled,
                           std::FILE* out)
    : label_(std::move(label)), total_(total), dt_(dt), tty_(::isatty(::fileno(out)) != 0),
      out_(out) {
  if (enabled) thread_ = std::thread([this] { loop(); });
}

ProgressLine::ProgressLine(std::string label, long long total, std::string unit, bool enabled,
                           std::FILE* out)
    : label_(std::move(label)), total_(total), dt_(0.0), unit_(std::move(unit)),
      tty_(::isatty(::fileno(out)) != 0), out_(out) {
  if (enabled) thread_ = std::thread([this] { loop(); });
}

ProgressLine::~ProgressLine() {
  if (!thread_.joinable()) return;
  {
    std::lock_guard<std::mutex> lock(mu_);
    stop_ = true;
  }
  cv_.notify_all();
  thread_.join();
}

std::string ProgressLine::format(const std::string& label, long long done, long long total,
                                 double dt, double wall_s) {
  const double rate = wall_s > 0 ? static_cast<double>(done) / wall_s : 0.0;
  char eta[48] = "";
  if (rate > 0) std::snprintf(eta, sizeof eta, ", ~%.1f s left", static_cast<double>(total - done) / rate);
  char buf[256];
  std::snprintf(buf, sizeof buf, "%s: %lld/%lld samples, t = %.3f s, %.0f samples/s%s",
                label.c_str(), done, total, static_cast<double>(done) * dt, rate, eta);
  return buf;
}

std::string ProgressLine::format_count(const std::string& label, long long done, long long total,
                                       const std::string& unit, double wall_s) {
  const double rate = wall_s > 0 ? static_cast<double>(done) / wall_s : 0.0;
  char eta[48] = "";
  if (rate > 0) std::snprintf(eta, sizeof eta, ", ~%.1f s left", static_cast<double>(total - done) / rate);
  char buf[256];
  std::snprintf(buf, sizeof buf, "%s: %lld/%lld %s, %.1f %s/s%s", label.c_str(), done, total,
                unit.c_str(), rate, unit.c_str(), eta);
  return buf;
}

void ProgressLine::loop() {
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  const ProgressTiming timing = progress_timing(tty_);
  auto next = t0 + timing.first;
  const auto period = timing.period;
  auto line_now = [&] {
    const double wall = std::chrono::duration<double>(clock::now() - t0).count();
    const long long done = done_.load(std::memory_order_relaxed);
    return unit_.empty() ? format(label_, done, total_, dt_, wall)
                         : format_count(label_, done, total_, unit_, wall);
  };
  std::unique_lock<std::mutex> lock(mu_);
  while (!cv_.wait_until(lock, next, [this] { return stop_; })) {
    const std::string line = line_now();
    if (tty_)
      std::fprintf(out_, "\r%s\033[K", line.c_str());
    else
      std::fprintf(out_, "%s\n", line.c_str());
    std::fflush(out_);
    drawn_ = true;
    next += period;
  }
  if (tty_) {
    if (drawn_) std::fputs("\r\033[K", out_);
  } else {
    std::fprintf(out_, "%s\n", line_now().c_str());  // the last count, also for short runs
  }
  std::fflush(out_);
}

}  // namespace footfall::scenarios
