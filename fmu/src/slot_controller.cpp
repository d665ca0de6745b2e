#include "footfall/fmu/slot_controller.hpp"

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

namespace footfall::fmu {
namespace {

// clang-format off
constexpr std::array<SlotPort, 14> kInputs = {{
  {"q_joint", SlotType::kFloat64, 12, 0, false, false, "measured joint angles [rad]"},
  {"qd_joint", SlotType::kFloat64, 12, 0, false, false, "measured joint rates [rad/s]"},
  {"quat_WB", SlotType::kFloat64, 4, 0, false, false, "trunk attitude R_WB (w, x, y, z)"},
  {"w_B", SlotType::kFloat64, 3, 0, false, false, "trunk angular rate, trunk axes [rad/s]"},
  {"p_WB", SlotType::kFloat64, 3, 0, false, false, "trunk position estimate, World [m]"},
  {"v_WB", SlotType::kFloat64, 3, 0, false, false, "trunk velocity estimate, World [m/s]"},
  {"s_hat", SlotType::kBoolean, 4, 0, false, false, "the estimator's contact estimate"},
  {"mode", SlotType::kInt32, 4, 0, false, false, "the estimator's event-FSM mode"},
  {"phi", SlotType::kFloat64, 4, 0, false, false, "scheduled subphase per leg"},
  {"s_phi", SlotType::kBoolean, 4, 0, false, false, "scheduled contact per leg"},
  {"v_forward", SlotType::kFloat64, 1, 0, false, false, "commanded forward speed [m/s]"},
  {"v_lateral", SlotType::kFloat64, 1, 0, false, false, "commanded lateral speed [m/s]"},
  {"yaw_rate", SlotType::kFloat64, 1, 0, false, false, "commanded yaw rate [rad/s]"},
  {"body_height", SlotType::kFloat64, 1, 0, false, false, "commanded trunk height [m]"},
}};
constexpr std::array<SlotPort, static_cast<int>(ControllerSlotOutput::kCount)> kOutputs = {{
  {"tau_joint", SlotType::kFloat64, 12, 0, true, false, "joint torques over (t, t + h] [N m]"},
}};
// clang-format on

const SlotSpec kSpec{"controller", kInputs, kOutputs,
                     "12 joints, leg-major FR, FL, RR, RL x abad, hip, knee"};

}  // namespace

const SlotSpec& controller_slot() { return kSpec; }
std::span<const SlotPort> controller_slot_inputs() { return kInputs; }
std::span<const SlotPort> controller_slot_outputs() { return kOutputs; }

SlotController::SlotController(const std::string& fmu_path, double step_size_s,
                               const std::vector<SlotParameter>& parameters, LogHandler log,
                               const SlotPortMap& ports)
    : SlotController(std::make_shared<const Fmu>(fmu_path), step_size_s, parameters,
                     std::move(log), "controller", ports) {}

SlotController::SlotController(std::shared_ptr<const Fmu> fmu, double step_size_s,
                               const std::vector<SlotParameter>& parameters, LogHandler log,
                               const std::string& instance_name, const SlotPortMap& ports) {
  if (!(step_size_s > 0.0) || !std::isfinite(step_size_s))
    throw FmuError("SlotController: the step size must be > 0 s, got " +
                   std::to_string(step_size_s));
  clock_.dt = step_size_s;
  slot_ = std::make_unique<SlotInstance>(std::move(fmu), kSpec, parameters, std::move(log),
                                         instance_name, ports);
}

SlotController::~SlotController() = default;

bool SlotController::send_inputs(const ControllerSlotSample& s) {
  double* d = slot_->f64_sample().data();
  const auto put = [&d](const auto& v) {
    for (Eigen::Index i = 0; i < v.size(); ++i) *d++ = v[i];
  };
  put(s.q_joint);
  put(s.qd_joint);
  put(s.quat_WB);
  put(s.w_B);
  put(s.p_WB);
  put(s.v_WB);
  for (const double x : s.phi) *d++ = x;
  *d++ = s.v_forward;
  *d++ = s.v_lateral;
  *d++ = s.yaw_rate;
  *d++ = s.body_height;
  // The puts above follow the port table's Float64 order (slot_controller.hpp): all of it.
  if (d != slot_->f64_sample().data() + slot_->f64_sample().size())
    throw std::logic_error("SlotController: the Float64 sample does not fill the port table");
  std::vector<char>& b = slot_->bool_sample();  // s_hat 0..3, s_phi 4..7
  for (std::size_t leg = 0; leg < 4; ++leg) {
    b[leg] = s.s_hat[leg] ? 1 : 0;
    b[4 + leg] = s.s_phi[leg] ? 1 : 0;
  }
  std::vector<std::int32_t>& m = slot_->i32_sample();
  for (std::size_t leg = 0; leg < 4; ++leg) m[leg] = s.mode[leg];
  return slot_->send();
}

const SlotController::Torques& SlotController::update(double t_s,
                                                      const ControllerSlotSample& sample) {
  const bool sent =
      clock_.advance(slot_->instance(), t_s, "SlotController", [&] { return send_inputs(sample); });
  if (!sent) ++rejected_;
  constexpr auto kTau = static_cast<std::size_t>(ControllerSlotOutput::kTauJoint);
  slot_->read(kTau);
  for (int j = 0; j < 12; ++j) tau_[j] = slot_->f64(static_cast<std::size_t>(j));
  return tau_;
}

SlotController::Snapshot SlotController::save() {
  Snapshot s;
  s.fmu_state = slot_->saved_state("the controller slot");
  s.clock = clock_;
  s.tau = tau_;
  s.rejected = rejected_;
  return s;
}

void SlotController::restore(const Snapshot& s) {
  slot_->restore_saved_state(s.fmu_state);
  clock_ = s.clock;
  tau_ = s.tau;
  rejected_ = s.rejected;
}

}  // namespace footfall::fmu
