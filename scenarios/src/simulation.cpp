#include "footfall/scenarios/simulation.hpp"
#include "footfall/scenarios/robot_defaults.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <variant>

#include "footfall/fmu/fmu_estimator.hpp"
#include "footfall/fmu/fmu_plant.hpp"
#include "footfall/fmu/sensor_estimator.hpp"
#include "footfall/model/data_paths.hpp"
#include "footfall/model/leg_map_text.hpp"
#include "footfall/model/sampled_plant.hpp"
#include "footfall/scenarios/build_info.hpp"
#include "footfall/scenarios/output.hpp"
#include "footfall/scenarios/master.hpp"
#include "loop_plant.hpp"
#include "loop_probe.hpp"
#include "loop_units.hpp"
#include "plant_unit.hpp"
#include "trunk_state.hpp"

namespace footfall::scenarios {
namespace {

namespace fm = footfall::model;
namespace fe = footfall::estimator;
namespace fc = footfall::control;

std::string fmt_time(double t) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", t);
  return buf;
}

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
  if (!(settle >= 0 && settle < duration)) bad("settle must be in [0, duration)");
  try {
    const long long samples = run_sample_count(duration, dt);
    if (record_trace && samples > kMaxTraceBytes / static_cast<long long>(sizeof(Sample)))
      bad("the trace of " + std::to_string(samples) + " samples would take more than " +
          std::to_string(kMaxTraceBytes >> 30) + " GiB (shorten the run or turn record_trace off)");
  } catch (const std::invalid_argument& e) {
    bad(e.what());
  }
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

SimulationResult run_simulation(const SimulationConfig& cfg, const std::atomic<int>* stop,
                                std::atomic<long long>* samples_done) {
  cfg.validate();
  const auto wall0 = std::chrono::steady_clock::now();
  SimulationResult res;
  res.name = cfg.name;

  // The plant (truth) and the estimator's model (possibly mismatched, no contact).
  const std::string urdf = cfg.urdf.empty() ? fm::embedded_cheetah3_urdf() : cfg.urdf;
  const fm::RobotDescription robot = fm::load_quadruped(urdf, cfg.legs);
  const auto terrain = fm::make_terrain(cfg.terrain);
  const fm::RobotModel plant_model(robot, cfg.plant.model_options(cfg.plant.sensors.gravity), terrain,
                                   cfg.plant.contact);
  // Extra joints (an arm): held by a joint PD on their encoders in the plant; in the estimator's
  // model (its dynamics terms, which the controller shares, cover them), locked at their nominal
  // pose in the controller's derived parameters (robot_defaults.hpp).
  const fm::RobotModel estimator_model(fm::apply_mismatch(robot, cfg.mismatch));
  const control::JointHold extra_hold(extra_joint_hold(robot, cfg.extra_joints, cfg.dt));
  const int n_extra = extra_hold.params().size();
  fm::JointEncoders extra_encoders = fm::extra_joint_encoders(cfg.plant.sensors, robot);

  if (const auto bad =
          fm::leg_joint_outside_limits(robot, cfg.nominal_joints, cfg.plant.joint_limit_scale))
    throw std::invalid_argument("scenario '" + cfg.name + "': robot.nominal_joints: " + *bad);
  // Initial pose: the controller's nominal stance, the lowest foot sphere (the robot's: the
  // URDF's collision sphere, else robot.default_foot_radius, as the contact) just above ground.
  const Eigen::VectorXd q0 =
      standing_q(plant_model, cfg.nominal_joints, *terrain, cfg.initial_clearance,
                 extra_joint_nominal(robot, cfg.extra_joints));
  fm::SampledPlantOptions unit_options;
  unit_options.snapshots = false;
  unit_options.acceleration = cfg.trunk_state == TrunkStateSource::kKalman;  // accelerometer
  std::unique_ptr<detail::LoopPlant> unit =
      detail::make_loop_plant(cfg, robot, plant_model, q0, unit_options);
  res.plant = cfg.plant_backend;
  res.plant_fmu = plant_fmu_file(cfg);
  fe::EstimatorParams est_params = cfg.estimator;
  est_params.fsm.start_in_stance = true;  // the robot starts standing
  // The in-process estimator's RigidBodyTerms use armature rotors on a description with rotors;
  // lumped rotors are removed from the description first.
  // The trunk-state filter needs only the legs' kinematics: the arm locked.
  const fm::RobotDescription filter_robot =
      estimator_description(cfg, controller_description(cfg, robot));
  std::unique_ptr<fmu::SensorEstimator> estimator;
  if (cfg.estimator_backend == EstimatorBackend::kInProcess) {
    estimator = std::make_unique<fmu::InProcessEstimator>(loop_estimator(cfg, robot));
  } else if (cfg.estimator_backend == EstimatorBackend::kExternalFmu) {
    estimator = std::make_unique<fmu::SlotEstimator>(cfg.fmu_path, cfg.dt, cfg.fmu_parameters,
                                                     fmu::LogHandler{}, cfg.fmu_ports);
  } else {
    const bool v3 = cfg.estimator_backend == EstimatorBackend::kFmi3;
    const std::string path = !cfg.fmu_path.empty() ? cfg.fmu_path : default_fmu_path(v3 ? 3 : 2);
    if (!robot.extra_joints.empty())
      throw std::invalid_argument(
          "scenario '" + cfg.name + "': estimator: fmu: the robot " + robot.source + " has " +
          std::to_string(robot.extra_joints.size()) + " revolute joints outside the legs (first '" +
          robot.extra_joints.front().name +
          "'), the estimator FMU only the 12 leg joints: run it with estimator: in_process");
    auto fmu_estimator = std::make_unique<fmu::FmuEstimator>(path, est_params);
    fmu_estimator->set_rotor_model(cfg.estimator_rotors);  // the FMU lumps them itself
    fmu_estimator->use_robot(cfg.urdf, cfg.legs);          // "": the FMU's own Cheetah 3
    estimator = std::move(fmu_estimator);
  }
  const auto* in_process = dynamic_cast<const fmu::InProcessEstimator*>(estimator.get());
  res.estimator_outputs = estimator->outputs_available();
  // The event-based controller acts on the estimator's FSM modes.
  if (cfg.controller.mode == fc::ControlMode::kEventBased && !res.estimator_outputs.mode)
    throw std::invalid_argument("scenario '" + cfg.name + "': controller.mode event needs the " +
                                "estimator's per-leg FSM mode; the FMU " + cfg.fmu_path +
                                " has no output 'mode' (Int32[4]): run it in timed mode");
  fe::ObserverBank bank(cfg.estimator.observer.cutoff_hz, cfg.dt, estimator_model.nu(),
                        cfg.estimator.force_map, cfg.estimator.friction_compensation);
  // Torques are clipped to the URDF's effort limits (abad, hip, knee of the first leg; the
  // controller takes one limit per joint role).
  fc::ControllerParams controller_params = cfg.controller;
  const auto& leg0 = (*robot.legs)[0].body;
  for (int r = 0; r < fm::kJointsPerLeg; ++r)
    controller_params.effort_limit[r] = robot.bodies[leg0[r]].effort;
  const long long n_samples = run_sample_count(cfg.duration, cfg.dt);
  fc::LocomotionController controller(controller_params);
  // An external controller FMU (controller slot): footfall's controller then only schedules.
  std::unique_ptr<fmu::SlotController> fmu_controller;
  res.controller = cfg.controller_backend;
  if (cfg.controller_backend == ControllerBackend::kExternalFmu) {
    fmu_controller = std::make_unique<fmu::SlotController>(
        cfg.controller_fmu_path, cfg.dt, cfg.controller_fmu_parameters, fmu::LogHandler{},
        cfg.controller_fmu_ports);
    res.controller_fmu = cfg.controller_fmu_path;
    if (cfg.record_trace) res.controller_trace.reserve(static_cast<std::size_t>(n_samples));
  }

  // Trunk state source (kKalman: the state estimator; see trunk_state.hpp).
  std::unique_ptr<detail::TrunkStateFilter> trunk_filter;
  fe::StateEstimatorParams se = cfg.state_estimator;  // the filter's (kKalman)
  if (cfg.trunk_state == TrunkStateSource::kKalman) {
    se.dt = cfg.dt;
    se.gravity = plant_model.gravity();
    se.foot_height = (*filter_robot.legs)[0].foot_radius;
    trunk_filter = std::make_unique<detail::TrunkStateFilter>(
        filter_robot, se, plant_model.gravity(), Eigen::Vector3d(q0.segment<3>(4)));
  }
  res.parameters_json = parameters_json(
      cfg.plant,
      cfg.controller_backend == ControllerBackend::kExternalFmu ? nullptr : &cfg.controller,
      cfg.estimator_backend == EstimatorBackend::kExternalFmu ? nullptr : &est_params,
      trunk_filter != nullptr ? &se : nullptr);
  // validate() bounded it: <= kMaxRunSamples (10^9) fits an int.
  const int n = static_cast<int>(n_samples - 1);
  if (cfg.record_trace) res.trace.reserve(n + 1);
  const double z0 = q0[6] - terrain->height(q0[4], q0[5]);
  const long nan_torque_k =
      cfg.faults.nan_torque_at_s >= 0 ? std::lround(cfg.faults.nan_torque_at_s / cfg.dt) : -1;

  // The units and the built-in wiring (loop_units.hpp), stepped by the master.
  const double h = cfg.dt;
  detail::PlantUnit plant(std::move(unit), plant_model, std::move(extra_encoders), h);
  detail::SensorFaultUnit sensor_faults(cfg.faults.sensors, h, n + 1);
  detail::TrunkStateUnit trunk_state(std::move(trunk_filter), res.estimator_outputs.p_contact, h);
  detail::SampleHoldUnit hold(h);
  detail::SchedulerUnit scheduler(controller, h);
  detail::EstimatorUnit estimator_unit(*estimator, n_extra, h);
  detail::DynamicsUnit dynamics(estimator_model, cfg.estimator_rotors, in_process, n_extra, h);
  detail::ObserverUnit observers(std::move(bank), h);
  detail::ControllerUnit controller_unit(controller, fmu_controller.get(), cfg.command, h);
  detail::JointHoldUnit arm_hold(extra_hold, h);
  detail::TorqueMux torques(n_extra, h);
  detail::TorqueFaultUnit torque_faults(nan_torque_k, cfg.faults.nan_torque_joint,
                                        plant_model.num_joints(), h);
  detail::LoopProbe probe(cfg, robot, *terrain, z0, fmu_controller != nullptr, n, res);
  Master master({&plant, &sensor_faults, &trunk_state, &hold, &scheduler, &estimator_unit,
                 &dynamics, &observers, &controller_unit, &arm_hold, &torques, &torque_faults,
                 &probe},
                detail::loop_wiring());
  auto stop_run = [&](RunOutcome outcome, const std::string& reason) {
    res.complete = false;
    res.outcome = outcome;
    res.stop_reason = reason;
  };
  // A failed plant step: the sample after which it failed.
  const auto after = [&] { return fmt_time(static_cast<double>(master.last_sample()) * h); };
  try {
    const RunEnd end = master.run(n, stop, samples_done);
    if (end.kind == RunEnd::Kind::kInterrupted)
      stop_run(RunOutcome::kInterrupted,
               "interrupted (signal " + std::to_string(end.signal) + ") before the sample at t = " +
                   fmt_time(static_cast<double>(end.k + 1) * h) + " s");
  } catch (const std::invalid_argument& e) {
    if (!plant.step_failed()) throw;
    stop_run(
        RunOutcome::kTorqueRefused,
        "the plant refused the joint torques after the sample at t = " + after() +
            " s: " + e.what() +
            (fmu_controller ? " (torques from the controller FMU " + cfg.controller_fmu_path + ")"
                            : std::string()));
  } catch (const fm::IntegrationError& e) {
    if (!plant.step_failed()) throw;
    res.failure_time = e.time();
    stop_run(RunOutcome::kIntegrationFailed,
             "integration failed after the sample at t = " + after() + " s: " + e.what());
  } catch (const fmu::FmuError& e) {  // the plant FMU's doStep failed (its integration)
    if (!plant.step_failed()) throw;
    stop_run(RunOutcome::kIntegrationFailed,
             "the plant FMU's step after the sample at t = " + after() + " s failed: " + e.what());
  }
  res.stop_time = res.locomotion.t_end;
  res.robot_json = robot_json(robot, cfg, &probe.limit_hits());
  res.sensor_faulted_samples = sensor_faults.faulted_samples();
  probe.finish();
  if (fmu_controller) res.controller_rejected = fmu_controller->rejected();
  res.integrator = plant.stats();
  res.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return res;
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
