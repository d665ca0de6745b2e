// The estimator slot: how footfall's master loop runs ANY FMI 2.0 / FMI 3.0 co-simulation
// contact-estimator FMU in place of its own estimator, connected by variable name, and
// SlotEstimator, the SensorEstimator that drives such an FMU through footfall's importer.
//
// Ports the master OFFERS (the FMU's inputs may be any subset; names, types and sizes are
// those of footfall's own estimator FMU, fmu/include/footfall/fmu/variables.hpp, so that FMU
// fits the slot too; legs FR, FL, RR, RL, joints leg-major as in footfall/model/legs.hpp):
//   q_joint, qd_joint, tau_joint  Float64[12]  joint angle [rad], rate [rad/s], torque held
//                                              over the previous step (t - h, t] [N m]
//   quat_WB                       Float64[4]   R_WB as (w, x, y, z) (IMU attitude)
//   w_B                           Float64[3]   trunk angular rate, trunk axes [rad/s]
//   p_WB, v_WB                    Float64[3]   trunk position [m] / velocity [m/s], World (the
//                                              loop's trunk state: its Kalman filter or truth
//                                              plus noise, as for footfall's estimator)
//   f_B                           Float64[3]   accelerometer specific force, trunk axes [m/s^2]
//   phi                           Float64[4]   scheduled subphase per leg in [0, 1]
//   s_phi                         Boolean[4]   scheduled contact per leg
// Ports the master READS (FMU outputs; other outputs of the FMU are ignored):
//   s_hat            Boolean[4] (or Int32[4], nonzero = contact)  REQUIRED: contact estimate
//   p_contact, p_phase, p_height, p_force  Float64[4]   optional probabilities
//   f_hat_W          Float64[4x3] (FMI 3: dims {4, 3} or {12})  optional foot force, World [N]
//   mode             Int32[4]    optional event-FSM mode (estimator::LegMode values); the
//                                event-based controller needs it
//   force_valid      Boolean[4]  optional
//   estimator_status Int32       optional (estimator::UpdateStatus values; absent: 0 = ok)
// Ports, connection rules and parameters as every slot's (footfall/fmu/slot.hpp): a port is
// one variable in FMI 3 and scalars "<port>[i]" ("f_hat_W[leg,axis]") in FMI 2; each FMU
// input must be an offered port of the same type and size, each required output must exist,
// parameters are set by name; every refusal is an FmuError naming the FMU variable.
//
// Time (as FmuEstimator): the first update(t0) enters initialization mode with startTime t0,
// sets the inputs, exits it and reads the outputs; update k (k >= 1) must come at
// t0 + k * step_size (within 1e-6 steps) and calls doStep(t0 + (k - 1) h, h) (committing
// sample k - 1), sets the inputs of sample k and reads its outputs (direct feedthrough: the
// estimate of sample k at tick k).
//
// Each tick: every offered port the FMU takes is set (one call per type), every present
// output is read (one call per port). Absent optional outputs read as NaN (probabilities,
// f_hat_W, sigma_min_J, tau_d) or their defaults (mode kStance, flags false);
// outputs_available() says which are real, so traces and metrics can say "not available"
// instead of using them.
//
// NaN: a sample whose Float64 values for the FMU hold a non-finite number is not sent (the
// FMU keeps the previous sample's inputs, it is stepped as usual and its outputs are read);
// output().status is then kRejectedNonFinite and it counts as rejected.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "footfall/fmu/importer.hpp"
#include "footfall/fmu/sample_clock.hpp"
#include "footfall/fmu/sensor_estimator.hpp"
#include "footfall/fmu/slot.hpp"

namespace footfall::fmu {

// The offered inputs and the read outputs, in the order above.
std::span<const SlotPort> slot_inputs();
std::span<const SlotPort> slot_outputs();
// Index of the output port in slot_outputs().
enum class SlotOutput : int {
  kSHat,
  kPContact,
  kPPhase,
  kPHeight,
  kPForce,
  kFHatW,
  kMode,
  kForceValid,
  kStatus,
  kCount
};

// The estimator slot's tables (name "estimator").
const SlotSpec& estimator_slot();
// connect_slot(md, estimator_slot(), parameters).
SlotConnection connect_slot(const ModelDescription& md,
                            const std::vector<SlotParameter>& parameters = {});

// The flat Float64 sample (SlotConnection::in_f64_index): q_joint 0..11, qd_joint 12..23,
// tau_joint 24..35, quat_WB 36..39, w_B 40..42, p_WB 43..45, v_WB 46..48, f_B 49..51,
// phi 52..55; the Boolean one: s_phi 0..3.
inline constexpr int kSlotFloat64Inputs = 56;

class SlotEstimator final : public SensorEstimator {
 public:
  // Loads the FMU, connects it (connect_slot) and sets the given parameters; step_size_s is
  // the master's sample period (the FMU's communication step).
  SlotEstimator(const std::string& fmu_path, double step_size_s,
                const std::vector<SlotParameter>& parameters = {}, LogHandler log = {},
                const SlotPortMap& ports = {});
  SlotEstimator(std::shared_ptr<const Fmu> fmu, double step_size_s,
                const std::vector<SlotParameter>& parameters = {}, LogHandler log = {},
                const std::string& instance_name = "estimator", const SlotPortMap& ports = {});
  ~SlotEstimator() override;
  SlotEstimator(const SlotEstimator&) = delete;
  SlotEstimator& operator=(const SlotEstimator&) = delete;

  const estimator::EstimatorOutput& update(double t_s, const SensorSample& sample) override;
  const estimator::EstimatorOutput& output() const override { return out_; }
  // Not available: the slot has no trunk-state port for the FMU's own filter (throws
  // std::logic_error); the loop's trunk state arrives as p_WB, v_WB.
  void use_trunk_filter(const estimator::StateEstimatorParams& params,
                        const Eigen::Vector3d& p_WB0) override;
  // The p_WB, v_WB offered with the last sample.
  const TrunkState& trunk_state() const override { return trunk_; }
  EstimatorOutputsAvailable outputs_available() const override { return available_; }
  // The FMU's state (FMI get + serialize: SlotInstance::saved_state, std::logic_error for an
  // FMU that does not declare it) and this slot's clock, output and trunk state.
  std::shared_ptr<const State> save_state() override;
  void restore_state(const State& state) override;

  const SlotConnection& connection() const { return slot_->connection(); }
  FmuInstance& instance() { return slot_->instance(); }

 private:
  bool send_inputs(const SensorSample& sample);  // false: not sent (non-finite)
  void read_outputs();

  std::unique_ptr<SlotInstance> slot_;
  EstimatorOutputsAvailable available_;
  SampleClock clock_;
  estimator::EstimatorOutput out_;
  TrunkState trunk_;
};

}  // namespace footfall::fmu
