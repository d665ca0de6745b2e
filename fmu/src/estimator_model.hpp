// The estimator FMU's model: the hooks Slave<EstimatorModel> (slave.hpp) calls, around the
// in-process pipeline SensorSample -> RigidBodyTerms -> Estimator (sensor_estimator.hpp).
//
// Time / sample convention (the estimator's part of slave.hpp's; also in the FMU's
// documentation):
//   * Inputs set at the communication point t are the sample u(t) (q, u at t; tau = the
//     torque that acted over (t - h, t]). The outputs at t are the estimate for that sample
//     (direct feedthrough, declared in ModelStructure): the first output read after inputs
//     were set computes it (Estimator::update at the sample time startTime + k *
//     sample_period), later reads return it. Inputs set again at the same t redo the
//     computation from the state before it (an Estimator::Checkpoint, so the result is
//     bit-identical to computing it once).
//   * doStep(t, h) commits the sample at t (computing it if no output was read) and advances
//     to t + h. Outputs read at t + h before new inputs are set are computed from the held
//     inputs; setting the inputs at t + h replaces that computation.
//   * The sample set during initialization is the sample at startTime; exitInitializationMode
//     computes it, and it stays open (replaceable) until the first doStep.
//   * The fixed step is the parameter sample_period (the slave's step_size).
//   * A sample the estimator refuses (a quaternion of norm outside [0.5, 2], e.g. all zeros)
//     makes doStep return Warning with a message: time advances, the outputs keep their last
//     values, estimator_status says why (as the in-process Estimator does).
//   * Parameters (the URDF file name relative to resources/, the estimator's and the Kalman
//     filter's) are read by configure, at exitInitializationMode or at an output read in
//     initialization mode after a parameter changed; a bad one is an Error naming it.
// State blob (after the slave's header and value storage; format 3): {has pipeline (u8); if
// so: n (u64), the estimator's n doubles, m (u64), the trunk-state filter's m doubles (its
// state and the four leg trusts; 0 without the filter)}.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "footfall/fmu/sensor_estimator.hpp"
#include "footfall/model/robot_description.hpp"
#include "footfall/fmu/variables.hpp"
#include "slave.hpp"

namespace footfall::fmu {

class EstimatorModel {
 public:
  static constexpr const auto& kRows = kVariables;
  using Values = EstimatorValues;
  static constexpr bool kDirectFeedthrough = true;
  static constexpr std::string_view kNoun = "estimator";
  static constexpr std::string_view kStepSource = "its parameter sample_period";
  // 3: the trunk-state filter's state (and f_B, p_hat_WB, v_hat_WB, the filter parameters in
  // the value storage) were added.
  static constexpr std::uint32_t kStateFormat = 3;

  static std::string instantiation_token() { return fmu::instantiation_token(); }
  static double step_size(const Values& v) { return v.f64[slot(Var::kSamplePeriod)]; }

  explicit EstimatorModel(const std::string& resource_dir);
  ~EstimatorModel();
  EstimatorModel(const EstimatorModel&) = delete;
  EstimatorModel& operator=(const EstimatorModel&) = delete;

  void configure(const Values& v);  // a fresh pipeline; throws std::invalid_argument
  bool configured() const { return pipeline_ != nullptr; }
  void unconfigure() { pipeline_.reset(); }
  // The estimate for the sample at t from the inputs (kOk, or kWarning: refused sample).
  Status compute(double t, Values& v);
  void uncompute();  // back to the checkpoint taken by the last compute
  Status enter_step_mode(const SlaveBase& log, std::string_view fn, Status computed) const;
  // Commits the sample computed at t: logs the refusal or the FSM transitions.
  Status step(const SlaveBase& log, std::string_view fn, double t, double h, Values& v) const;
  void save(std::vector<std::uint8_t>& blob) const;
  void check_state(const Values& v, std::span<const std::uint8_t> blob) const;
  void restore(const Values& v, std::span<const std::uint8_t> blob);

 private:
  struct Blob {
    bool has_pipeline = false;
    std::vector<double> est;
    std::vector<double> kalman;  // the trunk-state filter's (empty without it)
  };
  static Blob parse_blob(std::span<const std::uint8_t> blob);  // throws
  std::unique_ptr<InProcessEstimator> build(const Values& v);  // throws on bad parameters
  void log_transitions(const SlaveBase& log, int count) const;

  std::string resource_dir_;
  // The robot loaded from urdf_loaded_ with legs_loaded_ (robot.legs and
  // robot.default_foot_radius; kept across reset and parameter changes).
  std::optional<model::RobotDescription> robot_;
  std::string urdf_loaded_;
  model::LegMapConfig legs_loaded_;
  std::unique_ptr<InProcessEstimator> pipeline_;
  InProcessEstimator::Checkpoint checkpoint_;  // the state before the last compute
  SensorSample sample_;                        // the inputs of the last compute (reused)
  double computed_t_ = 0.0;                    // the sample time of the last compute
  Status computed_status_ = Status::kOk;
};

// The parameters of a value storage (throw std::invalid_argument naming a bad parameter).
estimator::EstimatorParams params_from(const EstimatorValues& v);
model::RotorModel rotor_model_from(const EstimatorValues& v);
// The Kalman filter's parameters when trunk_state_source = 1 (dt = sample_period, gravity =
// gravity), nullopt for 0.
std::optional<estimator::StateEstimatorParams> kalman_from(const EstimatorValues& v);

}  // namespace footfall::fmu
