#include "loop_units.hpp"

#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

namespace footfall::scenarios::detail {

namespace fm = footfall::model;
namespace fe = footfall::estimator;
namespace fc = footfall::control;

namespace {

const PortInfo kMeasured{"MeasuredSample"};
const PortInfo kFlag{"bool", 1};
const PortInfo kGait{"GaitState"};
const PortInfo kEstimate{"EstimatorOutput"};
const PortInfo kTerms{"DynamicsTerms*"};  // a pointer to the terms (they are not copied)
const PortInfo kRate{"Vector3d", 3, "rad/s"};

PortInfo arm_port(int n_arm) { return {"ArmEncoderSample", n_arm, "rad"}; }

void to_sensor_sample(const fm::MeasuredSample& m, fmu::SensorSample& out) {
  const Eigen::Quaterniond& q_WB = m.quat_WB;
  out.quat_WB << q_WB.w(), q_WB.x(), q_WB.y(), q_WB.z();
  out.w_B = m.w_B;
  out.f_B = m.f_B;  // used only by an estimator running its own trunk-state filter
  out.p_WB = m.p_WB;
  out.v_WB = m.v_WB;
  out.q_joint = m.q;
  out.qd_joint = m.qd;
  out.tau_joint = m.tau;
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
  for (int leg = 0; leg < fe::kNumLegs; ++leg) {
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

// An external controller's leg torques into tau's 12 entries, finite ones clipped to the
// URDF's effort limit of their role (abad, hip, knee), as footfall's controller clips its own;
// non-finite ones pass (the plant refuses them). Returns how many were clipped.
int clip_to_effort(const fmu::JointVector& tau_legs, const Eigen::Vector3d& effort_limit,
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

}  // namespace

const Wiring& loop_wiring() {
  static const Wiring kWiring = {
      {"plant.measured", "sensor_faults.measured"},
      {"sensor_faults.measured", "trunk_state.measured"},
      {"estimator.estimate", "trunk_state.estimate"},
      {"trunk_state.measured", "hold.measured"},
      {"sensor_faults.faulted", "hold.faulted"},
      {"trunk_state.measured", "estimator.measured"},
      {"scheduler.gait", "estimator.gait"},
      {"plant.arm", "estimator.arm"},
      {"plant.tau_held", "estimator.tau_held"},
      {"hold.measured", "dynamics.measured"},
      {"scheduler.gait", "dynamics.gait"},
      {"plant.arm", "dynamics.arm"},
      {"plant.tau_held", "dynamics.tau_held"},
      {"sensor_faults.faulted", "dynamics.faulted"},
      {"estimator.estimate", "dynamics.estimate"},
      {"dynamics.terms", "observers.terms"},
      {"sensor_faults.faulted", "observers.faulted"},
      {"hold.measured", "controller.measured"},
      {"dynamics.terms", "controller.terms"},
      {"dynamics.w_W", "controller.w_W"},
      {"estimator.estimate", "controller.estimate"},
      {"scheduler.gait", "controller.gait"},
      {"plant.arm", "arm_hold.arm"},
      {"controller.legs", "torques.legs"},
      {"arm_hold.tau", "torques.arm"},
      {"torques.tau", "torque_faults.tau"},
      {"torque_faults.tau", "plant.tau"},
      // The probe: ground truth, and what each unit gave.
      {"plant.truth", "probe.truth"},
      {"trunk_state.measured", "probe.measured"},
      {"hold.measured", "probe.held"},
      {"sensor_faults.faulted", "probe.faulted"},
      {"scheduler.gait", "probe.gait"},
      {"estimator.estimate", "probe.estimate"},
      {"estimator.sensed", "probe.sensed"},
      {"dynamics.terms", "probe.terms"},
      {"observers.bank", "probe.bank"},
      {"controller.output", "probe.controller"},
      {"controller.fmu_tau", "probe.fmu_tau"},
      {"controller.clipped", "probe.clipped"},
  };
  return kWiring;
}

// --- sensor faults

SensorFaultUnit::SensorFaultUnit(const fm::SensorFaultParams& faults, double h, long long samples)
    : Unit("sensor_faults", h),
      inject_(faults.any()),
      injector_(faults, h, static_cast<long>(samples)) {
  add_input("measured", &in_, kMeasured, /*feedthrough=*/true);
  add_output("measured", &measured_, kMeasured);
  add_output("faulted", &faulted_, kFlag);
}

TickResult SensorFaultUnit::output(long long k) {
  measured_ = *in_;
  // Never on sample 0.
  faulted_ = inject_ && k > 0 && injector_.apply(static_cast<long>(k), measured_);
  if (faulted_) ++faulted_samples_;
  return TickResult::kContinue;
}

std::unique_ptr<UnitState> SensorFaultUnit::save() {
  return copy_of(injector_, measured_, faulted_, faulted_samples_);
}
void SensorFaultUnit::restore(const UnitState& state) {
  copy_back(state, injector_, measured_, faulted_, faulted_samples_);
}

// --- trunk state

TrunkStateUnit::TrunkStateUnit(std::unique_ptr<TrunkStateFilter> filter, bool p_contact, double h)
    : Unit("trunk_state", h), filter_(std::move(filter)), p_contact_(p_contact) {
  add_input("measured", &in_, kMeasured, /*feedthrough=*/true);
  add_input("estimate", &estimate_, kEstimate, /*feedthrough=*/false);
  add_output("measured", &measured_, kMeasured);
}

TickResult TrunkStateUnit::output(long long k) {
  measured_ = *in_;
  if (filter_) filter_->apply(static_cast<double>(k) * period(), measured_);  // p_WB, v_WB
  return TickResult::kContinue;
}

void TrunkStateUnit::update(long long k) {
  (void)k;
  if (!filter_) return;
  // P(c): the next tick's leg trust (without P(c): s_hat as 0 / 1).
  if (p_contact_) {
    filter_->set_trust(*estimate_);
  } else {
    std::array<double, fe::kNumLegs> trust{};
    for (int leg = 0; leg < fe::kNumLegs; ++leg)
      trust[leg] = estimate_->legs[leg].s_hat ? 1.0 : 0.0;
    filter_->set_trust(trust);
  }
}

namespace {
struct TrunkStateUnitState final : UnitState {
  std::optional<TrunkStateFilter> filter;  // empty without the filter
  fm::MeasuredSample measured;
};
}  // namespace

std::unique_ptr<UnitState> TrunkStateUnit::save() {
  auto s = std::make_unique<TrunkStateUnitState>();
  if (filter_) s->filter.emplace(*filter_);
  s->measured = measured_;
  return s;
}
void TrunkStateUnit::restore(const UnitState& state) {
  const auto& s = state_of<TrunkStateUnitState>(state);
  if (s.filter.has_value() != (filter_ != nullptr))
    throw std::invalid_argument("unit 'trunk_state': the state is of a unit " +
                                std::string(s.filter ? "with" : "without") + " the filter");
  if (filter_) *filter_ = *s.filter;
  measured_ = s.measured;
}

// --- hold

SampleHoldUnit::SampleHoldUnit(double h) : Unit("hold", h) {
  add_input("measured", &in_, kMeasured, /*feedthrough=*/true);
  add_input("faulted", &faulted_, kFlag, /*feedthrough=*/true);
  add_output("measured", &held_, kMeasured);
}

TickResult SampleHoldUnit::output(long long k) {
  (void)k;
  if (!*faulted_) held_ = *in_;  // zero-order hold of the last good sample
  return TickResult::kContinue;
}

std::unique_ptr<UnitState> SampleHoldUnit::save() { return copy_of(held_); }
void SampleHoldUnit::restore(const UnitState& state) { copy_back(state, held_); }

// --- scheduler

SchedulerUnit::SchedulerUnit(const fc::LocomotionController& controller, double h)
    : Unit("scheduler", h), controller_(controller) {
  add_output("gait", &gait_, kGait);
}

TickResult SchedulerUnit::output(long long k) {
  gait_ = controller_.schedule(static_cast<double>(k) * period());
  return TickResult::kContinue;
}

// The schedule's own state is the controller's (saved by the controller unit).
std::unique_ptr<UnitState> SchedulerUnit::save() { return copy_of(gait_); }
void SchedulerUnit::restore(const UnitState& state) { copy_back(state, gait_); }

// --- estimator

void fill_sensed(const fm::MeasuredSample& m, const fc::GaitState& gait,
                 const ArmEncoderSample& arm, const Eigen::VectorXd& tau_held,
                 fmu::SensorSample& out) {
  to_sensor_sample(m, out);
  for (int leg = 0; leg < fe::kNumLegs; ++leg) {
    out.s_phi[leg] = gait.legs[leg].s_phi;
    out.phi[leg] = gait.legs[leg].subphase;
  }
  const auto n_arm = arm.q.size();
  if (n_arm == 0) return;
  out.q_extra = arm.q;
  if (arm.qd_valid)
    out.qd_extra = arm.qd;
  else
    out.qd_extra.setZero(n_arm);  // no rate before the second sample
  out.tau_extra = tau_held.tail(n_arm);
}

EstimatorUnit::EstimatorUnit(fmu::SensorEstimator& estimator, int n_arm, double h)
    : Unit("estimator", h), estimator_(estimator) {
  add_input("measured", &measured_, kMeasured, /*feedthrough=*/true);
  add_input("gait", &gait_, kGait, /*feedthrough=*/true);
  add_input("arm", &arm_, arm_port(n_arm), /*feedthrough=*/true);
  add_input("tau_held", &tau_held_, torque_port(fm::kNumJoints + n_arm), /*feedthrough=*/true);
  add_output("estimate", &estimator_.output(), kEstimate);
  add_output("sensed", &sensed_, {"SensorSample"});
}

TickResult EstimatorUnit::output(long long k) {
  fill_sensed(*measured_, *gait_, *arm_, *tau_held_, sensed_);
  (void)estimator_.update(static_cast<double>(k) * period(), sensed_);
  return TickResult::kContinue;
}

namespace {
struct EstimatorUnitState final : UnitState {
  std::shared_ptr<const fmu::SensorEstimator::State> estimator;
  fmu::SensorSample sensed;
};
}  // namespace

std::unique_ptr<UnitState> EstimatorUnit::save() {
  auto s = std::make_unique<EstimatorUnitState>();
  try {
    s->estimator = estimator_.save_state();
  } catch (const std::logic_error& e) {
    throw std::logic_error("unit 'estimator': " + std::string(e.what()));
  }
  s->sensed = sensed_;
  return s;
}
void EstimatorUnit::restore(const UnitState& state) {
  const auto& s = state_of<EstimatorUnitState>(state);
  estimator_.restore_state(*s.estimator);
  sensed_ = s.sensed;
}

// --- dynamics terms

DynamicsUnit::DynamicsUnit(const fm::RobotModel& estimator_model, fm::RotorModel rotors,
                           const fmu::InProcessEstimator* shared, int n_arm, double h)
    : Unit("dynamics", h),
      eval_(estimator_model, rotors),
      shared_(shared),
      q_(estimator_model.nq()),
      u_(estimator_model.nu()),
      tau_(estimator_model.num_joints()) {
  add_input("measured", &held_, kMeasured, /*feedthrough=*/true);
  add_input("gait", &gait_, kGait, /*feedthrough=*/true);
  add_input("arm", &arm_, arm_port(n_arm), /*feedthrough=*/true);
  add_input("tau_held", &tau_held_, torque_port(fm::kNumJoints + n_arm), /*feedthrough=*/true);
  add_input("faulted", &faulted_, kFlag, /*feedthrough=*/true);
  add_input("estimate", &estimate_, kEstimate, /*feedthrough=*/true);
  add_output("terms", &terms_, kTerms);
  add_output("w_W", &w_W_, kRate);
  terms_ = &computed_;
}

TickResult DynamicsUnit::output(long long k) {
  (void)k;
  // The same state assembly as the estimator's (from the held sample while the estimator's
  // input is corrupted; the arm's signals are not faulted).
  fill_sensed(*held_, *gait_, *arm_, *tau_held_, sensed_);
  const bool assembled = fmu::assemble_state(sensed_, q_, u_, tau_);
  // The in-process estimator has just computed these terms from the same sample on the same
  // model (estimator_description() applies the rotor choice that eval_'s RigidBodyTerms
  // applies itself): reuse them; otherwise compute them here.
  const bool shared = shared_ != nullptr && !*faulted_ && assembled;
  if (!shared) eval_.compute(q_, u_, tau_, computed_);
  terms_ = shared ? &shared_->dynamics() : &computed_;
  w_W_ = u_.head<3>();
  return TickResult::kContinue;
}

// The outputs: `terms` points at the shared estimator's terms or at computed_, saved as which
// of the two (the shared estimator's are restored with it); q_, u_, tau_, sensed_ are scratch
// that output(k) rewrites.
std::unique_ptr<UnitState> DynamicsUnit::save() {
  return copy_of(computed_, terms_ != &computed_, w_W_);
}
void DynamicsUnit::restore(const UnitState& state) {
  bool shared = false;
  copy_back(state, computed_, shared, w_W_);
  if (shared && shared_ == nullptr)
    throw std::invalid_argument("unit 'dynamics': the state shares an estimator's terms, this unit has none");
  terms_ = shared ? &shared_->dynamics() : &computed_;
}

// --- observers

ObserverUnit::ObserverUnit(fe::ObserverBank bank, double h)
    : Unit("observers", h), bank_(std::move(bank)) {
  add_input("terms", &terms_, kTerms, /*feedthrough=*/true);
  add_input("faulted", &faulted_, kFlag, /*feedthrough=*/true);
  add_output("bank", &bank_, {"ObserverBank"});
}

TickResult ObserverUnit::output(long long k) {
  (void)k;
  if (*faulted_)
    bank_.skip();
  else
    bank_.update(**terms_);
  return TickResult::kContinue;
}

std::unique_ptr<UnitState> ObserverUnit::save() { return copy_of(bank_); }
void ObserverUnit::restore(const UnitState& state) { copy_back(state, bank_); }

// --- controller

ControllerUnit::ControllerUnit(fc::LocomotionController& controller, fmu::SlotController* fmu,
                               const fc::Command& command, double h)
    : Unit("controller", h),
      controller_(controller),
      fmu_(fmu),
      event_mode_(controller.params().mode == fc::ControlMode::kEventBased),
      legs_(Eigen::VectorXd::Zero(fm::kNumJoints)) {
  in_.command = command;
  add_input("measured", &held_, kMeasured, /*feedthrough=*/true);
  add_input("terms", &terms_, kTerms, /*feedthrough=*/true);
  add_input("w_W", &w_W_, kRate, /*feedthrough=*/true);
  add_input("estimate", &estimate_, kEstimate, /*feedthrough=*/true);
  add_input("gait", &gait_, kGait, /*feedthrough=*/true);
  add_output("output", fmu_ != nullptr ? &none_ : &controller_.output(), {"ControllerOutput"});
  add_output("legs", &legs_, torque_port(fm::kNumJoints));
  add_output("fmu_tau", &fmu_tau_, torque_port(fm::kNumJoints));
  add_output("clipped", &clipped_, {"int", 1});
}

TickResult ControllerUnit::output(long long k) {
  const double t = static_cast<double>(k) * period();
  const fm::MeasuredSample& m = *held_;
  const fe::EstimatorOutput& est = *estimate_;
  if (fmu_ != nullptr) {
    fill_slot_sample(m, est, *gait_, in_.command, slot_);
    fmu_tau_ = fmu_->update(t, slot_);
    clipped_ = clip_to_effort(fmu_tau_, controller_.params().effort_limit, legs_);
    return TickResult::kContinue;
  }
  in_.t_s = t;
  in_.trunk.quat_WB = m.quat_WB;
  in_.trunk.p_WB = m.p_WB;
  in_.trunk.v_WB = m.v_WB;
  in_.trunk.w_WB = *w_W_;
  in_.q = m.q;
  in_.qd = m.qd;
  fc::set_from_dynamics_terms(**terms_, in_);
  for (int leg = 0; leg < fe::kNumLegs; ++leg)
    in_.leg_mode[leg] = event_mode_ ? est.legs[leg].mode : fe::LegMode::kStance;
  const fc::ControllerOutput& out = controller_.update(in_);
  for (int j = 0; j < fm::kNumJoints; ++j) legs_[j] = out.tau[j];
  return TickResult::kContinue;
}

// footfall's controller is saved whole (it also holds the schedule), a controller FMU in the
// slot by its FMU state (SlotController::save); slot_ is scratch that output(k) rewrites.
namespace {
using SlotState = std::optional<fmu::SlotController::Snapshot>;
}  // namespace

std::unique_ptr<UnitState> ControllerUnit::save() {
  SlotState slot_state;
  if (fmu_ != nullptr) {
    try {
      slot_state = fmu_->save();
    } catch (const std::logic_error& e) {
      throw std::logic_error("unit 'controller': " + std::string(e.what()));
    }
  }
  return copy_of(controller_, in_, legs_, fmu_tau_, clipped_, slot_state);
}
void ControllerUnit::restore(const UnitState& state) {
  SlotState restored;
  const SlotState& slot_state =
      std::get<5>(saved_values(state, controller_, in_, legs_, fmu_tau_, clipped_, restored));
  if (slot_state.has_value() != (fmu_ != nullptr))  // checked before anything changes
    throw std::invalid_argument("unit 'controller': the state is of a unit " +
                                std::string(slot_state ? "with" : "without") +
                                " a controller FMU");
  copy_back(state, controller_, in_, legs_, fmu_tau_, clipped_, restored);
  if (fmu_ != nullptr) fmu_->restore(*restored);
}

// --- torque faults

TorqueFaultUnit::TorqueFaultUnit(long long k_fault, int joint, int nu, double h)
    : Unit("torque_faults", h), k_fault_(k_fault), joint_(joint), tau_(Eigen::VectorXd::Zero(nu)) {
  add_input("tau", &in_, torque_port(nu), /*feedthrough=*/true);
  add_output("tau", &tau_, torque_port(nu));
}

TickResult TorqueFaultUnit::output(long long k) {
  tau_ = *in_;
  if (k == k_fault_) tau_[joint_] = std::numeric_limits<double>::quiet_NaN();
  return TickResult::kContinue;
}

std::unique_ptr<UnitState> TorqueFaultUnit::save() { return copy_of(tau_); }
void TorqueFaultUnit::restore(const UnitState& state) { copy_back(state, tau_); }

}  // namespace footfall::scenarios::detail
