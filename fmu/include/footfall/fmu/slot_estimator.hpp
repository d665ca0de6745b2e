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
// A port is one variable in FMI 3 (an array of that many elements, a scalar for size 1) and
// scalars "<port>[i]" ("f_hat_W[leg,axis]", 0-based, row-major) in FMI 2, as footfall's FMU
// names them; a scalar "<port>[i]" is accepted in either version.
//
// Connection (connect_slot), every refusal an FmuError naming the FMU variable:
//  - each FMU variable of causality "input" must be an offered port (or one element of it) of
//    the same type and size;
//  - each REQUIRED output must exist with an accepted type and size, each present optional
//    output too (an FMI 2 port must have all its elements);
//  - parameters keep their start values unless set by name (SlotParameter): each name must be
//    a scalar FMU parameter (causality "parameter", not constant) of type Float64 / Real,
//    Int32 / Integer (an integral number in range), Boolean or String, and the value's kind
//    must be that type's.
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

namespace footfall::fmu {

enum class SlotType : std::uint8_t { kFloat64, kInt32, kBoolean };
std::string_view slot_type_name(SlotType t);

struct SlotPort {
  std::string_view name;
  SlotType type;
  int rows;  // elements (a matrix: rows x cols)
  int cols;  // 0: a vector (or a scalar when rows == 1)
  bool required;
  bool int32_ok;  // an output that may also be Int32 (nonzero = true)
  std::string_view meaning;
  constexpr int elements() const { return cols == 0 ? rows : rows * cols; }
};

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

// A parameter value given by name (a scenario's estimator.parameters).
struct SlotParameter {
  enum class Kind : std::uint8_t { kNumber, kBoolean, kString };
  std::string name;
  Kind kind = Kind::kNumber;
  double number = 0.0;
  bool boolean = false;
  std::string text;
};

// The FMU's parameter `name`, if a scenario may set it; otherwise throws FmuError naming it
// (no such variable, listing the FMU's parameters; not a parameter; an array; a type the slot
// does not set).
const ModelVariable& slot_parameter(const ModelDescription& md, std::string_view name);
// The kind of value the parameter takes (Float64/Real, Int32/Integer: kNumber).
SlotParameter::Kind slot_parameter_kind(const ModelVariable& v);

// The checked name mapping of one FMU onto the slot.
struct SlotConnection {
  // Value references and, per value, the index into the flat Float64 sample (the offered
  // Float64 ports in slot_inputs() order: q_joint 0..11, qd_joint 12.., ..., phi 52..55) or
  // into s_phi.
  std::vector<std::uint32_t> in_f64_vrs, in_bool_vrs;
  std::vector<int> in_f64_index, in_bool_index;
  struct Output {
    bool present = false;
    SlotType fmu_type = SlotType::kFloat64;
    std::vector<std::uint32_t> vrs;  // FMI 3: one array vr; FMI 2: one per element
  };
  std::vector<Output> outputs;  // slot_outputs() order
  std::vector<SlotParameter> parameters;
  bool takes(std::string_view input_port) const;  // the FMU has (part of) this input
};
// Throws FmuError naming the FMU variable (or parameter) on the first refusal.
SlotConnection connect_slot(const ModelDescription& md,
                            const std::vector<SlotParameter>& parameters = {});

inline constexpr int kSlotFloat64Inputs = 56;  // the flat Float64 sample

class SlotEstimator final : public SensorEstimator {
 public:
  // Loads the FMU, connects it (connect_slot) and sets the given parameters; step_size_s is
  // the master's sample period (the FMU's communication step).
  SlotEstimator(const std::string& fmu_path, double step_size_s,
                const std::vector<SlotParameter>& parameters = {}, LogHandler log = {});
  SlotEstimator(std::shared_ptr<const Fmu> fmu, double step_size_s,
                const std::vector<SlotParameter>& parameters = {}, LogHandler log = {},
                const std::string& instance_name = "estimator");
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

  const SlotConnection& connection() const { return connection_; }
  FmuInstance& instance() { return *instance_; }

 private:
  void set_parameters();
  bool send_inputs(const SensorSample& sample);  // false: not sent (non-finite)
  void read_outputs();

  std::shared_ptr<const Fmu> fmu_;
  std::unique_ptr<FmuInstance> instance_;
  SlotConnection connection_;
  EstimatorOutputsAvailable available_;
  SampleClock clock_;
  estimator::EstimatorOutput out_;
  TrunkState trunk_;
  std::vector<double> flat_, f64_values_, read_f64_;
  std::vector<std::int32_t> read_i32_;
  std::unique_ptr<bool[]> bool_values_, read_bool_;
};

}  // namespace footfall::fmu
