// Plant real-time factors at the default CVODE tolerances, each with its trajectory error
// against a tight-tolerance reference run (rtol 1e-8, atol 1e-8, CVODE restarted at every
// sample), and CVODE's work per 1 ms sample:
//  - BM_Stand10s: 10 s drop-and-stand (joint PD on quantized encoders, penalty contact, joint
//    friction, spinning rotors, actuator model). Target: >= 25x real time.
//  - BM_Trot/0, BM_Trot/1: the `footfall trot` scenario (estimator, Kalman trunk state and
//    controller in the loop) in place and at 0.5 m/s, timed mode. Target: >= 8x real time at
//    trunk error <= 5e-4 m. The trace holds the trunk pose and the true foot heights (not the
//    joint angles): the foot-height error stands in for the joints (1e-3 rad at a 0.35 m leg
//    is 3.5e-4 m).
// Counters: real_time_factor (wall), cpu_real_time_factor (process CPU time: the machine is
// shared, so this is the steadier one), steps/rhs/jacobians/error-test failures per sample.
// FOOTFALL_BENCH_TROT_S sets the trot's simulated duration (default 20 s). For tolerance and
// LU-reuse studies the runs' (not the references') integrator settings can be overridden:
// FOOTFALL_BENCH_RTOL, _ATOL_Q, _ATOL_U, _LSETUP (lsetup_max_steps), _DGAMMA (dgamma_lsetup),
// _JAC (jac_max_steps), _DQ=1 (difference-quotient Jacobian), _RESTART=1 (restart_at_samples),
// _RHS=simbody|eigen (IntegratorConfig::rhs; the references stay Simbody's). FOOTFALL_BENCH_FLOOR=1
// also runs a second reference (rtol = atol = 1e-9) and prints its distance from the first: the
// error floor of the chaotic closed loop. FOOTFALL_BENCH_NO_REF=1 skips the trot references
// (speed and CVODE counters only; the errors then read NaN). FOOTFALL_BENCH_URDF=FILE runs the
// trots (runs and references) on that robot (robot.urdf) instead of the embedded Cheetah 3.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <stdexcept>
#include <string>

#include "footfall/scenarios/scenario_file.hpp"
#include "footfall/scenarios/simulation.hpp"
#include "footfall/scenarios/stand.hpp"

namespace fsc = footfall::scenarios;
namespace fm = footfall::model;

namespace {

fm::IntegratorConfig tight() {
  fm::IntegratorConfig c;
  c.rtol = 1e-8;
  c.atol_q = 1e-8;
  c.atol_u = 1e-8;
  c.restart_at_samples = true;
  return c;
}

double env_number(const char* name, double fallback) {
  const char* v = std::getenv(name);
  return v ? std::stod(v) : fallback;
}

// The defaults with the FOOTFALL_BENCH_* overrides.
fm::IntegratorConfig under_test(fm::IntegratorConfig c) {
  c.rtol = env_number("FOOTFALL_BENCH_RTOL", c.rtol);
  c.atol_q = env_number("FOOTFALL_BENCH_ATOL_Q", c.atol_q);
  c.atol_u = env_number("FOOTFALL_BENCH_ATOL_U", c.atol_u);
  c.lsetup_max_steps = long(env_number("FOOTFALL_BENCH_LSETUP", double(c.lsetup_max_steps)));
  c.dgamma_lsetup = env_number("FOOTFALL_BENCH_DGAMMA", c.dgamma_lsetup);
  c.jac_max_steps = long(env_number("FOOTFALL_BENCH_JAC", double(c.jac_max_steps)));
  if (env_number("FOOTFALL_BENCH_DQ", 0) != 0) c.analytic_jacobian = false;
  if (env_number("FOOTFALL_BENCH_RESTART", 0) != 0) c.restart_at_samples = true;
  if (const char* rhs = std::getenv("FOOTFALL_BENCH_RHS")) {
    const std::string r(rhs);
    if (r != "simbody" && r != "eigen")
      throw std::invalid_argument("FOOTFALL_BENCH_RHS must be simbody or eigen, got '" + r + "'");
    c.rhs = r == "eigen" ? fm::IntegratorConfig::Rhs::kEigen : fm::IntegratorConfig::Rhs::kSimbody;
  }
  return c;
}

double cpu_seconds() { return double(std::clock()) / CLOCKS_PER_SEC; }

void put_stats(benchmark::State& state, const fm::IntegratorStats& st, long samples) {
  const double n = double(samples);
  state.counters["steps_per_sample"] = st.steps / n;
  state.counters["rhs_per_sample"] = st.rhs_evals / n;
  state.counters["jac_per_sample"] = st.jac_evals / n;
  state.counters["err_test_fails"] = double(st.error_test_fails);
}

const fsc::StandSummary& stand_reference() {
  static const fsc::StandSummary ref = [] {
    fsc::StandConfig cfg;
    cfg.duration = 10.0;
    cfg.record_q = true;
    cfg.plant.integrator = tight();
    return fsc::run_stand(cfg, std::nullopt);
  }();
  return ref;
}

void BM_Stand10s(benchmark::State& state) {
  fsc::StandConfig cfg;
  cfg.duration = 10.0;
  cfg.record_q = true;
  cfg.plant.integrator = under_test(cfg.plant.integrator);
  fsc::StandSummary s;
  double cpu = 0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = cpu_seconds();
    s = fsc::run_stand(cfg, std::nullopt);
    cpu = cpu_seconds() - c0;
    state.SetIterationTime(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  const fsc::StandSummary& ref = stand_reference();
  double err_pos = 0, err_joint = 0;
  for (size_t k = 0; k < s.q_history.size() && k < ref.q_history.size(); ++k) {
    const Eigen::VectorXd d = s.q_history[k] - ref.q_history[k];
    err_pos = std::max(err_pos, d.segment<3>(4).norm());
    err_joint = std::max(err_joint, d.tail(12).cwiseAbs().maxCoeff());
  }
  state.counters["real_time_factor"] = cfg.duration / s.wall_seconds;
  state.counters["cpu_real_time_factor"] = cfg.duration / cpu;
  state.counters["max_trunk_pos_err_m"] = err_pos;
  state.counters["max_joint_err_rad"] = err_joint;
  put_stats(state, s.stats, s.samples);
}
BENCHMARK(BM_Stand10s)->UseManualTime()->Iterations(3)->Unit(benchmark::kSecond);

double trot_duration() {
  const char* env = std::getenv("FOOTFALL_BENCH_TROT_S");
  return env ? std::stod(env) : 20.0;
}

fsc::SimulationConfig trot_config(bool moving) {
  std::string yaml = "name: trot\nduration: " + std::to_string(trot_duration()) + "\n";
  if (moving) yaml += "command: {v_forward: 0.5}\n";
  if (const char* urdf = std::getenv("FOOTFALL_BENCH_URDF")) {
    std::string quoted;  // YAML single-quoted: ' doubled
    for (const char ch : std::string(urdf)) quoted += ch == '\'' ? std::string("''") : std::string(1, ch);
    yaml += "robot: {urdf: '" + quoted + "'}\n";
  }
  return fsc::parse_scenario(yaml, "plant_bench").config;
}

const fsc::SimulationResult& trot_reference(bool moving) {
  static fsc::SimulationResult ref[2];
  static bool done[2] = {false, false};
  if (!done[moving]) {
    fsc::SimulationConfig cfg = trot_config(moving);
    cfg.plant.integrator = tight();
    ref[moving] = fsc::run_simulation(cfg);
    done[moving] = true;
  }
  return ref[moving];
}

void BM_Trot(benchmark::State& state) {
  const bool moving = state.range(0) != 0;
  fsc::SimulationConfig cfg = trot_config(moving);
  cfg.plant.integrator = under_test(cfg.plant.integrator);
  fsc::SimulationResult r;
  double cpu = 0;
  for (auto _ : state) {
    const double c0 = cpu_seconds();
    r = fsc::run_simulation(cfg);
    cpu = cpu_seconds() - c0;
    state.SetIterationTime(r.wall_s);
  }
  state.counters["fell"] = r.locomotion.fell;
  state.counters["real_time_factor"] = cfg.duration / r.wall_s;
  state.counters["cpu_real_time_factor"] = cfg.duration / cpu;
  put_stats(state, r.integrator, long(r.trace.size()));
  if (env_number("FOOTFALL_BENCH_NO_REF", 0) != 0) {
    state.counters["max_trunk_pos_err_m"] = std::nan("");
    return;
  }
  const fsc::SimulationResult& ref = trot_reference(moving);
  double err_pos = 0, err_rpy = 0, err_foot = 0;
  for (size_t k = 0; k < r.trace.size() && k < ref.trace.size(); ++k) {
    err_pos = std::max(err_pos, (r.trace[k].p_WB - ref.trace[k].p_WB).norm());
    err_rpy = std::max(err_rpy, (r.trace[k].rpy - ref.trace[k].rpy).cwiseAbs().maxCoeff());
    for (int leg = 0; leg < fsc::kNumLegs; ++leg)
      err_foot = std::max(err_foot, std::abs(r.trace[k].legs[leg].p_z_true -
                                             ref.trace[k].legs[leg].p_z_true));
  }
  state.counters["max_trunk_pos_err_m"] = err_pos;
  state.counters["max_trunk_rpy_err_rad"] = err_rpy;
  state.counters["max_foot_z_err_m"] = err_foot;
  if (env_number("FOOTFALL_BENCH_FLOOR", 0) != 0) {
    fsc::SimulationConfig c2 = trot_config(moving);
    c2.plant.integrator = tight();
    c2.plant.integrator.rtol = c2.plant.integrator.atol_q = c2.plant.integrator.atol_u = 1e-9;
    const fsc::SimulationResult ref2 = fsc::run_simulation(c2);
    double floor_pos = 0, floor_foot = 0;
    for (size_t k = 0; k < ref2.trace.size() && k < ref.trace.size(); ++k) {
      floor_pos = std::max(floor_pos, (ref2.trace[k].p_WB - ref.trace[k].p_WB).norm());
      for (int leg = 0; leg < fsc::kNumLegs; ++leg)
        floor_foot = std::max(floor_foot, std::abs(ref2.trace[k].legs[leg].p_z_true -
                                                   ref.trace[k].legs[leg].p_z_true));
    }
    state.counters["floor_trunk_pos_m"] = floor_pos;
    state.counters["floor_foot_z_m"] = floor_foot;
  }
  put_stats(state, r.integrator, long(r.trace.size()));
}
BENCHMARK(BM_Trot)->Arg(0)->Arg(1)->UseManualTime()->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace

BENCHMARK_MAIN();
