#include "footfall/scenarios/compare_observers.hpp"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <stdexcept>
#include <thread>

#include "footfall/scenarios/scenario_file.hpp"
#include "footfall/scenarios/suite.hpp"

namespace footfall::scenarios {
namespace {

struct Job {
  std::string sweep, value;
  SimulationConfig config;
};

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

void set_dt(SimulationConfig& c, double dt) {
  c.dt = dt;
  c.sensors.dt = dt;
  c.estimator.observer.dt = dt;
}

}  // namespace

std::string paper_scenario_path() { return default_suite_dir() + "/paper_flat_trot.yaml"; }

SimulationConfig paper_scenario_config(control::ControlMode mode) {
  return load_scenario_file(paper_scenario_path()).config_for(mode);
}

SimulationConfig observer_comparison_base(double duration) {
  SimulationConfig c = paper_scenario_config(control::ControlMode::kTimed);
  c.name = "observer-comparison";
  if (duration > 0) c.duration = duration;
  c.record_trace = false;
  return c;
}

std::vector<ObserverComparisonRow> compare_observers(const SimulationConfig& base, int threads) {
  std::vector<Job> jobs;
  jobs.push_back({"baseline", "15 Hz, 1 ms, 4096 counts", base});
  for (double hz : {5.0, 30.0, 60.0}) {
    Job j{"cutoff", fmt("%.0f Hz", hz), base};
    j.config.estimator.observer.cutoff_hz = hz;
    jobs.push_back(j);
  }
  for (double dt : {0.5e-3, 2e-3, 4e-3}) {
    Job j{"sample period", fmt("%.1f ms", dt * 1e3), base};
    set_dt(j.config, dt);
    jobs.push_back(j);
  }
  for (int counts : {1024, 16384, 1 << 26}) {
    Job j{"encoder", std::to_string(counts) + " counts/rev", base};
    j.config.sensors.encoder_counts_per_motor_rev = counts;
    jobs.push_back(j);
  }
  {
    Job j{"sensor noise", "none (ideal encoders, no IMU/torque noise)", base};
    j.config.sensors.encoder_counts_per_motor_rev = 1 << 26;
    j.config.sensors.tau_noise_std = 0;
    j.config.sensors.orientation_noise_std = 0;
    j.config.sensors.gyro_noise_std = 0;
    j.config.sensors.gyro_bias_std = 0;
    j.config.sensors.position_noise_std = 0;
    j.config.sensors.velocity_noise_std = 0;
    jobs.push_back(j);
  }
  {
    Job j{"ideal", "no sensor noise, no joint friction", jobs.back().config};
    j.config.joint_friction = false;
    jobs.push_back(j);
    Job f{"ideal", "no noise, no friction, faster trot 0.3 s, 0.5 m/s", j.config};
    f.config.controller.gait.period_s = 0.3;
    f.config.command.v_forward = 0.5;
    jobs.push_back(f);
    Job h{"ideal", "no noise, no friction, 60 Hz cutoff", j.config};
    h.config.estimator.observer.cutoff_hz = 60;
    jobs.push_back(h);
  }
  {
    Job j{"joint friction", "off (sensors as baseline)", base};
    j.config.joint_friction = false;
    jobs.push_back(j);
  }
  for (double vn : {0.0, 0.05}) {
    Job j{"velocity noise", fmt("%.3f m/s", vn), base};
    j.config.sensors.velocity_noise_std = vn;
    jobs.push_back(j);
  }
  {
    Job j{"gait", "faster trot: 0.3 s, 0.5 m/s", base};
    j.config.controller.gait.period_s = 0.3;
    j.config.command.v_forward = 0.5;
    jobs.push_back(j);
  }
  std::vector<ObserverComparisonRow> rows(jobs.size());
  std::vector<std::string> errors(jobs.size());
  std::atomic<size_t> next{0};
  auto worker = [&] {
    for (size_t i = next++; i < jobs.size(); i = next++) {
      try {
        const SimulationResult r = run_simulation(jobs[i].config);
        require_complete(r);
        rows[i] = {jobs[i].sweep, jobs[i].value, r.force, r.locomotion.fell};
      } catch (const std::exception& e) {
        errors[i] = e.what();
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < std::max(1, threads); ++t) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  for (size_t i = 0; i < jobs.size(); ++i)
    if (!errors[i].empty())
      throw std::runtime_error("compare-observers: " + jobs[i].sweep + " = " + jobs[i].value +
                               ": " + errors[i]);
  return rows;
}

std::string observer_comparison_markdown(const std::vector<ObserverComparisonRow>& rows) {
  std::string out =
      "| sweep | value | swing RMS cont. / disc. / integral [N] | settled swing RMS cont. / "
      "disc. / integral [N] | settled ratio cont./disc. | stance RMS cont. / disc. [N] |\n"
      "|---|---|---|---|---|---|\n";
  char buf[512];
  for (const auto& r : rows) {
    std::snprintf(buf, sizeof buf,
                  "| %s | %s%s | %.2f / %.2f / %.2f | %.2f / %.2f / %.2f | %.2f | %.1f / %.1f |\n",
                  r.sweep.c_str(), r.value.c_str(), r.fell ? " (fell)" : "", r.force.swing[0],
                  r.force.swing[1], r.force.swing[2], r.force.swing_settled[0],
                  r.force.swing_settled[1], r.force.swing_settled[2],
                  r.force.swing_settled[0] / r.force.swing_settled[1], r.force.stance[0],
                  r.force.stance[1]);
    out += buf;
  }
  return out;
}

}  // namespace footfall::scenarios
