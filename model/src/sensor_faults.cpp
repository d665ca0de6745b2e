// SensorFaultInjector (sensors.hpp): dropouts and NaN bursts between the sensors and the
// estimator, on a seeded, precomputed schedule.
#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

#include "footfall/model/sensors.hpp"

namespace footfall::model {
namespace {

[[noreturn]] void bad(const std::string& field, const std::string& rule, double value) {
  std::ostringstream os;
  os << "SensorFaultParams." << field << " must be " << rule << " (got " << value << ")";
  throw std::invalid_argument(os.str());
}

bool valid_groups(unsigned g) { return g != 0 && (g & ~static_cast<unsigned>(kSensorAll)) == 0; }

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// 53-bit uniform in [0, 1).
double uniform(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * (1.0 / 9007199254740992.0);
}

}  // namespace

void SensorFaultParams::validate() const {
  for (std::size_t i = 0; i < events.size(); ++i) {
    const SensorFaultEvent& e = events[i];
    const std::string f = "events[" + std::to_string(i) + "].";
    if (!std::isfinite(e.t_start_s) || e.t_start_s < 0) bad(f + "t_start_s", "finite and >= 0", e.t_start_s);
    if (e.samples < 1 || e.samples > 1'000'000) bad(f + "samples", "in [1, 1e6]", e.samples);
    if (e.kind != SensorFaultKind::kDropout && e.kind != SensorFaultKind::kNanBurst)
      bad(f + "kind", "0 (dropout) or 1 (NaN burst)", static_cast<int>(e.kind));
    if (!valid_groups(e.groups)) bad(f + "groups", "a non-empty subset of kSensorAll (1..15)", e.groups);
  }
  if (!std::isfinite(burst_rate_hz) || burst_rate_hz < 0 || burst_rate_hz > 1000)
    bad("burst_rate_hz", "in [0, 1000]", burst_rate_hz);
  if (burst_rate_hz > 0) {
    if (burst_min_samples < 1) bad("burst_min_samples", ">= 1", burst_min_samples);
    if (burst_max_samples < burst_min_samples || burst_max_samples > 1'000'000)
      bad("burst_max_samples", "in [burst_min_samples, 1e6]", burst_max_samples);
    if (!(dropout_fraction >= 0 && dropout_fraction <= 1))
      bad("dropout_fraction", "in [0, 1]", dropout_fraction);
    if (!valid_groups(random_groups))
      bad("random_groups", "a non-empty subset of kSensorAll (1..15)", random_groups);
    if (!std::isfinite(t_begin_s) || t_begin_s < 0) bad("t_begin_s", "finite and >= 0", t_begin_s);
    if (!(t_end_s > t_begin_s)) bad("t_end_s", "> t_begin_s", t_end_s);
  }
}

SensorFaultInjector::SensorFaultInjector(const SensorFaultParams& params, double dt,
                                         long num_samples)
    : pattern_rng_(params.seed ^ 0x9E3779B97F4A7C15ull) {
  params.validate();
  if (!(dt > 0) || !std::isfinite(dt))
    throw std::invalid_argument("SensorFaultInjector: dt must be finite and > 0");
  for (const SensorFaultEvent& e : params.events) {
    const long b = std::lround(e.t_start_s / dt);
    bursts_.push_back({b, b + e.samples, e.kind, e.groups});
  }
  if (params.burst_rate_hz > 0) {
    std::mt19937_64 rng(params.seed);
    const double p_start = std::min(1.0, params.burst_rate_hz * dt);
    const long k0 = static_cast<long>(std::ceil(params.t_begin_s / dt - 1e-9));
    const double k_end_d = std::isfinite(params.t_end_s) ? std::ceil(params.t_end_s / dt - 1e-9)
                                                        : static_cast<double>(num_samples);
    const long k1 = static_cast<long>(std::min<double>(k_end_d, static_cast<double>(num_samples)));
    const unsigned span = static_cast<unsigned>(params.burst_max_samples - params.burst_min_samples + 1);
    for (long k = k0; k < k1;) {
      if (uniform(rng) >= p_start) {
        ++k;
        continue;
      }
      const int len = params.burst_min_samples +
                      static_cast<int>(std::min<double>(span - 1, std::floor(uniform(rng) * span)));
      const SensorFaultKind kind = uniform(rng) < params.dropout_fraction
                                       ? SensorFaultKind::kDropout
                                       : SensorFaultKind::kNanBurst;
      unsigned groups = 0;
      while (groups == 0) {
        for (unsigned bit = 1; bit <= kSensorAll; bit <<= 1)
          if ((params.random_groups & bit) && uniform(rng) < 0.5) groups |= bit;
      }
      bursts_.push_back({k, k + len, kind, groups});
      k += len;
    }
  }
  std::stable_sort(bursts_.begin(), bursts_.end(),
                   [](const SensorFaultBurst& a, const SensorFaultBurst& b) { return a.begin < b.begin; });
  // Distinct covered samples within [0, num_samples).
  long covered_to = 0;
  for (const SensorFaultBurst& b : bursts_) {
    const long lo = std::max(b.begin, covered_to), hi = std::min(b.end, num_samples);
    if (hi > lo) scheduled_samples_ += hi - lo;
    covered_to = std::max(covered_to, b.end);
  }
}

double SensorFaultInjector::draw_uniform() { return uniform(pattern_rng_); }

bool SensorFaultInjector::covers(long k) const {
  for (const SensorFaultBurst& b : bursts_) {
    if (b.begin > k) break;
    if (k < b.end) return true;
  }
  return false;
}

bool SensorFaultInjector::apply(long k, MeasuredSample& m) {
  bool hit = false;
  for (const SensorFaultBurst& b : bursts_) {
    if (b.begin > k) break;
    if (k >= b.end) continue;
    hit = true;
    // Views of each group's values.
    struct Span {
      double* p;
      int n;
    };
    auto corrupt = [&](std::initializer_list<Span> spans) {
      if (b.kind == SensorFaultKind::kDropout) {
        for (const Span& s : spans) std::fill(s.p, s.p + s.n, kNaN);
        return;
      }
      int total = 0;
      for (const Span& s : spans) total += s.n;
      // A random non-empty subset: each value with probability 1/4, and one forced.
      const int forced = std::min(total - 1, static_cast<int>(draw_uniform() * total));
      int idx = 0;
      for (const Span& s : spans) {
        for (int i = 0; i < s.n; ++i, ++idx) {
          if (idx != forced && draw_uniform() >= 0.25) continue;
          const double u = draw_uniform();
          s.p[i] = u < 0.5 ? kNaN : (u < 0.75 ? kInf : -kInf);
        }
      }
    };
    if (b.groups & kSensorEncoders) {
      corrupt({{m.q.data(), kNumJoints}, {m.qd.data(), kNumJoints}});
      if (b.kind == SensorFaultKind::kDropout) m.qd_valid = false;
    }
    if (b.groups & kSensorTorque) corrupt({{m.tau.data(), kNumJoints}});
    if (b.groups & kSensorImu) {
      corrupt({{m.quat_WB.coeffs().data(), 4}, {m.w_B.data(), 3}});
      // The accelerometer reads NaN whenever the IMU is hit (no draws: the corruption pattern
      // of the other values stays what it was before the accelerometer existed).
      m.f_B.setConstant(kNaN);
    }
    if (b.groups & kSensorTrunk) corrupt({{m.p_WB.data(), 3}, {m.v_WB.data(), 3}});
  }
  if (hit) ++corrupted_;
  return hit;
}

}  // namespace footfall::model
