#include "footfall/control/gait.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace footfall::control {

std::string_view gait_name(GaitType gait) {
  switch (gait) {
    case GaitType::kStand: return "stand";
    case GaitType::kTrot: return "trot";
    case GaitType::kPace: return "pace";
    case GaitType::kBound: return "bound";
    case GaitType::kWalk: return "walk";
  }
  return "?";
}

GaitParams GaitParams::make(GaitType gait, double t0_s) {
  GaitParams p;
  p.t0_s = t0_s;
  switch (gait) {
    case GaitType::kStand: p.period_s = 0.5; p.duty = 1.0; p.offsets = {0, 0, 0, 0}; break;
    case GaitType::kTrot: p.period_s = 0.5; p.duty = 0.5; p.offsets = {0, 0.5, 0.5, 0}; break;
    case GaitType::kPace: p.period_s = 0.5; p.duty = 0.5; p.offsets = {0, 0.5, 0, 0.5}; break;
    case GaitType::kBound: p.period_s = 0.4; p.duty = 0.4; p.offsets = {0, 0, 0.5, 0.5}; break;
    case GaitType::kWalk: p.period_s = 0.8; p.duty = 0.75; p.offsets = {0, 0.5, 0.25, 0.75}; break;
  }
  return p;
}

void GaitParams::validate() const {
  auto bad = [](const std::string& what, double v) {
    throw std::invalid_argument("gait: " + what + " (got " + std::to_string(v) + ")");
  };
  if (!(period_s > 0 && period_s <= 10)) bad("period_s must be in (0, 10] s", period_s);
  if (!(duty > 0 && duty <= 1)) bad("duty must be in (0, 1]", duty);
  for (int i = 0; i < kNumLegs; ++i)
    if (!(offsets[i] >= 0 && offsets[i] < 1))
      bad("offsets[" + std::to_string(i) + "] must be in [0, 1)", offsets[i]);
  if (!std::isfinite(t0_s)) bad("t0_s must be finite", t0_s);
}

GaitScheduler::GaitScheduler(const GaitParams& params) : params_(params) { params_.validate(); }

namespace {
// frac(x) in [0, 1), robust to x slightly below an integer by round-off.
double frac(double x) {
  double f = x - std::floor(x);
  return f >= 1.0 ? 0.0 : f;
}
}  // namespace

GaitState GaitScheduler::evaluate(double t_s) const {
  const auto& p = params_;
  GaitState out;
  const double stance = p.duty * p.period_s;
  const double swing = (1.0 - p.duty) * p.period_s;
  const double inf = std::numeric_limits<double>::infinity();
  if (t_s < p.t0_s) {
    for (auto& leg : out.legs) {
      leg.stance_duration_s = stance;
      leg.swing_duration_s = swing;
      leg.time_left_s = inf;
    }
    return out;
  }
  out.phi = frac((t_s - p.t0_s) / p.period_s);
  for (int i = 0; i < kNumLegs; ++i) {
    LegPhase& leg = out.legs[i];
    leg.phase = frac(out.phi + p.offsets[i]);
    leg.stance_duration_s = stance;
    leg.swing_duration_s = swing;
    if (p.duty >= 1.0) {
      leg.s_phi = true;
      leg.subphase = leg.phase;
      leg.time_left_s = inf;
    } else if (leg.phase < p.duty) {
      leg.s_phi = true;
      leg.subphase = leg.phase / p.duty;
      leg.time_left_s = (p.duty - leg.phase) * p.period_s;
    } else {
      leg.s_phi = false;
      leg.subphase = std::min((leg.phase - p.duty) / (1.0 - p.duty), std::nextafter(1.0, 0.0));
      leg.time_left_s = (1.0 - leg.phase) * p.period_s;
    }
  }
  return out;
}

}  // namespace footfall::control
