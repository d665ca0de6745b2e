// Controller cost per tick: scheduler + per-leg logic + swing + QP balance, on the analytic
// leg model (no plant). Target: <= 20 us per tick.
#include <benchmark/benchmark.h>

#include <random>

#include "footfall/control/locomotion.hpp"
#include "test_legs.hpp"

namespace {

using namespace footfall::control;

// All four legs in stance (stand before the gait starts): QP with 12 variables.
void BM_TickFourStance(benchmark::State& state) {
  ControllerParams p;
  p.gait.t0_s = 1e9;
  LocomotionController c(p);
  ControllerInput in = testing::standing_input(0.0);
  int k = 0;
  for (auto _ : state) {
    in.t_s = 1e-3 * k++;
    in.trunk.w_WB.x() = 0.01 * ((k % 7) - 3);  // vary the wrench a little
    benchmark::DoNotOptimize(c.update(in).tau.data());
  }
}
BENCHMARK(BM_TickFourStance);

// Trot: two legs in stance (QP with 6 variables), two swinging.
void BM_TickTrotTwoStance(benchmark::State& state) {
  ControllerParams p;
  p.gait.t0_s = 0.0;
  LocomotionController c(p);
  ControllerInput in = testing::standing_input(0.0);
  in.command.v_forward = 0.5;
  int k = 0;
  for (auto _ : state) {
    in.t_s = 1e-3 * (k++ % 1000);
    in.trunk.v_WB.x() = 0.5;
    benchmark::DoNotOptimize(c.update(in).tau.data());
  }
}
BENCHMARK(BM_TickTrotTwoStance);

// The QP alone, 4 feet.
void BM_BalanceQpFourFeet(benchmark::State& state) {
  BalanceController bc;
  const ControllerInput in = testing::standing_input(0.0);
  BalanceTarget target;
  target.p_WCom_des = in.trunk.p_WB + Eigen::Vector3d(0.01, 0.0, -0.04);
  target.v_W_des = Eigen::Vector3d(0.3, 0.1, 0);
  for (auto _ : state) benchmark::DoNotOptimize(bc.update(in.trunk, target, in.p_WF, {true, true, true, true}).f_W[0].data());
}
BENCHMARK(BM_BalanceQpFourFeet);

}  // namespace

BENCHMARK_MAIN();
