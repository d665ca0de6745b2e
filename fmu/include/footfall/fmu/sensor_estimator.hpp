// The estimator box at sensor level: what the FMU computes in one doStep, also available
// in-process, so a scenario can run "estimator: in-process" or "estimator: fmu" through one
// interface (SensorEstimator) and the tests can compare the two bit for bit.
//
// One tick: SensorSample -> [trunk-state filter: p_WB, v_WB from the IMU and the leg
// kinematics, optional] -> q (19 + n), u (18 + n), tau (12 + n) for n extra joints (an arm;
// n = 0 in the FMU) (assemble_state) -> DynamicsTerms
// (model::RigidBodyTerms, Eigen only) -> estimator::Estimator::update(t) -> EstimatorOutput
// [-> the filter's leg trust for the next tick]. The trunk state the contact estimator used
// (the inputs' p_WB, v_WB, or the filter's estimate) is trunk_state().
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <memory>
#include <span>
#include <vector>

#include "footfall/estimator/estimator.hpp"
#include "footfall/estimator/state_estimator.hpp"
#include "footfall/model/rigid_body_terms.hpp"
#include "footfall/model/robot_description.hpp"

namespace footfall::fmu {

using JointVector = Eigen::Matrix<double, 12, 1>;

// Sensor-level signals of one sample at time t_k (the FMU's inputs).
struct SensorSample {
  Eigen::Vector4d quat_WB{1.0, 0.0, 0.0, 0.0};  // R_WB as (w, x, y, z); normalized on use
  Eigen::Vector3d w_B = Eigen::Vector3d::Zero();   // trunk angular velocity, trunk axes [rad/s]
  Eigen::Vector3d p_WB = Eigen::Vector3d::Zero();  // trunk origin, World [m]
  Eigen::Vector3d v_WB = Eigen::Vector3d::Zero();  // trunk origin velocity, World [m/s]
  // Accelerometer: specific force R_WB^T (a_WB - g_W) in trunk axes [m/s^2]; used only by
  // the trunk-state filter (p_WB, v_WB are then ignored except for non-finite entries).
  Eigen::Vector3d f_B = Eigen::Vector3d::Zero();
  JointVector q_joint = JointVector::Zero();       // [rad], leg-major (legs.hpp)
  JointVector qd_joint = JointVector::Zero();      // [rad/s]
  JointVector tau_joint = JointVector::Zero();     // torque over (t_{k-1}, t_k] [N m]
  // Extra joints (an arm on the trunk: RobotDescription::extra_joints, in that order, after the
  // legs' 12 in q and u): angle [rad], rate [rad/s], torque over (t_{k-1}, t_k] [N m]. Empty
  // for a robot without; an in-process estimator whose robot has n of them needs n each.
  Eigen::VectorXd q_extra, qd_extra, tau_extra;
  std::array<bool, estimator::kNumLegs> s_phi{};    // scheduled contact
  std::array<double, estimator::kNumLegs> phi{};    // subphase in [0, 1]
};

// q = [quat (normalized, w x y z), p_WB, q_joint, q_extra], u = [R_WB w_B, v_WB, qd_joint,
// qd_extra], tau = [tau_joint, tau_extra]. q, u, tau must be sized 19 + n, 18 + n, 12 + n for
// n = q_extra.size() (no allocation; std::invalid_argument otherwise).
// Returns false (and leaves q, u, tau unspecified) if the quaternion norm is not in
// [0.5, 2] or not finite: such an attitude is not a measurement.
bool assemble_state(const SensorSample& s, Eigen::VectorXd& q, Eigen::VectorXd& u,
                    Eigen::VectorXd& tau);

// The trunk position and velocity the contact estimator used at the last sample, World
// [m], [m/s]: the sample's p_WB, v_WB, or the trunk-state filter's estimate.
struct TrunkState {
  Eigen::Vector3d p_WB = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_WB = Eigen::Vector3d::Zero();
};

class TrunkStateFilter;

// Which fields of estimator::EstimatorOutput an estimator really computes (s_hat and the
// counters always): footfall's own estimators all of them, an FMU in the estimator slot
// (slot_estimator.hpp) those it has outputs for. A field that is not available holds a
// placeholder (NaN for numbers) that traces write as NaN and metrics do not use.
struct EstimatorOutputsAvailable {
  bool p_contact = true;
  bool p_phase = true;
  bool p_height = true;
  bool p_force = true;
  bool f_hat_W = true;
  bool mode = true;
  bool force_valid = true;
  bool status = true;
};

// The per-tick role of the estimator as seen by a scenario.
class SensorEstimator {
 public:
  virtual ~SensorEstimator() = default;
  // Switches the trunk state to the internal Kalman filter (before the first update):
  // params.dt must equal the sample period; p_WB0 the odometry origin [m]. Throws
  // std::invalid_argument on bad parameters, std::logic_error after the first update.
  virtual void use_trunk_filter(const estimator::StateEstimatorParams& params,
                                const Eigen::Vector3d& p_WB0) = 0;
  virtual const TrunkState& trunk_state() const = 0;
  // One sample at t_s. Throws std::runtime_error if the implementation cannot run the sample
  // at all (e.g. an FMU call failed); refused samples (non-finite) are reported by
  // output().status as in estimator::Estimator.
  virtual const estimator::EstimatorOutput& update(double t_s, const SensorSample& sample) = 0;
  virtual const estimator::EstimatorOutput& output() const = 0;
  virtual EstimatorOutputsAvailable outputs_available() const { return {}; }

  // The estimator's state between samples, for the master's save / restore
  // (scenarios/unit.hpp): opaque; restore_state() of it into this estimator, or one built the
  // same way, makes it equal bit for bit to the saved one (its output() too). The default:
  // the estimator cannot save (std::logic_error); a state of another kind of estimator is
  // std::invalid_argument.
  class State {
   public:
    virtual ~State() = default;
  };
  virtual std::shared_ptr<const State> save_state();
  virtual void restore_state(const State& state);
};

// In-process: RigidBodyTerms + Estimator. Value type (a copy is a full snapshot). The robot may
// have extra joints (an arm): the dynamics terms then cover them (nu = 18 + n, legs first, as
// the plant's), params.nu must be 18 + n, and every sample must carry their n signals; the
// trunk-state filter, which needs only the legs' kinematics, sees them locked at their default
// pose (model::lock_extra_joints).
class InProcessEstimator final : public SensorEstimator {
 public:
  // rotors: how RigidBodyTerms treats the URDF's rotors (armature: the reflected-inertia
  // approximation; exact: spinning rotor bodies; see model/rigid_body_terms.hpp).
  InProcessEstimator(const model::RobotDescription& robot, const estimator::EstimatorParams& params,
                     double gravity = 9.81, model::RotorModel rotors = model::RotorModel::kArmature);
  ~InProcessEstimator() override;
  InProcessEstimator(const InProcessEstimator& other);
  InProcessEstimator& operator=(const InProcessEstimator& other);
  InProcessEstimator(InProcessEstimator&&) noexcept;
  InProcessEstimator& operator=(InProcessEstimator&&) noexcept;

  const estimator::EstimatorOutput& update(double t_s, const SensorSample& sample) override;
  const estimator::EstimatorOutput& output() const override { return estimator_.output(); }
  // The filter runs on the robot given to the constructor, with its gravity.
  void use_trunk_filter(const estimator::StateEstimatorParams& params,
                        const Eigen::Vector3d& p_WB0) override;
  const TrunkState& trunk_state() const override { return trunk_; }
  const TrunkStateFilter* trunk_filter() const { return filter_.get(); }
  // A copy of this estimator (it is a value type).
  std::shared_ptr<const State> save_state() override;
  void restore_state(const State& state) override;

  // The state before a sample, to redo it (the FMU's repeated inputs at one time): the
  // estimator's checkpoint plus a copy of the filter and the published trunk state.
  struct Checkpoint {
    estimator::Estimator::Checkpoint estimator;
    std::unique_ptr<TrunkStateFilter> filter;
    TrunkState trunk;
  };
  void save_checkpoint(Checkpoint& c) const;
  void rollback(const Checkpoint& c);
  // The filter's state (empty without the filter) and its restore (throws
  // std::invalid_argument on a snapshot that does not fit).
  std::vector<double> serialize_trunk_filter() const;
  void deserialize_trunk_filter(std::span<const double> state);

  estimator::Estimator& estimator() { return estimator_; }
  const estimator::Estimator& estimator() const { return estimator_; }
  const estimator::DynamicsTerms& dynamics() const { return dyn_; }

 private:
  model::RobotDescription robot_;  // for the filter (extra joints locked)
  double gravity_;
  model::RigidBodyTerms terms_;
  estimator::Estimator estimator_;
  int n_extra_ = 0;
  estimator::DynamicsTerms dyn_;
  Eigen::VectorXd q_, u_, tau_;
  std::unique_ptr<TrunkStateFilter> filter_;
  SensorSample filtered_;  // the sample with the filter's trunk state
  TrunkState trunk_;
  bool updated_ = false;
};

}  // namespace footfall::fmu
