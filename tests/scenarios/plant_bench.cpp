// Plant real-time factor: a 10 s drop-and-stand (joint PD on quantized encoders, penalty
// contact, joint friction) at the default CVODE tolerances, with the trajectory error against
// a tight-tolerance reference run printed beside it. Target: at least 10x real time.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>

#include "footfall/scenarios/stand.hpp"

namespace fs = footfall::scenarios;

namespace {

const fs::StandSummary& reference() {
  static const fs::StandSummary ref = [] {
    fs::StandConfig cfg;
    cfg.duration = 10.0;
    cfg.record_q = true;
    cfg.integrator.rtol = 1e-8;
    cfg.integrator.atol_q = 1e-10;
    cfg.integrator.atol_u = 1e-8;
    cfg.integrator.restart_at_samples = true;
    return fs::run_stand(cfg, std::nullopt);
  }();
  return ref;
}

void BM_Stand10s(benchmark::State& state) {
  fs::StandConfig cfg;
  cfg.duration = 10.0;
  cfg.record_q = true;
  fs::StandSummary s;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    s = fs::run_stand(cfg, std::nullopt);
    state.SetIterationTime(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  const fs::StandSummary& ref = reference();
  double err_pos = 0, err_joint = 0;
  for (size_t k = 0; k < s.q_history.size() && k < ref.q_history.size(); ++k) {
    const Eigen::VectorXd d = s.q_history[k] - ref.q_history[k];
    err_pos = std::max(err_pos, d.segment<3>(4).norm());
    err_joint = std::max(err_joint, d.tail(12).cwiseAbs().maxCoeff());
  }
  state.counters["real_time_factor"] = cfg.duration / s.wall_seconds;
  state.counters["max_trunk_pos_err_m"] = err_pos;
  state.counters["max_joint_err_rad"] = err_joint;
  state.counters["cvode_steps_per_sample"] = double(s.stats.steps) / s.samples;
  state.counters["ref_real_time_factor"] = cfg.duration / ref.wall_seconds;
}
BENCHMARK(BM_Stand10s)->UseManualTime()->Iterations(3)->Unit(benchmark::kSecond);

}  // namespace

BENCHMARK_MAIN();
