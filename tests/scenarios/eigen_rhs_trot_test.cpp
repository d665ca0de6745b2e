// The closed-loop trot (the real master loop, run_simulation: sensors with quantized
// encoders, trunk-state filter, estimator, controller) with the plant's two right-hand sides,
// Simbody's (default) and the Eigen one (IntegratorConfig::rhs = kEigen). The two evaluate the
// same model to round-off (tests/model/eigen_rhs_test.cpp), so their trajectories may differ
// only as much as any two runs whose integrators take different steps. The outside fact is
// that floor: the same Simbody plant at perturbed rtol (by 1e-9 relative and by +-10 %), i.e.
// the closed loop's own sensitivity to integration error (chaotic: an encoder count that flips
// changes every later torque). Compared: the trunk position and the true foot heights (the
// trace holds no joint angles; a foot height moves 0.35 m per rad of hip or knee).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "closed_loop_test_util.hpp"

namespace footfall::scenarios::test {
namespace {

struct Distance {
  double trunk = 0, foot = 0;  // max over the run [m]
};

Distance distance(const SimulationResult& a, const SimulationResult& b) {
  Distance d;
  EXPECT_EQ(a.trace.size(), b.trace.size());
  for (size_t k = 0; k < a.trace.size() && k < b.trace.size(); ++k) {
    d.trunk = std::max(d.trunk, (a.trace[k].p_WB - b.trace[k].p_WB).norm());
    for (int leg = 0; leg < kNumLegs; ++leg)
      d.foot =
          std::max(d.foot, std::abs(a.trace[k].legs[leg].p_z_true - b.trace[k].legs[leg].p_z_true));
  }
  return d;
}

SimulationResult run(const char* tag, double rtol, model::IntegratorConfig::Rhs rhs, bool moving) {
  SimulationConfig cfg = closed_loop_config(control::ControlMode::kTimed, 3.0, 1.0);
  if (moving) cfg.command.v_forward = 0.5;
  cfg.record_trace = true;
  cfg.plant.integrator.rtol = rtol;
  cfg.plant.integrator.rhs = rhs;
  return run_closed_loop(tag, cfg);
}

void compare(bool moving) {
  using Rhs = model::IntegratorConfig::Rhs;
  const SimulationResult simbody = run("simbody", 1e-3, Rhs::kSimbody, moving);
  const SimulationResult eigen = run("eigen", 1e-3, Rhs::kEigen, moving);
  EXPECT_FALSE(eigen.locomotion.fell);
  const Distance d = distance(simbody, eigen);
  // The floor: the largest distance of the Simbody run from the same plant at perturbed
  // tolerances, 1e-9 relative (a round-off-sized change) and +-10 %.
  Distance f;
  for (const double rtol : {1e-3 * (1 + 1e-9), 1.1e-3, 0.9e-3}) {
    const Distance p =
        distance(simbody, run("simbody_perturbed_rtol", rtol, Rhs::kSimbody, moving));
    std::printf("floor, simbody rtol %.10g: trunk %.3g m, foot %.3g m\n", rtol, p.trunk, p.foot);
    f.trunk = std::max(f.trunk, p.trunk);
    f.foot = std::max(f.foot, p.foot);
  }
  std::printf(
      "3 s trot%s: eigen - simbody: trunk %.3g m, foot %.3g m; floor: trunk %.3g m, foot "
      "%.3g m\n",
      moving ? " at 0.5 m/s" : " in place", d.trunk, d.foot, f.trunk, f.foot);
  // The bound: 2x the floor plus 1 mm. The floor is a sample of the loop's sensitivity (a
  // round-off-sized rtol change alone moved the 0.5 m/s trunk 2-5 mm from the tight run), so
  // the Eigen run's distance scatters as much; a lost force term would move the trunk by
  // centimetres within the first second.
  EXPECT_LT(d.trunk, 2 * f.trunk + 1e-3);
  EXPECT_LT(d.foot, 2 * f.foot + 1e-3);
}

TEST(EigenRhsTrot, InPlaceWithinTheIntegrationFloor) { compare(false); }
TEST(EigenRhsTrot, ForwardWithinTheIntegrationFloor) { compare(true); }

}  // namespace
}  // namespace footfall::scenarios::test
