#include "footfall/scenarios/simulation.hpp"
#include "footfall/scenarios/robot_defaults.hpp"

#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

#include "footfall/fmu/sensor_estimator.hpp"
#include "footfall/model/data_paths.hpp"
#include "footfall/model/leg_map_text.hpp"
#include "footfall/scenarios/build_info.hpp"
#include "footfall/scenarios/output.hpp"
#include "text_format.hpp"

namespace footfall::scenarios {
namespace {

namespace fm = footfall::model;
namespace fe = footfall::estimator;
namespace fc = footfall::control;

}  // namespace

std::string default_plant_fmu_path(int fmi_version) {
  return fmi_version == 3
             ? model::data_path("fmu/footfall_plant_fmi3.fmu", FOOTFALL_PLANT_FMU3_PATH)
             : model::data_path("fmu/footfall_plant.fmu", FOOTFALL_PLANT_FMU2_PATH);
}

std::string plant_fmu_file(const SimulationConfig& cfg) {
  if (cfg.plant_backend == PlantBackend::kInProcess) return "";
  if (!cfg.plant_fmu_path.empty()) return cfg.plant_fmu_path;
  return default_plant_fmu_path(cfg.plant_backend == PlantBackend::kFmi3 ? 3 : 2);
}

std::string_view plant_backend_name(PlantBackend backend) {
  switch (backend) {
    case PlantBackend::kInProcess:
      return "in_process";
    case PlantBackend::kFmi2:
      return "fmi2";
    case PlantBackend::kFmi3:
      return "fmi3";
  }
  return "unknown";
}

std::string default_fmu_path(int fmi_version) {
  return fmi_version == 3 ? model::data_path("fmu/footfall_estimator_fmi3.fmu", FOOTFALL_FMU3_PATH)
                          : model::data_path("fmu/footfall_estimator.fmu", FOOTFALL_FMU2_PATH);
}

std::string_view controller_backend_name(ControllerBackend backend) {
  return backend == ControllerBackend::kExternalFmu ? "external_fmu" : "in_process";
}

std::string_view run_outcome_name(RunOutcome outcome) {
  switch (outcome) {
    case RunOutcome::kCompleted:
      return "completed";
    case RunOutcome::kIntegrationFailed:
      return "integration_failed";
    case RunOutcome::kTorqueRefused:
      return "torque_refused";
    case RunOutcome::kInterrupted:
      return "interrupted";
    case RunOutcome::kError:
      return "error";
  }
  return "unknown";
}

void FaultInjection::validate() const {
  sensors.validate();
  if (!std::isfinite(nan_torque_at_s))
    throw std::invalid_argument("faults.nan_torque_at_s must be finite (< 0 = off)");
  if (nan_torque_joint < 0 || nan_torque_joint >= fm::kNumJoints)
    throw std::invalid_argument("faults.nan_torque_joint must be in [0, 12), got " +
                                std::to_string(nan_torque_joint));
}

void require_complete(const SimulationResult& r) {
  if (r.complete) return;
  throw std::runtime_error("run '" + r.name + "' stopped at t = " + fmt_time(r.stop_time) +
                           " s: " + r.stop_reason);
}

long long run_sample_count(double duration, double dt) {
  const double n = std::round(duration / dt);
  if (!std::isfinite(n) || !(n >= 0) || n + 1 > static_cast<double>(kMaxRunSamples))
    throw std::invalid_argument("duration " + fmt_time(duration) + " s at dt " + fmt_time(dt) +
                                " s is more than " + std::to_string(kMaxRunSamples) + " samples");
  return static_cast<long long>(n) + 1;
}

void SimulationConfig::validate() const {
  auto bad = [&](const std::string& what) {
    throw std::invalid_argument("scenario '" + name + "': " + what);
  };
  if (!(duration > 0)) bad("duration must be > 0 s");
  if (!(dt > 0 && dt <= 0.01)) bad("dt must be in (0, 0.01] s");
  if (!(settle >= 0 && settle < duration)) {
    std::string m = "settle = ";  // appended piecewise (GCC 12 -Wrestrict)
    m += fmt_time(settle);
    m += " s must be in [0, duration) = [0, ";
    m += fmt_time(duration);
    m += ") s (the metrics start at settle)";
    bad(m);
  }
  long long samples = 0;
  try {
    samples = run_sample_count(duration, dt);
  } catch (const std::invalid_argument& e) {
    bad(e.what());
  }
  if (record_trace && samples > kMaxTraceBytes / static_cast<long long>(sizeof(Sample)))
    bad("the trace of " + std::to_string(samples) + " samples would take more than " +
        std::to_string(kMaxTraceBytes >> 30) + " GiB (shorten the run or turn record_trace off)");
  if (!(initial_clearance >= 0 && initial_clearance < 0.5))
    bad("initial_clearance must be in [0, 0.5) m");
  if (!(contact_force_threshold >= 0)) bad("contact_force_threshold must be >= 0 N");
  if (std::abs(plant.sensors.dt - dt) > 1e-12) bad("plant.sensors.dt must equal dt");
  if (std::abs(estimator.observer.dt - dt) > 1e-12) bad("estimator.observer.dt must equal dt");
  if (estimator_backend == EstimatorBackend::kExternalFmu && fmu_path.empty())
    bad("estimator: an external FMU needs its path (estimator.external_fmu)");
  if (estimator_backend == EstimatorBackend::kFmi2 ||
      estimator_backend == EstimatorBackend::kFmi3) {
    if (!mismatch.is_identity()) bad("estimator: fmu cannot apply a model mismatch");
  }
  if (plant_backend != PlantBackend::kInProcess) {
    const std::string b = "plant: backend " + std::string(plant_backend_name(plant_backend));
    try {  // the FMU's robot.legs spells the map as text (model/leg_map_text.hpp)
      (void)fm::leg_map_text(legs);
    } catch (const std::invalid_argument& e) {
      bad(b + ": robot.legs: " + e.what() + ": run it with plant: {backend: in_process}");
    }
    // What the plant FMU's parameters cannot say (a scenario file cannot either: only C++).
    if (!fm::uniform_gear_ratios(plant.sensors))
      bad(b + ": the legs' gear ratios differ, and the FMU's sensors.gear_ratio is one per joint "
              "role for every leg: run it with plant: {backend: in_process}");
  }
  if (controller_backend == ControllerBackend::kExternalFmu) {
    if (controller_fmu_path.empty())
      bad("controller: an external FMU needs its path (controller.external_fmu)");
    if (controller.mode == fc::ControlMode::kEventBased)
      bad("controller: an external FMU replaces footfall's controller, whose timed / event "
          "modes do not apply: run it in timed mode (the FMU gets the estimator's mode input)");
  }
  try {
    fm::validate(plant);
  } catch (const std::invalid_argument& e) {
    bad(e.what());
  }
  plant.integrator.validate();
  plant.contact.validate();
  plant.sensors.validate();
  try {
    faults.validate();
  } catch (const std::invalid_argument& e) {
    bad(e.what());
  }
  fe::validate(estimator);
  try {
    fe::validate(state_estimator);
  } catch (const std::invalid_argument& e) {
    bad(e.what());
  }
  controller.validate();
}

fm::RobotDescription controller_description(const SimulationConfig& cfg,
                                            const fm::RobotDescription& robot) {
  return fm::lock_extra_joints(robot, extra_joint_nominal(robot, cfg.extra_joints));
}

fm::RobotDescription estimator_description(const SimulationConfig& cfg,
                                           const fm::RobotDescription& robot) {
  return fm::approximate_rotors(fm::apply_mismatch(robot, cfg.mismatch),
                                cfg.estimator_rotors == fm::RotorModel::kLumped
                                    ? fm::RotorModel::kLumped
                                    : fm::RotorModel::kExact);
}

fmu::InProcessEstimator loop_estimator(const SimulationConfig& cfg,
                                       const fm::RobotDescription& robot) {
  fe::EstimatorParams params = cfg.estimator;
  params.fsm.start_in_stance = true;                             // the robot starts standing
  params.nu = 18 + static_cast<int>(robot.extra_joints.size());  // an arm's joints too
  // On a lumped description armature and exact have nothing left to act on.
  const fm::RotorModel rotors = cfg.estimator_rotors == fm::RotorModel::kExact
                                    ? fm::RotorModel::kExact
                                    : fm::RotorModel::kArmature;
  return fmu::InProcessEstimator(estimator_description(cfg, robot), params, fmu::kDefaultGravity,
                                 rotors);
}

std::string trace_trailer(const SimulationResult& res, const std::string& key) {
  std::string line = "# footfall-trace: complete=" + std::string(res.complete ? "1" : "0") +
                     " samples=" + std::to_string(res.trace.size());
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", res.stop_time);
  line += std::string(" t_end=") + buf + " outcome=" + std::string(run_outcome_name(res.outcome));
  if (res.plant != PlantBackend::kInProcess)
    line += " plant=" + std::string(plant_backend_name(res.plant));
  if (res.controller != ControllerBackend::kInProcess)
    line += " controller=" + std::string(controller_backend_name(res.controller));
  if (std::isfinite(res.failure_time)) {
    std::snprintf(buf, sizeof buf, "%.17g", res.failure_time);
    line += std::string(" failure_t=") + buf;
  }
  if (!key.empty()) line += " key=" + key;
  line += " build=" + build_id();
  if (!res.complete) {
    std::string reason;
    for (const char c : res.stop_reason) {
      if (c == '"' || c == '\\') reason += '\\';
      reason += (c == '\n' || c == '\r') ? ' ' : c;
    }
    line += " reason=\"" + reason + "\"";
  }
  return line;
}

void write_trace_csv(const SimulationResult& res, const std::string& path, const std::string& key) {
  AtomicFile file(path);
  std::vector<std::string> cols = {"t[s]",      "x[m]",       "y[m]",       "z[m]",
                                   "roll[rad]", "pitch[rad]", "yaw[rad]",   "vx[m/s]",
                                   "vy[m/s]",   "vz[m/s]",    "ground_z[m]"};
  static const char* kLeg[] = {"FR", "FL", "RR", "RL"};
  for (const char* L : kLeg) {
    const std::string p = std::string(L) + "_";
    for (const char* c : {"s[0/1]",     "fx_true[N]",       "fy_true[N]",     "fz_true[N]",
                          "pz_true[m]", "s_phi[0/1]",       "subphase[-]",    "pz[m]",
                          "P_phase[-]", "P_height[-]",      "P_force[-]",     "P_contact[-]",
                          "s_hat[0/1]", "mode[-]",          "fx_hat[N]",      "fy_hat[N]",
                          "fz_hat[N]",  "fz_continuous[N]", "fz_discrete[N]", "fz_integral[N]",
                          "action[-]"})
      cols.push_back(p + c);
  }
  // Fault columns last (readers that go by position keep working).
  cols.emplace_back("sensor_fault[0/1]");
  cols.emplace_back("est_status[-]");
  for (const char* L : kLeg) cols.push_back(std::string(L) + "_force_valid[0/1]");
  // The trunk state the estimator and the controller got (trunk_state source).
  for (const char* c :
       {"x_est[m]", "y_est[m]", "z_est[m]", "vx_est[m/s]", "vy_est[m/s]", "vz_est[m/s]"})
    cols.emplace_back(c);
  // An external controller FMU: what it got and gave, per joint (simulation.hpp).
  const bool fmu_columns = res.controller == ControllerBackend::kExternalFmu;
  if (fmu_columns) {
    for (const char* c : {"_q[rad]", "_qd[rad/s]", "_tau[N m]"})
      for (int j = 0; j < fm::kNumJoints; ++j)
        cols.push_back(std::string(kLeg[j / 3]) + "_" +
                       std::string(fm::kJointRoles[static_cast<std::size_t>(j % 3)]) + c);
  }
  write_csv_header(file.stream(), cols);
  std::vector<double> row;
  // An estimator output that is not available (an external FMU without it) is written NaN.
  const fmu::EstimatorOutputsAvailable& a = res.estimator_outputs;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t k = 0; k < res.trace.size(); ++k) {
    const Sample& s = res.trace[k];
    row = {s.t,       s.p_WB.x(), s.p_WB.y(), s.p_WB.z(), s.rpy.x(), s.rpy.y(),
           s.rpy.z(), s.v_WB.x(), s.v_WB.y(), s.v_WB.z(), s.ground_z};
    for (const LegSample& l : s.legs) {
      const double pp = a.p_phase ? l.p_phase : nan, ph = a.p_height ? l.p_height : nan,
                   pf = a.p_force ? l.p_force : nan, pc = a.p_contact ? l.p_contact : nan,
                   mode = a.mode ? double(static_cast<int>(l.mode)) : nan;
      const Eigen::Vector3d f_hat = a.f_hat_W ? l.f_hat_W : Eigen::Vector3d::Constant(nan);
      const double action = fmu_columns ? nan : double(static_cast<int>(l.action));
      row.insert(row.end(), {double(l.s),
                             l.f_true_W.x(),
                             l.f_true_W.y(),
                             l.f_true_W.z(),
                             l.p_z_true,
                             double(l.s_phi),
                             l.subphase,
                             l.p_z,
                             pp,
                             ph,
                             pf,
                             pc,
                             double(l.s_hat),
                             mode,
                             f_hat.x(),
                             f_hat.y(),
                             f_hat.z(),
                             l.f_obs_W[0].z(),
                             l.f_obs_W[1].z(),
                             l.f_obs_W[2].z(),
                             action});
    }
    row.push_back(double(s.sensor_fault));
    row.push_back(double(static_cast<int>(s.estimator_status)));
    for (const LegSample& l : s.legs) row.push_back(a.force_valid ? double(l.force_valid) : nan);
    for (int i = 0; i < 3; ++i) row.push_back(s.p_WB_est[i]);
    for (int i = 0; i < 3; ++i) row.push_back(s.v_WB_est[i]);
    if (fmu_columns) {
      const ControllerSample& c = res.controller_trace.at(k);
      for (const fc::JointVector* v : {&c.q, &c.qd, &c.tau})
        for (int j = 0; j < fm::kNumJoints; ++j) row.push_back((*v)[j]);
    }
    write_csv_row(file.stream(), row);
  }
  file.stream() << trace_trailer(res, key) << '\n';
  file.commit();
}

}  // namespace footfall::scenarios
