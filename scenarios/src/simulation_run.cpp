// The closed-loop run (simulation.hpp Simulation, run_simulation): builds the units of the
// built-in wiring (loop_units.hpp) from a SimulationConfig and steps them with the master.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>

#include "footfall/fmu/fmu_estimator.hpp"
#include "footfall/fmu/sensor_estimator.hpp"
#include "footfall/model/sampled_plant.hpp"
#include "footfall/scenarios/master.hpp"
#include "footfall/scenarios/robot_defaults.hpp"
#include "footfall/scenarios/simulation.hpp"
#include "loop_plant.hpp"
#include "loop_probe.hpp"
#include "loop_units.hpp"
#include "plant_unit.hpp"
#include "text_format.hpp"
#include "trunk_state.hpp"

namespace footfall::scenarios {
namespace {

namespace fm = footfall::model;
namespace fe = footfall::estimator;
namespace fc = footfall::control;


// The loop's estimator: in process, a third-party FMU in the slot, or footfall's FMU.
std::unique_ptr<fmu::SensorEstimator> make_estimator(const SimulationConfig& cfg,
                                                     const fm::RobotDescription& robot,
                                                     const fe::EstimatorParams& est_params) {
  if (cfg.estimator_backend == EstimatorBackend::kInProcess)
    return std::make_unique<fmu::InProcessEstimator>(loop_estimator(cfg, robot));
  if (cfg.estimator_backend == EstimatorBackend::kExternalFmu)
    return std::make_unique<fmu::SlotEstimator>(cfg.fmu_path, cfg.dt, cfg.fmu_parameters,
                                                fmu::LogHandler{}, cfg.fmu_ports);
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
  return fmu_estimator;
}

}  // namespace

struct Simulation::State {
  MasterState master;
};

// Everything a run holds, in construction order (the units refer to the members before them).
struct Simulation::Impl {
  Impl(const SimulationConfig& config, Options options, const std::atomic<int>* stop_flag,
       std::atomic<long long>* done);
  void stop_run(RunOutcome outcome, const std::string& reason);

  SimulationConfig cfg;  // the units refer to it
  Options options;
  const std::atomic<int>* stop;
  std::atomic<long long>* samples_done;
  std::chrono::steady_clock::time_point wall0 = std::chrono::steady_clock::now();
  SimulationResult res;
  fm::RobotDescription robot;
  std::shared_ptr<const fm::Terrain> terrain;
  std::unique_ptr<fm::RobotModel> plant_model, estimator_model;
  std::unique_ptr<fmu::SensorEstimator> estimator;
  std::unique_ptr<fc::LocomotionController> controller;
  std::unique_ptr<fmu::SlotController> fmu_controller;  // an external controller FMU
  long long n = 0;                                      // the last sample
  std::unique_ptr<detail::PlantUnit> plant;
  std::unique_ptr<detail::SensorFaultUnit> sensor_faults;
  std::unique_ptr<detail::TrunkStateUnit> trunk_state;
  std::unique_ptr<detail::SampleHoldUnit> hold;
  std::unique_ptr<detail::SchedulerUnit> scheduler;
  std::unique_ptr<detail::EstimatorUnit> estimator_unit;
  std::unique_ptr<detail::DynamicsUnit> dynamics;
  std::unique_ptr<detail::ObserverUnit> observers;
  std::unique_ptr<detail::ControllerUnit> controller_unit;
  std::unique_ptr<detail::JointHoldUnit> arm_hold;
  std::unique_ptr<detail::TorqueMux> torques;
  std::unique_ptr<detail::TorqueFaultUnit> torque_faults;
  std::unique_ptr<detail::LoopProbe> probe;
  std::unique_ptr<Master> master;
  bool ended = false;
  bool finished = false;
};

Simulation::Impl::Impl(const SimulationConfig& config, Options opts,
                       const std::atomic<int>* stop_flag, std::atomic<long long>* done)
    : cfg(config), options(opts), stop(stop_flag), samples_done(done) {
  cfg.validate();
  res.name = cfg.name;

  // The plant (truth) and the estimator's model (possibly mismatched, no contact).
  const std::string urdf = cfg.urdf.empty() ? fm::embedded_cheetah3_urdf() : cfg.urdf;
  robot = fm::load_quadruped(urdf, cfg.legs);
  terrain = fm::make_terrain(cfg.terrain);
  plant_model = std::make_unique<fm::RobotModel>(
      robot, cfg.plant.model_options(cfg.plant.sensors.gravity), terrain, cfg.plant.contact);
  // Extra joints (an arm): held by a joint PD on their encoders in the plant; in the estimator's
  // model (its dynamics terms, which the controller shares, cover them), locked at their nominal
  // pose in the controller's derived parameters (robot_defaults.hpp).
  estimator_model = std::make_unique<fm::RobotModel>(fm::apply_mismatch(robot, cfg.mismatch));
  const control::JointHold extra_hold(extra_joint_hold(robot, cfg.extra_joints, cfg.dt));
  const int n_extra = extra_hold.params().size();
  fm::JointEncoders extra_encoders = fm::extra_joint_encoders(cfg.plant.sensors, robot);

  if (const auto bad =
          fm::leg_joint_outside_limits(robot, cfg.nominal_joints, cfg.plant.joint_limit_scale))
    throw std::invalid_argument("scenario '" + cfg.name + "': robot.nominal_joints: " + *bad);
  // Initial pose: the controller's nominal stance, the lowest foot sphere (the robot's: the
  // URDF's collision sphere, else robot.default_foot_radius, as the contact) just above ground.
  const Eigen::VectorXd q0 = standing_q(*plant_model, cfg.nominal_joints, *terrain,
                                        cfg.initial_clearance,
                                        extra_joint_nominal(robot, cfg.extra_joints));
  fm::SampledPlantOptions unit_options;
  unit_options.snapshots = options.savable;
  unit_options.acceleration = cfg.trunk_state == TrunkStateSource::kKalman;  // accelerometer
  std::unique_ptr<detail::LoopPlant> unit =
      detail::make_loop_plant(cfg, robot, *plant_model, q0, unit_options);
  res.plant = cfg.plant_backend;
  res.plant_fmu = plant_fmu_file(cfg);
  fe::EstimatorParams est_params = cfg.estimator;
  est_params.fsm.start_in_stance = true;  // the robot starts standing
  // The trunk-state filter needs only the legs' kinematics: the arm locked.
  const fm::RobotDescription filter_robot =
      estimator_description(cfg, controller_description(cfg, robot));
  estimator = make_estimator(cfg, robot, est_params);
  const auto* in_process = dynamic_cast<const fmu::InProcessEstimator*>(estimator.get());
  res.estimator_outputs = estimator->outputs_available();
  // The event-based controller acts on the estimator's FSM modes.
  if (cfg.controller.mode == fc::ControlMode::kEventBased && !res.estimator_outputs.mode)
    throw std::invalid_argument("scenario '" + cfg.name + "': controller.mode event needs the " +
                                "estimator's per-leg FSM mode; the FMU " + cfg.fmu_path +
                                " has no output 'mode' (Int32[4]): run it in timed mode");
  fe::ObserverBank bank(cfg.estimator.observer.cutoff_hz, cfg.dt, estimator_model->nu(),
                        cfg.estimator.force_map, cfg.estimator.friction_compensation);
  // Torques are clipped to the URDF's effort limits (abad, hip, knee of the first leg; the
  // controller takes one limit per joint role).
  fc::ControllerParams controller_params = cfg.controller;
  const auto& leg0 = (*robot.legs)[0].body;
  for (int r = 0; r < fm::kJointsPerLeg; ++r)
    controller_params.effort_limit[r] = robot.bodies[leg0[r]].effort;
  const long long n_samples = run_sample_count(cfg.duration, cfg.dt);
  controller = std::make_unique<fc::LocomotionController>(controller_params);
  // An external controller FMU (controller slot): footfall's controller then only schedules.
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
    se.gravity = plant_model->gravity();
    trunk_filter = std::make_unique<detail::TrunkStateFilter>(
        filter_robot, se, plant_model->gravity(), Eigen::Vector3d(q0.segment<3>(4)));
  }
  res.parameters_json = parameters_json(
      cfg.plant,
      cfg.controller_backend == ControllerBackend::kExternalFmu ? nullptr : &cfg.controller,
      cfg.estimator_backend == EstimatorBackend::kExternalFmu ? nullptr : &est_params,
      trunk_filter != nullptr ? &se : nullptr);
  n = n_samples - 1;  // validate() bounded it: <= kMaxRunSamples (10^9)
  if (cfg.record_trace) res.trace.reserve(static_cast<std::size_t>(n + 1));
  const double z0 = q0[6] - terrain->height(q0[4], q0[5]);
  const long nan_torque_k =
      cfg.faults.nan_torque_at_s >= 0 ? std::lround(cfg.faults.nan_torque_at_s / cfg.dt) : -1;

  // The units and the built-in wiring (loop_units.hpp), stepped by the master.
  const double h = cfg.dt;
  plant = std::make_unique<detail::PlantUnit>(std::move(unit), *plant_model,
                                              std::move(extra_encoders), h);
  sensor_faults = std::make_unique<detail::SensorFaultUnit>(cfg.faults.sensors, h, n + 1);
  trunk_state = std::make_unique<detail::TrunkStateUnit>(std::move(trunk_filter),
                                                         res.estimator_outputs.p_contact, h);
  hold = std::make_unique<detail::SampleHoldUnit>(h);
  scheduler = std::make_unique<detail::SchedulerUnit>(*controller, h);
  estimator_unit = std::make_unique<detail::EstimatorUnit>(*estimator, n_extra, h);
  dynamics = std::make_unique<detail::DynamicsUnit>(*estimator_model, cfg.estimator_rotors,
                                                    in_process, n_extra, h);
  observers = std::make_unique<detail::ObserverUnit>(std::move(bank), h);
  controller_unit =
      std::make_unique<detail::ControllerUnit>(*controller, fmu_controller.get(), cfg.command, h);
  arm_hold = std::make_unique<detail::JointHoldUnit>(extra_hold, h);
  torques = std::make_unique<detail::TorqueMux>(n_extra, h);
  torque_faults = std::make_unique<detail::TorqueFaultUnit>(
      nan_torque_k, cfg.faults.nan_torque_joint, plant_model->num_joints(), h);
  probe = std::make_unique<detail::LoopProbe>(cfg, robot, *terrain, z0, fmu_controller != nullptr,
                                              n, res);
  master = std::make_unique<Master>(
      std::vector<Unit*>{plant.get(), sensor_faults.get(), trunk_state.get(), hold.get(),
                         scheduler.get(), estimator_unit.get(), dynamics.get(), observers.get(),
                         controller_unit.get(), arm_hold.get(), torques.get(),
                         torque_faults.get(), probe.get()},
      detail::loop_wiring());
}

void Simulation::Impl::stop_run(RunOutcome outcome, const std::string& reason) {
  res.complete = false;
  res.outcome = outcome;
  res.stop_reason = reason;
}

Simulation::Simulation(const SimulationConfig& config, Options options,
                       const std::atomic<int>* stop, std::atomic<long long>* samples_done)
    : impl_(std::make_unique<Impl>(config, options, stop, samples_done)) {}

Simulation::~Simulation() = default;

long long Simulation::last_sample() const { return impl_->n; }
long long Simulation::next_sample() const { return impl_->master->next_sample(); }
bool Simulation::ended() const { return impl_->ended; }

bool Simulation::advance_to(long long k) {
  Impl& s = *impl_;
  if (s.finished) throw std::logic_error("Simulation: advance_to after finish()");
  if (s.ended) return false;
  const long long target = std::min(k, s.n);
  if (target < s.master->next_sample()) return true;
  const double h = s.cfg.dt;
  // A failed plant step: the sample after which it failed.
  const auto after = [&] { return fmt_time(static_cast<double>(s.master->last_sample()) * h); };
  try {
    const RunEnd end = s.master->run(target, s.stop, s.samples_done);
    if (end.kind == RunEnd::Kind::kInterrupted)
      s.stop_run(RunOutcome::kInterrupted,
                 "interrupted (signal " + std::to_string(end.signal) +
                     ") before the sample at t = " + fmt_time(static_cast<double>(end.k + 1) * h) +
                     " s");
    s.ended = end.kind != RunEnd::Kind::kCompleted || target == s.n;
  } catch (const std::invalid_argument& e) {
    if (!s.plant->step_failed()) throw;
    s.ended = true;
    s.stop_run(RunOutcome::kTorqueRefused,
               "the plant refused the joint torques after the sample at t = " + after() +
                   " s: " + e.what() +
                   (s.fmu_controller
                        ? " (torques from the controller FMU " + s.cfg.controller_fmu_path + ")"
                        : std::string()));
  } catch (const fm::IntegrationError& e) {
    if (!s.plant->step_failed()) throw;
    s.ended = true;
    s.res.failure_time = e.time();
    s.stop_run(RunOutcome::kIntegrationFailed,
               "integration failed after the sample at t = " + after() + " s: " + e.what());
  } catch (const fmu::FmuError& e) {  // the plant FMU's doStep failed (its integration)
    if (!s.plant->step_failed()) throw;
    s.ended = true;
    s.stop_run(RunOutcome::kIntegrationFailed,
               "the plant FMU's step after the sample at t = " + after() + " s failed: " + e.what());
  }
  return !s.ended;
}

SimulationResult Simulation::finish() {
  Impl& s = *impl_;
  if (s.finished) throw std::logic_error("Simulation: finish() called twice");
  s.finished = true;
  SimulationResult& res = s.res;
  res.stop_time = res.locomotion.t_end;
  res.robot_json = robot_json(s.robot, s.cfg, &s.probe->limit_hits());
  res.sensor_faulted_samples = s.sensor_faults->faulted_samples();
  s.probe->finish();
  if (s.fmu_controller) res.controller_rejected = s.fmu_controller->rejected();
  res.integrator = s.plant->stats();
  res.step_limits = s.plant->step_limits();
  res.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - s.wall0).count();
  return res;
}

std::shared_ptr<const Simulation::State> Simulation::save() {
  Impl& s = *impl_;
  if (!s.options.savable)
    throw std::logic_error("Simulation: built without Options::savable, it cannot save");
  if (s.ended || s.finished)
    throw std::logic_error("Simulation: the run has ended; save before its end");
  auto state = std::make_shared<State>();
  state->master = s.master->save();
  return state;
}

void Simulation::restore(const State& state) {
  Impl& s = *impl_;
  if (!s.options.savable)
    throw std::logic_error("Simulation: built without Options::savable, it cannot restore");
  s.master->restore(state.master);
  s.ended = false;
  s.finished = false;
}

SimulationResult run_simulation(const SimulationConfig& cfg, const std::atomic<int>* stop,
                                std::atomic<long long>* samples_done) {
  Simulation sim(cfg, {}, stop, samples_done);
  sim.advance_to(sim.last_sample());
  return sim.finish();
}

}  // namespace footfall::scenarios
