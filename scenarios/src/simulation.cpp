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
#include "footfall/model/sampled_plant.hpp"
#include "footfall/scenarios/build_info.hpp"
#include "footfall/scenarios/output.hpp"
#include "loop_plant.hpp"
#include "trunk_state.hpp"

namespace footfall::scenarios {
namespace {

namespace fm = footfall::model;
namespace fe = footfall::estimator;
namespace fc = footfall::control;

Eigen::Vector3d roll_pitch_yaw(const Eigen::Quaterniond& q) {
  const Eigen::Matrix3d R = q.toRotationMatrix();
  return {std::atan2(R(2, 1), R(2, 2)), std::asin(std::clamp(-R(2, 0), -1.0, 1.0)),
          std::atan2(R(1, 0), R(0, 0))};
}

// The controller slot's sample (slot_controller.hpp) from what footfall's controller gets.
void fill_slot_sample(const fm::MeasuredSample& m, const fe::EstimatorOutput& est,
                      const fc::GaitState& gait, const fc::Command& command,
                      fmu::ControllerSlotSample& s) {
  s.q_joint = m.q;
  s.qd_joint = m.qd;
  s.quat_WB << m.quat_WB.w(), m.quat_WB.x(), m.quat_WB.y(), m.quat_WB.z();
  s.w_B = m.w_B;
  s.p_WB = m.p_WB;
  s.v_WB = m.v_WB;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    s.s_hat[leg] = est.legs[leg].s_hat;
    s.mode[leg] = static_cast<std::int32_t>(est.legs[leg].mode);
    s.phi[leg] = gait.legs[leg].subphase;
    s.s_phi[leg] = gait.legs[leg].s_phi;
  }
  s.v_forward = command.v_forward;
  s.v_lateral = command.v_lateral;
  s.yaw_rate = command.yaw_rate;
  s.body_height = command.body_height;
}

// An external controller's leg torques into tau's first 12 entries, finite ones clipped to the
// URDF's effort limit of their role (abad, hip, knee), as footfall's controller clips its own;
// non-finite ones pass (the plant refuses them). Returns how many were clipped.
int clip_to_effort(const fc::JointVector& tau_legs, const Eigen::Vector3d& effort_limit,
                   Eigen::VectorXd& tau) {
  int clipped = 0;
  for (int j = 0; j < fm::kNumJoints; ++j) {
    const double limit = effort_limit[j % fm::kJointsPerLeg];
    double v = tau_legs[j];
    if (std::isfinite(v) && std::abs(v) > limit) {
      v = std::copysign(limit, v);
      ++clipped;
    }
    tau[j] = v;
  }
  return clipped;
}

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
  if (std::abs(sensors.dt - dt) > 1e-12) bad("sensors.dt must equal dt");
  if (std::abs(estimator.observer.dt - dt) > 1e-12) bad("estimator.observer.dt must equal dt");
  if (estimator_backend == EstimatorBackend::kExternalFmu && fmu_path.empty())
    bad("estimator: an external FMU needs its path (estimator.external_fmu)");
  if (estimator_backend == EstimatorBackend::kFmi2 ||
      estimator_backend == EstimatorBackend::kFmi3) {
    if (!urdf.empty())
      bad("estimator: fmu needs the embedded robot (the FMU carries its URDF and has 12 joint "
          "inputs, the legs': a robot with an arm runs with estimator: in_process)");
    if (!mismatch.is_identity()) bad("estimator: fmu cannot apply a model mismatch");
  }
  if (plant_backend != PlantBackend::kInProcess) {
    const std::string b = "plant: backend " + std::string(plant_backend_name(plant_backend));
    if (!std::holds_alternative<fm::FlatParams>(terrain.params))
      bad(b +
          " needs flat terrain (the plant FMU's ground is flat, parameter ground_height), "
          "got terrain: " +
          std::string(fm::terrain_kind_name(terrain)) +
          ": run it with plant: {backend: in_process}");
    const fm::LegMapConfig default_legs;
    bool legs_default = legs.default_foot_radius == default_legs.default_foot_radius;
    for (int leg = 0; leg < kNumLegs; ++leg) {
      legs_default = legs_default && legs.foot_links[leg].empty();
      for (const std::string& j : legs.joints[leg]) legs_default = legs_default && j.empty();
    }
    if (!legs_default)
      bad(b +
          " loads its robot with the default leg map: legs: overrides need plant: "
          "{backend: in_process}");
    // Settings the plant FMU has no parameter for run at their defaults (fmu_plant.hpp).
    const fm::IntegratorConfig d;
    const auto fixed = [&](bool same, const char* key) {
      if (!same)
        bad(b + ": the plant FMU has no parameter for " + key +
            " (it runs with the default): run it with plant: {backend: in_process}");
    };
    fixed(integrator.max_steps == d.max_steps, "integrator.max_steps");
    fixed(integrator.max_step == d.max_step, "integrator.max_step");
    fixed(integrator.project_quaternion == d.project_quaternion, "integrator.project_quaternion");
    fixed(integrator.analytic_jacobian == d.analytic_jacobian, "integrator.analytic_jacobian");
    fixed(integrator.lsetup_max_steps == d.lsetup_max_steps, "integrator.lsetup_max_steps");
    fixed(integrator.dgamma_lsetup == d.dgamma_lsetup, "integrator.dgamma_lsetup");
    fixed(integrator.jac_max_steps == d.jac_max_steps, "integrator.jac_max_steps");
    fixed(sensors.gear_ratio == fm::SensorParams{}.gear_ratio,
          "the sensors' gear ratios (its encoders have Cheetah 3's)");
  }
  if (controller_backend == ControllerBackend::kExternalFmu) {
    if (controller_fmu_path.empty())
      bad("controller: an external FMU needs its path (controller.external_fmu)");
    if (controller.mode == fc::ControlMode::kEventBased)
      bad("controller: an external FMU replaces footfall's controller, whose timed / event "
          "modes do not apply: run it in timed mode (the FMU gets the estimator's mode input)");
  }
  integrator.validate();
  contact.validate();
  sensors.validate();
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
  fm::ModelOptions plant_options;
  plant_options.joint_friction = cfg.joint_friction;
  plant_options.rotors = cfg.plant_rotors;
  plant_options.actuator = cfg.plant_actuator;
  plant_options.joint_limit_scale = cfg.joint_limit_scale;
  const auto terrain = fm::make_terrain(cfg.terrain);
  const fm::RobotModel plant_model(robot, plant_options, terrain, cfg.contact);
  // Extra joints (an arm): held by a joint PD on their encoders in the plant; in the estimator's
  // model (its dynamics terms, which the controller shares, cover them), locked at their nominal
  // pose in the controller's derived parameters (robot_defaults.hpp).
  const fm::RobotModel estimator_model(fm::apply_mismatch(robot, cfg.mismatch));
  const control::JointHold extra_hold(extra_joint_hold(robot, cfg.extra_joints, cfg.dt));
  const int n_extra = extra_hold.params().size();
  fm::JointEncoders extra_encoders = fm::extra_joint_encoders(cfg.sensors, robot);
  Eigen::VectorXd q_extra, qd_extra, tau_extra = Eigen::VectorXd::Zero(n_extra);
  bool qd_extra_valid = false;
  fm::EstimatorTermsEvaluator terms_eval(estimator_model, cfg.estimator_rotors);

  // Initial pose: the controller's nominal stance, lowest foot just above the ground.
  const Eigen::VectorXd q0 =
      standing_q(plant_model, cfg.nominal_joints, *terrain, cfg.contact.foot_radius,
                 cfg.initial_clearance, extra_joint_nominal(robot, cfg.extra_joints));
  JointLimitHits limit_hits;
  fm::SampledPlantOptions unit_options;
  unit_options.snapshots = false;
  unit_options.acceleration = cfg.trunk_state == TrunkStateSource::kKalman;  // accelerometer
  const std::unique_ptr<detail::LoopPlant> unit =
      detail::make_loop_plant(cfg, robot, plant_model, plant_options, q0, unit_options);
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
    estimator = std::make_unique<fmu::SlotEstimator>(cfg.fmu_path, cfg.dt, cfg.fmu_parameters);
  } else {
    const bool v3 = cfg.estimator_backend == EstimatorBackend::kFmi3;
    const std::string path = !cfg.fmu_path.empty() ? cfg.fmu_path : default_fmu_path(v3 ? 3 : 2);
    auto fmu_estimator = std::make_unique<fmu::FmuEstimator>(path, est_params);
    fmu_estimator->set_rotor_model(cfg.estimator_rotors);  // the FMU lumps them itself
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
  const bool event_mode = controller_params.mode == fc::ControlMode::kEventBased;
  // An external controller FMU (controller slot): footfall's controller then only schedules.
  std::unique_ptr<fmu::SlotController> fmu_controller;
  res.controller = cfg.controller_backend;
  if (cfg.controller_backend == ControllerBackend::kExternalFmu) {
    fmu_controller = std::make_unique<fmu::SlotController>(cfg.controller_fmu_path, cfg.dt,
                                                           cfg.controller_fmu_parameters);
    res.controller_fmu = cfg.controller_fmu_path;
    if (cfg.record_trace) res.controller_trace.reserve(static_cast<std::size_t>(n_samples));
  }
  const fc::ControllerOutput no_controller_output;  // the FMU's runs: no actions, no QP
  fmu::ControllerSlotSample slot_sample;

  // Trunk state source (kKalman: the state estimator; see trunk_state.hpp).
  std::unique_ptr<detail::TrunkStateFilter> trunk_filter;
  if (cfg.trunk_state == TrunkStateSource::kKalman) {
    fe::StateEstimatorParams se = cfg.state_estimator;
    se.dt = cfg.dt;
    se.gravity = plant_model.gravity();
    se.foot_height = (*filter_robot.legs)[0].foot_radius;
    trunk_filter = std::make_unique<detail::TrunkStateFilter>(
        filter_robot, se, plant_model.gravity(), Eigen::Vector3d(q0.segment<3>(4)));
  }
  Eigen::Vector3d se_p2 = Eigen::Vector3d::Zero(), se_v2 = Eigen::Vector3d::Zero();

  // validate() bounded it: <= kMaxRunSamples (10^9) fits an int.
  const int n = static_cast<int>(n_samples - 1);
  if (cfg.record_trace) res.trace.reserve(n + 1);
  std::array<std::vector<bool>, kNumLegs> s_true, s_hat_seq, s_phi_seq, swing_mask, settled_mask,
      stance_mask;
  std::array<int, kNumLegs> last_contact{};
  last_contact.fill(0);
  std::array<bool, kNumLegs> prev_s_phi{};
  prev_s_phi.fill(true);  // the robot starts standing
  const int settle_samples = static_cast<int>(
      std::ceil(5.0 / (fe::cutoff_hz_to_lambda(cfg.estimator.observer.cutoff_hz) * cfg.dt)));
  std::array<std::array<std::vector<Eigen::Vector3d>, fe::kNumObserverKinds>, kNumLegs> f_obs;
  std::array<std::vector<Eigen::Vector3d>, kNumLegs> f_true;
  const double z0 = q0[6] - terrain->height(q0[4], q0[5]);
  double x_settle = 0, t_settle = -1;

  fe::DynamicsTerms computed_terms;  // when the estimator's cannot be reused (below)
  fc::ControllerInput in;
  in.command = cfg.command;
  Eigen::VectorXd q_meas(estimator_model.nq()), u_meas(estimator_model.nu()),
      tau_meas(estimator_model.num_joints());
  Eigen::VectorXd tau(plant_model.num_joints());
  Eigen::VectorXd leg_joints(fm::kNumJoints);  // the true leg joint angles (limit hits)
  fmu::SensorSample sensed, sensed_ctrl;
  const bool inject_sensors = cfg.faults.sensors.any();
  fm::SensorFaultInjector injector(cfg.faults.sensors, cfg.dt, n + 1);
  const long nan_torque_k =
      cfg.faults.nan_torque_at_s >= 0 ? std::lround(cfg.faults.nan_torque_at_s / cfg.dt) : -1;
  fm::MeasuredSample last_good;
  auto to_sensor_sample = [](const fm::MeasuredSample& m, fmu::SensorSample& out) {
    const Eigen::Quaterniond& R = m.quat_WB;
    out.quat_WB << R.w(), R.x(), R.y(), R.z();
    out.w_B = m.w_B;
    out.f_B = m.f_B;  // used only by an estimator running its own trunk-state filter
    out.p_WB = m.p_WB;
    out.v_WB = m.v_WB;
    out.q_joint = m.q;
    out.qd_joint = m.qd;
    out.tau_joint = m.tau;
  };
  auto stop_run = [&](RunOutcome outcome, const std::string& reason) {
    res.complete = false;
    res.outcome = outcome;
    res.stop_reason = reason;
  };
  for (int k = 0; k <= n; ++k) {
    const double t = k * cfg.dt;
    if (stop != nullptr && k > 0) {
      const int sig = stop->load(std::memory_order_relaxed);
      if (sig != 0) {
        stop_run(RunOutcome::kInterrupted, "interrupted (signal " + std::to_string(sig) +
                                               ") before the sample at t = " + fmt_time(t) + " s");
        break;
      }
    }
    if (samples_done != nullptr) samples_done->store(k, std::memory_order_relaxed);
    // --- sample and sense
    const fm::PlantSample& plant_sample = unit->sample();  // at t = k dt; tau over (t_k-1, t_k]
    fm::MeasuredSample meas = plant_sample.measured;
    // Faults between the sensors and the estimator; never on sample 0.
    const bool faulted = inject_sensors && k > 0 && injector.apply(k, meas);
    if (trunk_filter) trunk_filter->apply(t, meas);  // p_WB, v_WB from the filter
    if (faulted)
      ++res.sensor_faulted_samples;
    else
      last_good = meas;
    const fm::MeasuredSample& meas_ctrl = faulted ? last_good : meas;  // zero-order hold
    // --- schedule, estimate, control
    const fc::GaitState gait = controller.schedule(t);
    std::array<bool, kNumLegs> s_phi{};
    std::array<double, kNumLegs> subphase{};
    for (int leg = 0; leg < kNumLegs; ++leg) {
      s_phi[leg] = gait.legs[leg].s_phi;
      subphase[leg] = gait.legs[leg].subphase;
    }
    to_sensor_sample(meas, sensed);
    sensed.s_phi = s_phi;
    sensed.phi = subphase;
    if (n_extra > 0) {  // the arm's encoders and the hold torque held over (t_k-1, t_k]
      extra_encoders.sample(plant_model.joint_angles(unit->plant()->q()).tail(n_extra), q_extra,
                            qd_extra, qd_extra_valid);  // in process only (make_loop_plant)
      sensed.q_extra = q_extra;
      if (qd_extra_valid)
        sensed.qd_extra = qd_extra;
      else
        sensed.qd_extra.setZero(n_extra);  // no rate before the second sample
      sensed.tau_extra = tau_extra;
    }
    const fe::EstimatorOutput& est = estimator->update(t, sensed);
    if (trunk_filter) {  // P(c): the next tick's leg trust (without P(c): s_hat as 0 / 1)
      if (res.estimator_outputs.p_contact) {
        trunk_filter->set_trust(est);
      } else {
        std::array<double, kNumLegs> trust{};
        for (int leg = 0; leg < kNumLegs; ++leg) trust[leg] = est.legs[leg].s_hat ? 1.0 : 0.0;
        trunk_filter->set_trust(trust);
      }
    }
    // The same state assembly as the estimator's, for the controller and the observer bank
    // (from the held sample while the estimator's input is corrupted).
    if (faulted) {
      to_sensor_sample(meas_ctrl, sensed_ctrl);
      sensed_ctrl.s_phi = s_phi;
      sensed_ctrl.phi = subphase;
      sensed_ctrl.q_extra = sensed.q_extra;  // the arm's signals are not faulted
      sensed_ctrl.qd_extra = sensed.qd_extra;
      sensed_ctrl.tau_extra = sensed.tau_extra;
    }
    const bool assembled =
        fmu::assemble_state(faulted ? sensed_ctrl : sensed, q_meas, u_meas, tau_meas);
    // The in-process estimator has just computed these terms from the same sample on the
    // same model (estimator_description() applies the rotor choice that terms_eval's
    // RigidBodyTerms applies itself): reuse them; otherwise compute them here.
    const bool shared = in_process != nullptr && !faulted && assembled;
    if (!shared) terms_eval.compute(q_meas, u_meas, tau_meas, computed_terms);
    const fe::DynamicsTerms& terms = shared ? in_process->dynamics() : computed_terms;
    const Eigen::Vector3d w_W = Eigen::Vector3d(u_meas.head<3>());
    if (est.status != fe::UpdateStatus::kOk) ++res.estimator_rejected;
    if (est.status == fe::UpdateStatus::kOk && est.resynced) ++res.estimator_resyncs;
    if (faulted) {
      bank.skip();
    } else {
      bank.update(terms);
    }

    in.t_s = t;
    in.trunk.quat_WB = meas_ctrl.quat_WB;
    in.trunk.p_WB = meas_ctrl.p_WB;
    in.trunk.v_WB = meas_ctrl.v_WB;
    in.trunk.w_WB = w_W;
    in.q = meas_ctrl.q;
    in.qd = meas_ctrl.qd;
    fc::set_from_dynamics_terms(terms, in);
    for (int leg = 0; leg < kNumLegs; ++leg)
      in.leg_mode[leg] = event_mode ? est.legs[leg].mode : fe::LegMode::kStance;
    if (fmu_controller) fill_slot_sample(meas_ctrl, est, gait, cfg.command, slot_sample);
    const fc::ControllerOutput& out = fmu_controller ? no_controller_output : controller.update(in);
    if (fmu_controller) fmu_controller->update(t, slot_sample);

    // --- ground truth, metrics, trace
    const auto& contacts = plant_sample.contacts;
    const std::array<Eigen::Vector3d, kNumLegs>& p_WF_true = plant_sample.p_WF;
    const Eigen::Vector3d p_WB = plant_sample.truth.p_WB;
    const Eigen::Vector3d rpy = roll_pitch_yaw(plant_sample.truth.quat_WB);
    const double ground = terrain->height(p_WB.x(), p_WB.y());
    const bool after_settle = t >= cfg.settle;
    Sample sample;
    sample.t = t;
    sample.p_WB = p_WB;
    sample.rpy = rpy;
    sample.v_WB = plant_sample.truth.v_WB;
    sample.p_WB_est = meas.p_WB;
    sample.v_WB_est = meas.v_WB;
    sample.ground_z = ground;
    sample.sensor_fault = faulted;
    sample.estimator_status = est.status;
    for (int leg = 0; leg < kNumLegs; ++leg) {
      LegSample& ls = sample.legs[leg];
      const fe::LegEstimate& le = est.legs[leg];
      ls.s = contacts[leg].normal_force > cfg.contact_force_threshold;
      ls.f_true_W = contacts[leg].f_W;
      ls.p_z_true = p_WF_true[leg].z();
      ls.s_phi = s_phi[leg];
      ls.subphase = subphase[leg];
      ls.p_z = terms.p_WF[leg].z();
      ls.p_phase = le.p_phase;
      ls.p_height = le.p_height;
      ls.p_force = le.p_force;
      ls.p_contact = le.p_contact;
      ls.s_hat = le.s_hat;
      ls.mode = le.mode;
      ls.f_hat_W = le.f_hat_W;
      for (int o = 0; o < fe::kNumObserverKinds; ++o)
        ls.f_obs_W[o] = bank.foot_force(static_cast<fe::ObserverKind>(o), leg).f_W;
      ls.action = out.action[leg];
      ls.force_valid = le.force_valid;
      if (after_settle) {
        s_true[leg].push_back(ls.s);
        s_hat_seq[leg].push_back(ls.s_hat);
        s_phi_seq[leg].push_back(ls.s_phi);
        swing_mask[leg].push_back(!ls.s_phi && !ls.s);
        settled_mask[leg].push_back(!ls.s_phi && !ls.s && k - last_contact[leg] >= settle_samples);
        stance_mask[leg].push_back(ls.s_phi && ls.s);
        f_true[leg].push_back(ls.f_true_W);
        for (int o = 0; o < fe::kNumObserverKinds; ++o) f_obs[leg][o].push_back(ls.f_obs_W[o]);
        res.locomotion.peak_normal_force =
            std::max(res.locomotion.peak_normal_force, contacts[leg].normal_force);
        if (prev_s_phi[leg] && !ls.s_phi) {
          ++res.locomotion.scheduled_liftoffs;
          res.locomotion.max_liftoff_force =
              std::max(res.locomotion.max_liftoff_force, contacts[leg].normal_force);
        }
      }
      prev_s_phi[leg] = ls.s_phi;
      if (ls.s) last_contact[leg] = k;
    }
    if (cfg.record_trace) res.trace.push_back(sample);
    if (cfg.record_trace && fmu_controller)
      res.controller_trace.push_back({meas_ctrl.q, meas_ctrl.qd, fmu_controller->tau()});
    if (cfg.record_estimator_inputs) {
      res.estimator_inputs.push_back(sensed);
      std::array<bool, kNumLegs> s_now{};
      for (int leg = 0; leg < kNumLegs; ++leg) s_now[leg] = sample.legs[leg].s;
      res.true_contact.push_back(s_now);
    }
    res.locomotion.t_end = t;
    res.locomotion.collisions = out.collisions;
    if (after_settle) {
      if (t_settle < 0) {
        t_settle = t;
        x_settle = p_WB.x();
      }
      res.locomotion.max_height_dev =
          std::max(res.locomotion.max_height_dev, std::abs(p_WB.z() - ground - z0));
      res.locomotion.max_roll_deg =
          std::max(res.locomotion.max_roll_deg, std::abs(rpy.x()) * 180 / std::numbers::pi);
      res.locomotion.max_pitch_deg =
          std::max(res.locomotion.max_pitch_deg, std::abs(rpy.y()) * 180 / std::numbers::pi);
      if (t > t_settle) res.locomotion.mean_vx = (p_WB.x() - x_settle) / (t - t_settle);
      res.locomotion.qp_fallbacks += out.qp_fallback ? 1 : 0;
      res.locomotion.max_clipped_joints =
          std::max(res.locomotion.max_clipped_joints, out.clipped_joints);
      const Eigen::Vector3d e_p = meas.p_WB - p_WB, e_v = meas.v_WB - sample.v_WB;
      if (e_p.allFinite() && e_v.allFinite()) {
        se_p2 += e_p.cwiseAbs2();
        se_v2 += e_v.cwiseAbs2();
        res.trunk_state.position_max_norm = std::max(res.trunk_state.position_max_norm, e_p.norm());
        ++res.trunk_state.samples;
      }
    }
    leg_joints = plant_sample.truth.q;  // = joint_angles(q)'s legs (Plant::true_sample)
    count_limit_hits(robot, leg_joints, t, limit_hits);
    const double fall_rad = cfg.fall_angle_deg * std::numbers::pi / 180;
    if (p_WB.z() - ground < cfg.fall_height || std::abs(rpy.x()) > fall_rad ||
        std::abs(rpy.y()) > fall_rad) {
      res.locomotion.fell = true;
      break;
    }
    if (k == n) break;
    if (fmu_controller) {
      const int clipped =
          clip_to_effort(fmu_controller->tau(), controller_params.effort_limit, tau);
      if (t >= cfg.settle)
        res.locomotion.max_clipped_joints = std::max(res.locomotion.max_clipped_joints, clipped);
    } else {
      for (int j = 0; j < fm::kNumJoints; ++j) tau[j] = out.tau[j];
    }
    if (n_extra > 0) {  // the arm's hold, on its encoders (sampled above)
      extra_hold.torques(q_extra, qd_extra, qd_extra_valid, tau_extra);
      tau.tail(n_extra) = tau_extra;
    }
    if (k == nan_torque_k)
      tau[cfg.faults.nan_torque_joint] = std::numeric_limits<double>::quiet_NaN();
    try {
      unit->step(tau);  // holds tau over (t_k, t_k+1], advances, samples t_k+1
    } catch (const std::invalid_argument& e) {
      stop_run(
          RunOutcome::kTorqueRefused,
          "the plant refused the joint torques after the sample at t = " + fmt_time(t) +
              " s: " + e.what() +
              (fmu_controller ? " (torques from the controller FMU " + cfg.controller_fmu_path + ")"
                              : std::string()));
      break;
    } catch (const fm::IntegrationError& e) {
      res.failure_time = e.time();
      stop_run(RunOutcome::kIntegrationFailed,
               "integration failed after the sample at t = " + fmt_time(t) + " s: " + e.what());
      break;
    } catch (const fmu::FmuError& e) {  // the plant FMU's doStep failed (its integration)
      stop_run(RunOutcome::kIntegrationFailed, "the plant FMU's step after the sample at t = " +
                                                   fmt_time(t) + " s failed: " + e.what());
      break;
    }
  }
  res.stop_time = res.locomotion.t_end;
  res.robot_json = robot_json(robot, cfg, &limit_hits);

  // --- metrics
  std::vector<DetectionMetrics> parts;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    DetectionOptions opt = cfg.detection;
    opt.dt = cfg.dt;
    res.detection_per_leg[leg] =
        detection_metrics(s_true[leg], s_hat_seq[leg], s_phi_seq[leg], opt);
    parts.push_back(res.detection_per_leg[leg]);
  }
  res.detection = combine(parts);
  // One bounce definition (metrics.hpp): a true lift-off within bounce_gap_s of a true touchdown.
  res.locomotion.touchdown_bounces = res.detection.bounces;
  for (int o = 0; o < fe::kNumObserverKinds; ++o) {
    // Pool the legs: sum of squared errors over all legs' masked samples.
    double se_swing = 0, se_settled = 0, se_stance = 0;
    int n_swing = 0, n_settled = 0, n_stance = 0;
    for (int leg = 0; leg < kNumLegs; ++leg) {
      for (size_t k = 0; k < f_true[leg].size(); ++k) {
        const double e2 = (f_obs[leg][o][k] - f_true[leg][k]).squaredNorm();
        if (swing_mask[leg][k]) se_swing += e2, ++n_swing;
        if (settled_mask[leg][k]) se_settled += e2, ++n_settled;
        if (stance_mask[leg][k]) se_stance += e2, ++n_stance;
      }
    }
    const double nan = std::numeric_limits<double>::quiet_NaN();
    res.force.swing[o] = n_swing ? std::sqrt(se_swing / n_swing) : nan;
    res.force.swing_settled[o] = n_settled ? std::sqrt(se_settled / n_settled) : nan;
    res.force.stance[o] = n_stance ? std::sqrt(se_stance / n_stance) : nan;
  }
  {
    TrunkStateErrors& ts = res.trunk_state;
    const double m = ts.samples > 0 ? ts.samples : std::numeric_limits<double>::quiet_NaN();
    ts.position_rms = (se_p2 / m).cwiseSqrt();
    ts.velocity_rms = (se_v2 / m).cwiseSqrt();
    ts.position_rms_norm = std::sqrt(se_p2.sum() / m);
    ts.velocity_rms_norm = std::sqrt(se_v2.sum() / m);
  }
  if (fmu_controller) res.controller_rejected = fmu_controller->rejected();
  res.integrator = unit->stats();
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
