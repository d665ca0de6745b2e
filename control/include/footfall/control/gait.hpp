// Periodic phase-based gait scheduler (paper Section II-A, eq. 1).
//
//   phi   = frac((t - t0) / T)                    overall phase in [0, 1)
//   phi_i = frac(phi + offset_i)                  leg i's phase
//   s_phi = 1 (scheduled stance) while phi_i < duty, else 0 (scheduled swing)
//   subphase = phi_i / duty                     in stance   (0 at touchdown, -> 1 at lift-off)
//            = (phi_i - duty) / (1 - duty)      in swing    (0 at lift-off, -> 1 at touchdown)
// Each leg's cycle starts with stance. duty = 1 is the stand gait: always stance, subphase = phi_i.
// Before t0 the scheduler reports the stand (all stance, subphase 0).
// The scheduler is a pure function of t (no state), so a master loop can ask for s_phi and the
// subphase before running the estimator (which needs them) and the controller.
#pragma once

#include <array>
#include <string_view>

#include "footfall/estimator/dynamics_terms.hpp"

namespace footfall::control {

using estimator::kNumLegs;

enum class GaitType { kStand, kTrot, kPace, kBound, kWalk };
std::string_view gait_name(GaitType gait);

// Leg order FR, FL, RR, RL.
struct GaitParams {
  double period_s = 0.5;                        // T [s], (0, 10]
  double duty = 0.5;                            // stance fraction of the cycle, (0, 1]
  std::array<double, kNumLegs> offsets{0.0, 0.5, 0.5, 0.0};  // offset_i, [0, 1)
  double t0_s = 0.0;                            // start of the first cycle [s], finite

  // Defaults of each gait (period, duty, offsets):
  //   stand  0.5 s, 1.0,  (0, 0, 0, 0)
  //   trot   0.5 s, 0.5,  (0, 0.5, 0.5, 0)       diagonal pairs FR+RL, FL+RR
  //   pace   0.5 s, 0.5,  (0, 0.5, 0, 0.5)       lateral pairs FR+RR, FL+RL
  //   bound  0.4 s, 0.4,  (0, 0, 0.5, 0.5)       front pair, then hind pair
  //   walk   0.8 s, 0.75, (0, 0.5, 0.25, 0.75)   lateral-sequence walk: swings RL, FL, RR, FR
  static GaitParams make(GaitType gait, double t0_s = 0.0);
  void validate() const;  // throws std::invalid_argument naming the parameter and value
};

struct LegPhase {
  bool s_phi = true;      // 1 = scheduled stance
  double phase = 0.0;     // phi_i in [0, 1)
  double subphase = 0.0;  // progress through the current stance or swing, [0, 1)
  double stance_duration_s = 0.0;  // duty * T
  double swing_duration_s = 0.0;   // (1 - duty) * T (0 for the stand)
  double time_left_s = 0.0;        // until the current stance or swing ends (inf for stand)
};

struct GaitState {
  double phi = 0.0;  // overall phase
  std::array<LegPhase, kNumLegs> legs{};
};

class GaitScheduler {
 public:
  explicit GaitScheduler(const GaitParams& params = {});  // validates
  GaitState evaluate(double t_s) const;
  const GaitParams& params() const { return params_; }

 private:
  GaitParams params_;
};

}  // namespace footfall::control
