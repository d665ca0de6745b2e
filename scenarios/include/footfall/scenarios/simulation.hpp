// The closed loop at one sample period dt (1 kHz by default), as units on the master
// (master.hpp; the units and their wiring table: scenarios/src/loop_units.hpp):
//
//   t_k: plant state --sensors--> measured signals
//        measured q, u --estimator model (mismatched)--> dynamics terms (S^T tau: the torque
//        held over (t_k-1, t_k])
//        gait scheduler -> s_phi, subphase -> estimator (observer, fusion, FSM) -> modes
//        controller (timed: s_phi; event: the FSM's modes) -> joint torques
//   (t_k, t_k+1]: CVODE integrates the plant with the torques held
//
// Ground truth (contact and force per foot, trunk pose) goes only to the trace and the
// metrics. Deterministic: same config, same binary -> bit-identical trace (fault schedules
// included: they are seeded).
//
// Faults (SimulationConfig::faults, FaultInjection below):
//  - sensor dropouts / NaN bursts (model::SensorFaultInjector, between the sensors and the
//    estimator): the estimator gets the corrupted sample and refuses it; the controller (and
//    the observer bank of the metrics) hold the last good sample, the bank skips the sample.
//    Sample 0 is never corrupted (the controller needs one good sample to hold).
//  - a NaN joint torque sent to the plant: the plant refuses it and the run stops.
// How a run ends (SimulationResult::outcome): it completes (the duration, or a fall, which
// is a regular outcome), or it STOPS early with everything up to the last good sample kept
// and `complete = false`, `stop_reason`, `stop_time`: CVODE failed (model::IntegrationError),
// the plant refused the torques, or it was interrupted (the `stop` flag of run_simulation).
// Configuration errors still throw (std::invalid_argument, before anything runs).
#pragma once

#include <Eigen/Core>
#include <array>
#include <atomic>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "footfall/control/locomotion.hpp"
#include "footfall/estimator/estimator.hpp"
#include "footfall/estimator/state_estimator.hpp"
#include "footfall/fmu/sensor_estimator.hpp"
#include "footfall/fmu/slot_controller.hpp"
#include "footfall/fmu/slot_estimator.hpp"
#include "footfall/fmu/variables.hpp"
#include "footfall/model/contact.hpp"
#include "footfall/model/plant.hpp"
#include "footfall/model/plant_parameters.hpp"
#include "footfall/model/robot_description.hpp"
#include "footfall/model/sensors.hpp"
#include "footfall/model/terrain.hpp"
#include "footfall/scenarios/metrics.hpp"
#include "footfall/scenarios/robot_defaults.hpp"

namespace footfall::scenarios {

inline constexpr int kNumLegs = estimator::kNumLegs;

// Where the estimator runs: in this process, or inside one of the two FMUs the build makes
// (fmu/), loaded by footfall's own importer. Both take the same sensor-level samples
// (fmu::SensorSample) and give bit-identical traces. The FMUs carry the embedded Cheetah 3
// URDF; another robot's URDF is copied into the FMU's resources/ and its leg map set
// (fmu::FmuEstimator::use_robot). No model mismatch, no joints outside the legs (the FMU has
// the 12 leg joints' inputs). kExternalFmu: any FMI 2.0 /
// 3.0 co-simulation contact-estimator FMU (`fmu_path`, its FMI version from its
// modelDescription) connected by name through the estimator slot
// (footfall/fmu/slot_estimator.hpp): the master offers it the sensor-level signals and reads
// its contact estimate s_hat (required) and whatever optional outputs it has; footfall's
// estimator parameters (`estimator`) do not apply, `fmu_parameters` set the FMU's own.
enum class EstimatorBackend { kInProcess, kFmi2, kFmi3, kExternalFmu };

// Where the joint torques come from: footfall's LocomotionController (kInProcess), or
// (kExternalFmu) any FMI 2.0 / 3.0 co-simulation controller FMU (`controller_fmu_path`)
// connected by name through the controller slot (footfall/fmu/slot_controller.hpp): the master
// offers it the measured joints, the trunk state estimate, the estimator's s_hat and mode of
// the tick, the gait schedule and the command, and applies its tau_joint over the next sample.
// footfall's gait scheduler and estimator keep running; the controller's own settings
// (`controller`: gains, timed / event) do not apply, `controller_fmu_parameters` set the FMU's.
enum class ControllerBackend { kInProcess, kExternalFmu };
std::string_view controller_backend_name(ControllerBackend backend);  // "in_process", ...

// Where the plant (the robot, its contact and its sensors) runs: model::SampledPlant in this
// process (kInProcess), or inside the plant FMU the build makes (fmu/: footfall_plant.fmu,
// FMI 2.0; footfall_plant_fmi3.fmu, FMI 3.0; `plant_fmu_path`, default default_plant_fmu_path())
// loaded by footfall's importer (fmu::FmuPlant: the same sample / step contract, the FMI
// co-simulation convention: torques set at t_k held over (t_k, t_k+1], outputs at t_k+1 after
// doStep). Both give bit-identical traces. The FMU plant needs flat terrain, the default leg
// map and a robot with the 12 leg joints only (no arm).
enum class PlantBackend { kInProcess, kFmi2, kFmi3 };
std::string_view plant_backend_name(PlantBackend backend);  // "in_process", "fmi2", "fmi3"

// Where the trunk position and velocity that the contact estimator and the controller get
// come from. kKalman: estimator::StateEstimator on the IMU (attitude, gyro, accelerometer),
// the encoders and the contact estimator's P(c) of the previous tick, started at the true
// initial pose at rest (the odometry origin). kTruthNoise: ground truth plus the sensors'
// white noise (SensorParams position/velocity_noise_std), the comparison stand-in.
enum class TrunkStateSource { kKalman, kTruthNoise };

// Fault injection (robustness runs and tests; configured in C++ or by CLI flags, not by
// scenario files).
struct FaultInjection {
  model::SensorFaultParams sensors;  // dropouts / NaN bursts (model/sensors.hpp); seeded
  // The joint torques sent to the plant after the sample at this time get a NaN at joint
  // `nan_torque_joint` (0..11, leg-major). < 0: off.
  double nan_torque_at_s = -1.0;
  int nan_torque_joint = 0;
  bool any() const { return sensors.any() || nan_torque_at_s >= 0; }
  void validate() const;  // throws std::invalid_argument naming the field
};

struct SimulationConfig {
  std::string name = "scenario";
  std::string urdf;                   // empty: the embedded Cheetah 3 model
  model::LegMapConfig legs;
  // Joint angles of the initial standing pose, leg-major [rad]: Cheetah 3's (0, -0.8, 1.6)
  // per leg; for another URDF the scenario file derives them (robot_defaults.hpp).
  control::JointVector nominal_joints =
      (control::JointVector() << 0, -0.8, 1.6, 0, -0.8, 1.6, 0, -0.8, 1.6, 0, -0.8, 1.6).finished();
  // The revolute joints outside the legs (an arm): hold pose and gains (robot_defaults.hpp,
  // extra_joint_hold); empty vectors: derived.
  ExtraJointSettings extra_joints;
  model::TerrainSpec terrain;
  // The plant's settings (model/plant_parameters.hpp: one row per scenario key, e.g.
  // contact.stiffness): drives, foot contact, sensors, integrator. plant.sensors.seed is the
  // run's seed, plant.sensors.dt (the table's sample_period) must equal dt.
  model::PlantParams plant;
  model::RotorModel estimator_rotors = model::RotorModel::kArmature;  // armature or lumped
  PlantBackend plant_backend = PlantBackend::kInProcess;
  std::string plant_fmu_path;         // empty: default_plant_fmu_path() of the backend's version
  TrunkStateSource trunk_state = TrunkStateSource::kKalman;
  // kKalman's filter. run_simulation sets dt (= dt), gravity (the plant's) and foot_height
  // (the estimator robot's foot radius: a stance foot's sphere centre above flat ground).
  estimator::StateEstimatorParams state_estimator;
  model::ModelMismatch mismatch;      // estimator model = plant model with this mismatch
  estimator::EstimatorParams estimator;
  EstimatorBackend estimator_backend = EstimatorBackend::kInProcess;
  std::string fmu_path;               // empty: default_fmu_path() of the backend's version
  // kExternalFmu: the FMU's parameters set by name (the others keep their start values).
  std::vector<fmu::SlotParameter> fmu_parameters;
  fmu::SlotPortMap fmu_ports;  // kExternalFmu: slot port -> FMU variable, for other names
  control::ControllerParams controller;  // mode (timed / event), gait, gains
  ControllerBackend controller_backend = ControllerBackend::kInProcess;
  std::string controller_fmu_path;  // kExternalFmu: the FMU
  // kExternalFmu: the FMU's parameters set by name (the others keep their start values).
  std::vector<fmu::SlotParameter> controller_fmu_parameters;
  fmu::SlotPortMap controller_fmu_ports;  // kExternalFmu: slot port -> FMU variable
  control::Command command;
  double duration = 10.0;             // [s]
  double dt = 1e-3;                   // sample period [s] (estimator, controller, sensors)
  double settle = 1.0;                // metrics ignore [0, settle) [s]
  double initial_clearance = 0.001;   // lowest foot sphere above the ground at t = 0 [m]
  double contact_force_threshold = 0.0;  // true contact: normal force above this [N]
  double fall_height = 0.25;          // trunk below this above the ground: fallen [m]
  double fall_angle_deg = 40.0;       // |roll| or |pitch| above this: fallen
  DetectionOptions detection;
  bool record_trace = true;
  // Keep the estimator's sensor-level inputs and the true contact of every sample, so the
  // estimator can be replayed with other parameters without re-simulating the plant (in
  // timed mode the estimator does not change the plant's run).
  bool record_estimator_inputs = false;
  FaultInjection faults;
  void validate() const;              // throws std::invalid_argument naming the field
};

// One sample of the trace (all World frame).
struct LegSample {
  bool s = false;            // true contact (normal force > threshold)
  Eigen::Vector3d f_true_W = Eigen::Vector3d::Zero();  // true contact force on the foot [N]
  double p_z_true = 0;       // true foot point height [m]
  bool s_phi = false;        // scheduled contact
  double subphase = 0;       // [0, 1)
  double p_z = 0;            // foot height from measured joints (estimator's input) [m]
  double p_phase = 0, p_height = 0, p_force = 0, p_contact = 0;
  bool s_hat = false;
  estimator::LegMode mode = estimator::LegMode::kStance;
  Eigen::Vector3d f_hat_W = Eigen::Vector3d::Zero();  // the estimator's force [N]
  std::array<Eigen::Vector3d, estimator::kNumObserverKinds> f_obs_W{};  // all three observers
  control::LegAction action = control::LegAction::kStance;
  bool force_valid = true;   // the estimator's force was usable (not a near-singular leg)
};

struct Sample {
  double t = 0;
  Eigen::Vector3d p_WB = Eigen::Vector3d::Zero();
  Eigen::Vector3d rpy = Eigen::Vector3d::Zero();  // roll, pitch, yaw [rad]
  Eigen::Vector3d v_WB = Eigen::Vector3d::Zero();
  // The trunk position and velocity the estimator and the controller got (the filter's
  // estimate in kKalman mode, truth plus noise in kTruthNoise) [m], [m/s].
  Eigen::Vector3d p_WB_est = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_WB_est = Eigen::Vector3d::Zero();
  double ground_z = 0;  // terrain height under the trunk [m]
  bool sensor_fault = false;  // the estimator's input sample was corrupted (fault injection)
  estimator::UpdateStatus estimator_status = estimator::UpdateStatus::kOk;
  std::array<LegSample, kNumLegs> legs{};
};

// What an external controller FMU got and gave at one tick (SimulationResult::controller_trace).
struct ControllerSample {
  control::JointVector q = control::JointVector::Zero();    // measured angles it got [rad]
  control::JointVector qd = control::JointVector::Zero();   // measured rates it got [rad/s]
  control::JointVector tau = control::JointVector::Zero();  // its tau_joint [N m]
};

// RMS |f_hat - f_true| per observer kind (index: estimator::ObserverKind) [N]; NaN when no
// sample. `swing`: scheduled and true swing; it includes the observers' common first-order lag
// after lift-off (the stance force decays with time constant 1/lambda = 10.6 ms at 15 Hz),
// which is the same for every observer. `swing_settled`: swing samples at least 5/lambda
// after the foot's last true contact, where the filtered true force is below 1 % of the
// stance force: what is left there are the observers' own (fictitious) disturbances, the
// quantity the paper compares (Fig. 3).
struct ForceErrors {
  std::array<double, estimator::kNumObserverKinds> swing{}, swing_settled{}, stance{};
};

// RMS over the samples after settle of the trunk state the estimator and the controller got
// minus the truth, per World axis and as the norm (sqrt of the mean squared error norm); NaN
// when no finite sample. Samples whose trunk state a fault made non-finite are skipped.
struct TrunkStateErrors {
  Eigen::Vector3d position_rms = Eigen::Vector3d::Zero();  // [m]
  Eigen::Vector3d velocity_rms = Eigen::Vector3d::Zero();  // [m/s]
  double position_rms_norm = 0;                            // [m]
  double velocity_rms_norm = 0;                            // [m/s]
  double position_max_norm = 0;                            // max |error| [m]
  int samples = 0;
};

struct LocomotionMetrics {
  bool fell = false;
  std::string fall_reason;      // when fell: the limit crossed, with the values ("" otherwise)
  double t_end = 0;             // last sample simulated [s]
  double max_height_dev = 0;    // |(z - ground) - (z0 - ground0)| after settle [m]
  double max_roll_deg = 0, max_pitch_deg = 0;
  double mean_vx = 0;           // trunk x velocity averaged after settle [m/s]
  int touchdown_bounces = 0;    // true lift-offs within bounce_gap of a true touchdown, all
                                // legs after settle (= detection.bounces, metrics.hpp)
  double peak_normal_force = 0; // after settle [N]
  // Controller health and timing after settle (the control tests' closed-loop checks):
  int qp_fallbacks = 0;         // ticks the balance QP fell back (control/balance.hpp)
  int max_clipped_joints = 0;   // most joints at their effort limit on one tick
  int collisions = 0;           // event mode: collision reflexes started (whole run)
  int scheduled_liftoffs = 0;   // s_phi 1 -> 0 edges, all legs
  double max_liftoff_force = 0; // largest true normal force on a foot at the tick its
                                // scheduled stance ends (stance unloading) [N]
};

enum class RunOutcome : int {
  kCompleted = 0,          // ran to its duration, or fell (a regular end)
  kIntegrationFailed = 1,  // CVODE gave up (model::IntegrationError)
  kTorqueRefused = 2,      // the plant refused the joint torques (e.g. NaN)
  kInterrupted = 3,        // the stop flag was raised (SIGINT / SIGTERM)
  kError = 4,              // the run threw before or while running (e.g. an FMU that does not
                           // load): nothing it computed is reported
};
// The estimator FMU footfall built for FMI version 2 or 3: <prefix>/share/footfall/fmu/ when
// installed, else the build tree's (model/data_paths.hpp).
std::string default_fmu_path(int fmi_version);
// The plant FMU footfall built for FMI version 2 or 3 (installed or the build tree's).
std::string default_plant_fmu_path(int fmi_version);
// The plant FMU a config runs: its plant_fmu_path, else the default of its backend's version
// ("" for the in-process plant).
std::string plant_fmu_file(const SimulationConfig& config);

// "completed", "integration_failed", "torque_refused", "interrupted", "error".
std::string_view run_outcome_name(RunOutcome outcome);

// {"plant": {name: value, ...}, "controller": {...} | null, "estimator": {...} | null,
// "state_estimator": {...} | null}, names and values as in a scenario file
// (model/plant_parameters.hpp's, control/parameters.hpp's and estimator/parameters.hpp's
// tables; a vector row is an array). null: that unit is an external FMU (or, for the Kalman
// filter, did not run).
std::string parameters_json(const model::PlantParams& plant,
                            const control::ControllerParams* controller,
                            const estimator::EstimatorParams* estimator,
                            const estimator::StateEstimatorParams* state_estimator);

struct SimulationResult {
  std::string name;
  std::string robot_json;  // the robot, its leg map and derived values (robot_defaults.hpp)
  // The parameters footfall's estimator and Kalman filter ran with, by their table names
  // (parameters_json); null for a part the run did not have (an external FMU, truth_noise).
  std::string parameters_json;
  // How the run ended. complete == (outcome == kCompleted). When not complete, the trace and
  // the metrics cover [0, stop_time] only.
  bool complete = true;
  RunOutcome outcome = RunOutcome::kCompleted;
  double stop_time = 0;  // last sample simulated (the trace's last) [s]
  double failure_time = std::numeric_limits<double>::quiet_NaN();  // where CVODE gave up [s]
  std::string stop_reason;  // "" when complete
  long sensor_faulted_samples = 0;  // samples whose estimator input was corrupted
  long estimator_resyncs = 0;       // gaps the estimator bridged (re-anchored its observer)
  std::vector<Sample> trace;                      // when record_trace
  // When record_estimator_inputs: per sample k (time k dt), the estimator's input and the
  // true contact per leg.
  std::vector<fmu::SensorSample> estimator_inputs;
  std::vector<std::array<bool, kNumLegs>> true_contact;
  std::array<DetectionMetrics, kNumLegs> detection_per_leg{};
  DetectionMetrics detection;                     // all legs
  ForceErrors force;
  TrunkStateErrors trunk_state;
  LocomotionMetrics locomotion;
  int estimator_rejected = 0;                     // samples the estimator refused
  // Which estimator outputs are real (all for footfall's estimators; an external FMU's those
  // it has): the trace writes the others as NaN. The detection metrics need s_hat only.
  fmu::EstimatorOutputsAvailable estimator_outputs;
  // Which controller ran (the JSON's "controller", the trace trailer's controller=) and, for an
  // external FMU, its path, the samples it was not sent (non-finite inputs) and, when
  // record_trace, per trace sample what it got and gave (the trace's q/qd/tau columns).
  ControllerBackend controller = ControllerBackend::kInProcess;
  std::string controller_fmu;
  long controller_rejected = 0;
  std::vector<ControllerSample> controller_trace;
  // Which plant ran (the JSON's "plant", the trace trailer's plant=) and, for an FMU, its path.
  PlantBackend plant = PlantBackend::kInProcess;
  std::string plant_fmu;
  model::IntegratorStats integrator;
  // The state components that limited CVODE's steps, by name, most samples first
  // (model::named_step_limits; the BDF orders are in `integrator`); empty for a plant FMU.
  std::vector<std::pair<std::string, long>> step_limits;
  double wall_s = 0;
};

// Bounds of one run, checked by validate() before anything is allocated: at most
// kMaxRunSamples samples (round(duration / dt) + 1, counted in 64 bits), and with
// record_trace at most kMaxTraceBytes of trace (samples x sizeof(Sample)).
inline constexpr long long kMaxRunSamples = 1'000'000'000;
inline constexpr long long kMaxTraceBytes = 4LL << 30;  // 4 GiB
// round(duration / dt) + 1 in 64 bits; throws std::invalid_argument (naming both and the
// bound) when not finite or above kMaxRunSamples.
long long run_sample_count(double duration, double dt);

// The estimator's robot: the plant's with cfg.mismatch and the rotor model applied, extra joints
// (an arm) included (their encoders and hold torques are in every SensorSample).
model::RobotDescription estimator_description(const SimulationConfig& cfg,
                                              const model::RobotDescription& robot);
// The controller's robot: the plant's with its extra joints locked at their nominal pose
// (cfg.extra_joints; model::lock_extra_joints), for the derived balance parameters and the
// trunk-state filter's leg kinematics.
model::RobotDescription controller_description(const SimulationConfig& cfg,
                                               const model::RobotDescription& robot);
// The estimator's model and the in-process estimator exactly as run_simulation builds them
// from the plant's robot (cfg.mismatch, cfg.estimator_rotors; cfg.estimator starting in
// stance), for replays of recorded estimator inputs (tune, --fmu-inputs).
fmu::InProcessEstimator loop_estimator(const SimulationConfig& cfg,
                                       const model::RobotDescription& robot);

// Runs the master loop. `stop` (may be null): checked before every sample; when it reads
// non-zero the run stops there (outcome kInterrupted; the value is reported as the signal
// number, e.g. 2 for SIGINT). Async-signal-safe to raise: a lock-free atomic store.
// `samples_done` (may be null): set to the number of samples simulated so far, for a progress
// display polling it from another thread (it changes nothing else).
// Throws std::invalid_argument on a bad config; runtime faults end the run instead (above).
SimulationResult run_simulation(const SimulationConfig& config,
                                const std::atomic<int>* stop = nullptr,
                                std::atomic<long long>* samples_done = nullptr);

// The same run, advanced in steps, saved and restored: run_simulation(cfg) is
// Simulation(cfg).advance_to(last) then finish(). The constructor builds the units and the
// wiring (and throws what run_simulation throws for a bad config); advance_to(k) computes the
// samples up to k (master.hpp: a later call goes on from there, with the same calls as one run);
// finish() returns the result of the samples computed (the metrics over them, as
// run_simulation's after its end) and ends the run.
//
// Save / restore (Options::savable; like MuJoCo's mj_getState / mj_setState): save() between
// advance_to calls holds every unit's state (scenarios/unit.hpp; the plant's as its CVODE
// history, model/plant.hpp PlantSnapshot) and the result so far. restore(s) into this
// simulation, or another built from the same config with savable on, makes it go on bit for
// bit as it went on after the save: the same trace and result for the same later calls
// (tests/scenarios/simulation_state_test.cpp). Every built-in unit saves, footfall's plant and
// estimator FMUs too, and a third-party FMU in the estimator or controller slot when its
// modelDescription.xml declares canGetAndSetFMUState and canSerializeFMUState (else
// std::logic_error naming the unit, the FMU and the missing flag).
struct SimulationOptions {
  // Keep what Simulation::save() needs: the plant's history ((num_joints + 2) doubles per
  // sample).
  bool savable = false;
};

class Simulation {
 public:
  using Options = SimulationOptions;
  struct State;  // opaque

  explicit Simulation(const SimulationConfig& config, Options options = {},
                      const std::atomic<int>* stop = nullptr,
                      std::atomic<long long>* samples_done = nullptr);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  long long last_sample() const;  // the run's last sample index n (samples 0 .. n)
  long long next_sample() const;  // the next sample advance_to computes
  // Computes the samples up to min(k, last_sample()); false when the run has ended (its last
  // sample, a fall, a stop: SimulationResult::outcome). std::logic_error after finish().
  bool advance_to(long long k);
  bool ended() const;
  SimulationResult finish();

  // std::logic_error without Options::savable, after the run ended, or from a unit that
  // cannot save; std::invalid_argument for a state of another simulation's layout.
  std::shared_ptr<const State> save();
  void restore(const State& state);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Throws std::runtime_error("run 'NAME' stopped at t = ... s: REASON") unless complete.
void require_complete(const SimulationResult& result);

// CSV trace with a header and units, written atomically (whole or not at all), ending with
// one trailer line that says whether the run is complete (see scenarios/README.md):
//   # footfall-trace: complete=1 samples=6001 t_end=6 outcome=completed
// (the plant FMU adds ` plant=fmi2` / ` plant=fmi3` after the outcome;
// an external controller FMU adds ` controller=external_fmu` after the outcome, and the
// columns <joint>_q[rad], <joint>_qd[rad/s], <joint>_tau[N m] per joint FR_abad ... RL_knee
// after the others: what the FMU got and the torques it gave for the next sample)
//   # footfall-trace: complete=0 samples=533 t_end=0.532 outcome=integration_failed
//     failure_t=0.53251 reason="..."            (one line)
// plus ` key=KEY` before the reason when `key` is given (the suite's resume key).
// Throws std::runtime_error naming the path.
void write_trace_csv(const SimulationResult& result, const std::string& path,
                     const std::string& key = "");
// The trailer line (without the newline) write_trace_csv ends the file with.
std::string trace_trailer(const SimulationResult& result, const std::string& key = "");

}  // namespace footfall::scenarios
