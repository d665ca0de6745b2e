// The controller slot: how footfall's master loop runs ANY FMI 2.0 / FMI 3.0 co-simulation
// controller FMU in place of its own locomotion controller, connected by variable name, and
// SlotController, which drives such an FMU through footfall's importer. footfall's gait
// scheduler keeps running (it feeds the estimator s_phi and phi, and the FMU the same), so does
// the estimator; the FMU replaces only the torque computation.
//
// Ports the master OFFERS (the FMU's inputs may be any subset; legs FR, FL, RR, RL, joints
// leg-major abad, hip, knee as in footfall/model/legs.hpp):
//   q_joint, qd_joint     Float64[12]  measured joint angle [rad] / rate [rad/s] (what
//                                      footfall's controller gets: the last good sample while
//                                      a sensor fault corrupts the estimator's input)
//   quat_WB               Float64[4]   R_WB as (w, x, y, z) (IMU attitude)
//   w_B                   Float64[3]   trunk angular rate, trunk axes [rad/s] (gyro)
//   p_WB, v_WB            Float64[3]   trunk position [m] / velocity [m/s], World: the loop's
//                                      trunk state estimate, as footfall's controller gets it
//   s_hat                 Boolean[4]   the estimator's contact estimate of this tick
//   mode                  Int32[4]     the estimator's event-FSM mode of this tick
//                                      (estimator::LegMode values; kStance for an estimator
//                                      without the output)
//   phi                   Float64[4]   scheduled subphase per leg in [0, 1]
//   s_phi                 Boolean[4]   scheduled contact per leg
//   v_forward, v_lateral  Float64      the scenario's command: body-yaw frame x / y [m/s],
//   yaw_rate, body_height Float64      [rad/s], trunk origin above the foot points [m]
// Ports the master READS:
//   tau_joint             Float64[12]  REQUIRED: joint torques [N m] held over the next sample
//                                      (t, t + h], as footfall's controller output at tick t
// Other FMU outputs are ignored. Ports, connection rules and parameters as every slot's
// (footfall/fmu/slot.hpp): a port is one variable in FMI 3 and scalars "<port>[i]" in FMI 2;
// each FMU input must be an offered port of the same type and size, tau_joint must exist with
// 12 elements of type Float64; parameters are set by name. Every refusal is an FmuError naming
// the FMU variable.
//
// Time (as the estimator slot, footfall/fmu/slot_estimator.hpp, and FmuEstimator): the first
// update(t0) enters initialization mode with startTime t0, sets the inputs, exits it and reads
// tau_joint; update k (k >= 1) must come at t0 + k h (within 1e-6 steps) and calls
// doStep(t0 + (k - 1) h, h) (committing sample k - 1), sets the inputs of sample k and reads
// its tau_joint (direct feedthrough: the torque of sample k at tick k, applied over
// (t_k, t_k+1]). The loop calls it after the estimator, so s_hat and mode are this tick's.
//
// NaN: a sample whose Float64 values for the FMU hold a non-finite number is not sent (the FMU
// keeps the previous sample's inputs, is stepped as usual and its tau_joint is read); it counts
// in rejected(). A non-finite tau_joint is returned as it is: the master loop hands it to the
// plant, which refuses it, and the run stops (RunOutcome::kTorqueRefused), as for a non-finite
// torque of footfall's own controller.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "footfall/fmu/importer.hpp"
#include "footfall/fmu/sample_clock.hpp"
#include "footfall/fmu/slot.hpp"

namespace footfall::fmu {

// The controller slot's tables (name "controller") and its output indices.
const SlotSpec& controller_slot();
std::span<const SlotPort> controller_slot_inputs();
std::span<const SlotPort> controller_slot_outputs();
enum class ControllerSlotOutput : int { kTauJoint, kCount };
// The flat Float64 sample: q_joint 0..11, qd_joint 12..23, quat_WB 24..27, w_B 28..30,
// p_WB 31..33, v_WB 34..36, phi 37..40, v_forward 41, v_lateral 42, yaw_rate 43,
// body_height 44.
inline constexpr int kControllerSlotFloat64Inputs = 45;

// One tick's offered signals (the ports above, in plain types: fmu/ does not depend on the
// controller's library).
struct ControllerSlotSample {
  Eigen::Matrix<double, 12, 1> q_joint = Eigen::Matrix<double, 12, 1>::Zero();
  Eigen::Matrix<double, 12, 1> qd_joint = Eigen::Matrix<double, 12, 1>::Zero();
  Eigen::Vector4d quat_WB = Eigen::Vector4d(1, 0, 0, 0);
  Eigen::Vector3d w_B = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_WB = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_WB = Eigen::Vector3d::Zero();
  std::array<bool, 4> s_hat{true, true, true, true};
  std::array<std::int32_t, 4> mode{};
  std::array<double, 4> phi{};
  std::array<bool, 4> s_phi{true, true, true, true};
  double v_forward = 0.0, v_lateral = 0.0, yaw_rate = 0.0, body_height = 0.0;
};

class SlotController {
 public:
  using Torques = Eigen::Matrix<double, 12, 1>;
  // Loads the FMU, connects it (connect_slot with controller_slot()) and sets the given
  // parameters; step_size_s is the master's sample period (the FMU's communication step).
  SlotController(const std::string& fmu_path, double step_size_s,
                 const std::vector<SlotParameter>& parameters = {}, LogHandler log = {},
                 const SlotPortMap& ports = {});
  SlotController(std::shared_ptr<const Fmu> fmu, double step_size_s,
                 const std::vector<SlotParameter>& parameters = {}, LogHandler log = {},
                 const std::string& instance_name = "controller", const SlotPortMap& ports = {});
  ~SlotController();
  SlotController(const SlotController&) = delete;
  SlotController& operator=(const SlotController&) = delete;

  // The torques of the sample at t_s (see Time above).
  const Torques& update(double t_s, const ControllerSlotSample& sample);
  const Torques& tau() const { return tau_; }
  long rejected() const { return rejected_; }  // samples not sent (non-finite)

  // The FMU's state (SlotInstance::saved_state: std::logic_error for an FMU that does not
  // declare it) and this slot's clock, torques and count, and their restore.
  struct Snapshot {
    std::vector<std::uint8_t> fmu_state;
    SampleClock clock;
    Torques tau = Torques::Zero();
    long rejected = 0;
  };
  Snapshot save();
  void restore(const Snapshot& snapshot);

  const SlotConnection& connection() const { return slot_->connection(); }
  FmuInstance& instance() { return slot_->instance(); }

 private:
  bool send_inputs(const ControllerSlotSample& sample);  // false: not sent (non-finite)

  std::unique_ptr<SlotInstance> slot_;
  SampleClock clock_;
  Torques tau_ = Torques::Zero();
  long rejected_ = 0;
};

}  // namespace footfall::fmu
