#include "footfall/scenarios/compare_observers.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "footfall/scenarios/progress.hpp"
#include "footfall/scenarios/scenario_file.hpp"
#include "footfall/scenarios/suite.hpp"
#include "parallel.hpp"
#include "text_format.hpp"

namespace footfall::scenarios {
namespace {

using Job = ObserverComparisonJob;


void set_dt(SimulationConfig& c, double dt) {
  c.dt = dt;
  c.plant.sensors.dt = dt;
  c.estimator.observer.dt = dt;
}

void no_sensor_noise(SimulationConfig& c) {
  c.plant.sensors.encoder_counts_per_motor_rev = 1 << 26;
  c.plant.sensors.tau_noise_std = 0;
  c.plant.sensors.orientation_noise_std = 0;
  c.plant.sensors.gyro_noise_std = 0;
  c.plant.sensors.gyro_bias_std = 0;
  c.plant.sensors.position_noise_std = 0;
  c.plant.sensors.velocity_noise_std = 0;
  c.plant.sensors.accel_noise_std = 0;
  c.plant.sensors.accel_bias_std = 0;
}

// Ideal: no sensor noise, ideal encoders, no joint friction; the estimator's rotors exact (the
// plant's model): what is left is the observers' own discretization error.
SimulationConfig ideal_exact(const SimulationConfig& base) {
  SimulationConfig c = base;
  no_sensor_noise(c);
  c.plant.joint_friction = false;
  c.estimator_rotors = model::RotorModel::kExact;
  return c;
}

// The realistic Cheetah 3 configuration (README, "Observer comparison in the loop"): every
// plant effect on (spinning rotors, MIT's actuator model, 0.1 N m s/rad + 1 N m joint
// friction), the default sensor noise (0.5 N m torque, IMU), the Kalman trunk state; the
// estimator models what the real robot's controller knows: its rotors exactly and the
// nominal friction (compensated, s = 1); 14-bit motor encoders (16384 counts/rev).
SimulationConfig realistic(const SimulationConfig& base) {
  SimulationConfig c = base;
  c.estimator_rotors = model::RotorModel::kExact;
  c.estimator.friction_compensation.enabled = true;
  c.plant.sensors.encoder_counts_per_motor_rev = 16384;
  return c;
}

// The fast swing of the realistic rows (trot period [s], swing apex height [m]).
constexpr double kFastPeriod = 0.4, kFastApex = 0.16;

void set_swing(SimulationConfig& c, double period_s, double apex_m) {
  c.controller.gait.period_s = period_s;
  c.controller.swing.apex_height = apex_m;
}

std::string swing_label(double period_s, double apex_m) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "period %.2f s, apex %.2f m", period_s, apex_m);
  return buf;
}

// The first table's axes (one effect at a time, base.duration).
void add_effect_axes(const SimulationConfig& base, std::vector<Job>& jobs) {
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
    j.config.plant.sensors.encoder_counts_per_motor_rev = counts;
    jobs.push_back(j);
  }
  {
    Job j{"sensor noise", "none (ideal encoders, no IMU/torque noise)", base};
    no_sensor_noise(j.config);
    jobs.push_back(j);
    Job i{"ideal", "no sensor noise, no joint friction", j.config};
    i.config.plant.joint_friction = false;
    jobs.push_back(i);
    Job f{"ideal", "no noise, no friction, faster trot 0.3 s, 0.5 m/s", i.config};
    f.config.controller.gait.period_s = 0.3;
    f.config.command.v_forward = 0.5;
    jobs.push_back(f);
    Job h{"ideal", "no noise, no friction, 60 Hz cutoff", i.config};
    h.config.estimator.observer.cutoff_hz = 60;
    jobs.push_back(h);
  }
  {
    Job j{"joint friction", "off (sensors as baseline)", base};
    j.config.plant.joint_friction = false;
    jobs.push_back(j);
  }
  {
    Job j{"gait", "faster trot: 0.3 s, 0.5 m/s", base};
    j.config.controller.gait.period_s = 0.3;
    j.config.command.v_forward = 0.5;
    jobs.push_back(j);
  }
}

// The axes of the observer comparison (short runs).
void add_model_axes(const SimulationConfig& base, std::vector<Job>& jobs) {
  jobs.push_back({"rotors", "estimator exact (spinning rotor bodies)", base});
  jobs.back().config.estimator_rotors = model::RotorModel::kExact;
  jobs.push_back({"rotors", "estimator exact, ideal sensors, no friction", ideal_exact(base)});
  for (double s : {1.0, 0.5}) {
    Job j{"friction compensation", fmt("on, s = %.1f", s), base};
    j.config.estimator.friction_compensation.enabled = true;
    j.config.estimator.friction_compensation.scale = s;
    jobs.push_back(j);
  }
  jobs.push_back({"trunk state", "truth + noise, 0.02 m/s", base});
  jobs.back().config.trunk_state = TrunkStateSource::kTruthNoise;
  jobs.push_back({"swing speed", swing_label(kFastPeriod, kFastApex), base});
  set_swing(jobs.back().config, kFastPeriod, kFastApex);
}

// The realistic configuration at the paper scenario's swing and at the fast swing (the
// target row; base.duration).
void add_realistic_axis(const SimulationConfig& base, std::vector<Job>& jobs) {
  jobs.push_back({"realistic", "Cheetah 3: " + swing_label(0.8, 0.08), realistic(base)});
  jobs.push_back(
      {"realistic", "Cheetah 3: " + swing_label(kFastPeriod, kFastApex), realistic(base)});
  set_swing(jobs.back().config, kFastPeriod, kFastApex);
}

// --full: the long sweeps (base.duration).
void add_full_axes(const SimulationConfig& base, std::vector<Job>& jobs) {
  jobs.push_back({"rotors", "estimator lumped (no spin, no reflected inertia)", base});
  jobs.back().config.estimator_rotors = model::RotorModel::kLumped;
  for (double vn : {0.0, 0.05}) {
    Job j{"trunk state", fmt("truth + noise, %.2f m/s", vn), base};
    j.config.trunk_state = TrunkStateSource::kTruthNoise;
    j.config.plant.sensors.velocity_noise_std = vn;
    jobs.push_back(j);
  }
  for (const auto& [period, apex] : {std::pair{0.4, 0.12}, std::pair{0.3, 0.16}}) {
    Job j{"swing speed", swing_label(period, apex), base};
    set_swing(j.config, period, apex);
    jobs.push_back(j);
  }
  for (double period : {0.8, 0.6, 0.5, 0.4, 0.3}) {
    for (double apex : {0.08, 0.12, 0.16}) {
      Job j{"realistic grid", swing_label(period, apex), realistic(base)};
      set_swing(j.config, period, apex);
      jobs.push_back(j);
    }
  }
  for (double period : {0.8, 0.4, 0.3}) {
    for (double apex : {0.08, 0.16}) {
      Job j{"ideal grid", swing_label(period, apex), ideal_exact(base)};
      set_swing(j.config, period, apex);
      jobs.push_back(j);
    }
  }
  // The realistic configuration at the fast swing, one effect changed at a time.
  SimulationConfig fast = realistic(base);
  set_swing(fast, kFastPeriod, kFastApex);
  const auto minus = [&](const std::string& what, auto&& change) {
    Job j{"realistic decomposition", what, fast};
    change(j.config);
    jobs.push_back(j);
  };
  minus("estimator rotors armature",
        [](SimulationConfig& c) { c.estimator_rotors = model::RotorModel::kArmature; });
  minus("friction compensation off",
        [](SimulationConfig& c) { c.estimator.friction_compensation.enabled = false; });
  minus("friction compensation s = 0.8",
        [](SimulationConfig& c) { c.estimator.friction_compensation.scale = 0.8; });
  minus("friction compensation s = 1.2",
        [](SimulationConfig& c) { c.estimator.friction_compensation.scale = 1.2; });
  minus("trunk state truth + 0.02 m/s noise",
        [](SimulationConfig& c) { c.trunk_state = TrunkStateSource::kTruthNoise; });
  minus("plant actuator ideal (no voltage / torque limit)",
        [](SimulationConfig& c) { c.plant.actuator = false; });
  minus("no joint friction in the plant (compensation off)", [](SimulationConfig& c) {
    c.plant.joint_friction = false;
    c.estimator.friction_compensation.enabled = false;
  });
  minus("torque noise 0", [](SimulationConfig& c) { c.plant.sensors.tau_noise_std = 0; });
  minus("no sensor noise, ideal encoders", [](SimulationConfig& c) { no_sensor_noise(c); });
  for (int counts : {4096, 65536, 1 << 20, 1 << 26})
    minus(std::to_string(counts) + " counts/rev",
          [counts](SimulationConfig& c) { c.plant.sensors.encoder_counts_per_motor_rev = counts; });
  // The same configuration with other noise draws (sensors.seed): the spread of the ratio.
  for (std::uint64_t seed : {2, 3, 4, 5}) {
    Job j{"realistic seeds",
          "seed " + std::to_string(seed) + ", " + swing_label(kFastPeriod, kFastApex), fast};
    j.config.plant.sensors.seed = seed;
    jobs.push_back(j);
  }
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

std::vector<Job> observer_comparison_jobs(const SimulationConfig& base, bool full,
                                          double short_duration) {
  std::vector<Job> jobs;
  add_effect_axes(base, jobs);
  const size_t first_new = jobs.size();
  add_model_axes(base, jobs);
  if (short_duration > 0)
    for (size_t i = first_new; i < jobs.size(); ++i)
      jobs[i].config.duration = std::min(jobs[i].config.duration, short_duration);
  add_realistic_axis(base, jobs);
  if (full) add_full_axes(base, jobs);
  return jobs;
}

std::vector<std::string> observer_comparison_axes(const std::vector<Job>& jobs) {
  std::vector<std::string> axes;
  for (const Job& j : jobs)
    if (std::find(axes.begin(), axes.end(), j.sweep) == axes.end()) axes.push_back(j.sweep);
  return axes;
}

std::vector<Job> select_axes(std::vector<Job> jobs, const std::string& axes) {
  const std::vector<std::string> known = observer_comparison_axes(jobs);
  std::vector<std::string> wanted;
  std::stringstream ss(axes);
  for (std::string a; std::getline(ss, a, ',');) {
    if (std::find(known.begin(), known.end(), a) == known.end()) {
      std::string list;
      for (const auto& k : known) {
        list += list.empty() ? "'" : ", '";
        list += k;
        list += "'";
      }
      std::string message = "compare-observers: unknown axis '";
      message += a;
      message += "' (axes: ";
      message += list;
      message += ")";
      throw std::invalid_argument(message);
    }
    wanted.push_back(a);
  }
  if (wanted.empty()) throw std::invalid_argument("compare-observers: no axis selected");
  std::erase_if(jobs, [&](const Job& j) {
    return std::find(wanted.begin(), wanted.end(), j.sweep) == wanted.end();
  });
  return jobs;
}

std::vector<ObserverComparisonRow> run_observer_comparison(const std::vector<Job>& jobs,
                                                           const ObserverComparisonOptions& opt) {
  const int threads =
      std::clamp<int>(opt.threads, 1, static_cast<int>(std::max<size_t>(1, jobs.size())));
  long long total = 0;
  for (const Job& j : jobs) total += run_sample_count(j.config.duration, j.config.dt);
  // Progress: finished runs' samples plus each worker's live counter, summed into the
  // ProgressLine's counter by a ticker (it reads counters only: no result depends on it).
  ProgressLine progress("compare-observers", total, jobs.empty() ? 1e-3 : jobs[0].config.dt,
                        opt.progress, opt.progress_out);
  std::atomic<long long> finished{0};
  std::vector<std::atomic<long long>> live(static_cast<size_t>(threads));
  std::vector<ObserverComparisonRow> rows(jobs.size());
  std::vector<std::string> errors(jobs.size());
  {
    std::optional<detail::Ticker> ticker;
    if (opt.progress)
      ticker.emplace(std::chrono::milliseconds(100), std::chrono::milliseconds(100), [&] {
        long long done = finished.load();
        for (auto& a : live) done += a.load(std::memory_order_relaxed);
        progress.counter()->store(std::min(done, total), std::memory_order_relaxed);
      });
    detail::parallel_for(jobs.size(), threads, [&](std::size_t i, int slot) {
      const auto s = static_cast<std::size_t>(slot);
      try {
        const SimulationResult r = run_simulation(jobs[i].config, nullptr, &live[s]);
        require_complete(r);
        rows[i] = {jobs[i].sweep, jobs[i].value, r.force, r.locomotion.fell,
                   jobs[i].config.duration};
      } catch (const std::exception& e) {
        errors[i] = e.what();
      }
      finished += run_sample_count(jobs[i].config.duration, jobs[i].config.dt);
      live[s] = 0;
    });
  }
  for (size_t i = 0; i < jobs.size(); ++i)
    if (!errors[i].empty())
      throw std::runtime_error("compare-observers: " + jobs[i].sweep + " = " + jobs[i].value +
                               ": " + errors[i]);
  return rows;
}

std::vector<ObserverComparisonRow> compare_observers(const SimulationConfig& base, int threads) {
  ObserverComparisonOptions opt;
  opt.threads = threads;
  return run_observer_comparison(observer_comparison_jobs(base), opt);
}

std::string observer_comparison_markdown(const std::vector<ObserverComparisonRow>& rows) {
  std::string out =
      "| sweep | value | swing RMS cont. / disc. / integral [N] | settled swing RMS cont. / "
      "disc. / integral [N] | settled ratio cont./disc. | stance RMS cont. / disc. [N] | run [s] "
      "|\n"
      "|---|---|---|---|---|---|---|\n";
  char buf[640];
  for (const auto& r : rows) {
    std::snprintf(
        buf, sizeof buf,
        "| %s | %s%s | %.2f / %.2f / %.2f | %.2f / %.2f / %.2f | %.2f | %.1f / %.1f | %.1f |\n",
        r.sweep.c_str(), r.value.c_str(), r.fell ? " (fell)" : "", r.force.swing[0],
        r.force.swing[1], r.force.swing[2], r.force.swing_settled[0], r.force.swing_settled[1],
        r.force.swing_settled[2], r.force.swing_settled[0] / r.force.swing_settled[1],
        r.force.stance[0], r.force.stance[1], r.duration);
    out += buf;
  }
  return out;
}

}  // namespace footfall::scenarios
