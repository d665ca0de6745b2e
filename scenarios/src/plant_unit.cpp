#include "plant_unit.hpp"

#include <any>
#include <stdexcept>
#include <string>
#include <utility>

namespace footfall::scenarios::detail {

namespace fm = footfall::model;

PortInfo torque_port(int size) { return {"VectorXd", size, "N m"}; }

PlantUnit::PlantUnit(std::unique_ptr<LoopPlant> plant, const fm::RobotModel& model,
                     fm::JointEncoders arm_encoders, double h)
    : Unit("plant", h),
      plant_(std::move(plant)),
      model_(model),
      arm_encoders_(std::move(arm_encoders)),
      n_arm_(static_cast<int>(arm_encoders_.resolution().size())) {
  if (n_arm_ > 0 && plant_->plant() == nullptr)
    throw std::invalid_argument("plant unit: the arm's encoders need the in-process plant");
  const fm::PlantSample& s = plant_->sample();  // a stable member of the plant (loop_plant.hpp)
  add_output("measured", &s.measured, {"MeasuredSample"});
  add_output("truth", &s, {"PlantSample"}, /*truth=*/true);
  if (const fm::Plant* p = plant_->plant()) add_output("state", p, {"Plant"}, /*truth=*/true);
  add_output("arm", &arm_, {"ArmEncoderSample", n_arm_, "rad"});
  tau_held_ = Eigen::VectorXd::Zero(model.num_joints());
  add_output("tau_held", &tau_held_, torque_port(model.num_joints()));
  add_input("tau", &tau_, torque_port(model.num_joints()), /*feedthrough=*/false);
}

TickResult PlantUnit::output(long long k) {
  if (plant_->sample().k != k)
    throw std::logic_error("plant unit: output(" + std::to_string(k) + ") at sample " +
                           std::to_string(plant_->sample().k));
  if (n_arm_ > 0)  // the arm's encoders on the plant's joint angles at t_k
    arm_encoders_.sample(model_.joint_angles(plant_->plant()->q()).tail(n_arm_), arm_.q, arm_.qd,
                         arm_.qd_valid);
  return TickResult::kContinue;
}

void PlantUnit::update(long long k) {
  (void)k;
  try {
    plant_->step(*tau_);  // holds tau over (t_k, t_k+1], samples t_k+1
  } catch (...) {
    step_failed_ = true;
    throw;
  }
  tau_held_ = *tau_;
}

namespace {
struct PlantUnitState final : UnitState {
  PlantUnitState(std::any p, const fm::JointEncoders& e, const ArmEncoderSample& a,
                 const Eigen::VectorXd& t)
      : plant(std::move(p)), arm_encoders(e), arm(a), tau_held(t) {}
  std::any plant;
  fm::JointEncoders arm_encoders;
  ArmEncoderSample arm;
  Eigen::VectorXd tau_held;
};
}  // namespace

std::unique_ptr<UnitState> PlantUnit::save() {
  if (step_failed_) throw std::logic_error("unit 'plant': a failed step leaves no state to save");
  return std::make_unique<PlantUnitState>(plant_->save(), arm_encoders_, arm_, tau_held_);
}
void PlantUnit::restore(const UnitState& state) {
  const auto& s = state_of<PlantUnitState>(state);
  plant_->restore(s.plant);
  arm_encoders_ = s.arm_encoders;
  arm_ = s.arm;
  tau_held_ = s.tau_held;
  step_failed_ = false;
}

TorqueMux::TorqueMux(int n_arm, double h)
    : Unit("torques", h), tau_(Eigen::VectorXd::Zero(fm::kNumJoints + n_arm)) {
  add_input("legs", &legs_, torque_port(fm::kNumJoints), /*feedthrough=*/true);
  add_input("arm", &arm_, torque_port(n_arm), /*feedthrough=*/true);
  add_output("tau", &tau_, torque_port(static_cast<int>(tau_.size())));
}

TickResult TorqueMux::output(long long k) {
  (void)k;
  tau_.head<fm::kNumJoints>() = *legs_;
  tau_.tail(arm_->size()) = *arm_;
  return TickResult::kContinue;
}

std::unique_ptr<UnitState> TorqueMux::save() { return copy_of(tau_); }
void TorqueMux::restore(const UnitState& state) { copy_back(state, tau_); }

JointHoldUnit::JointHoldUnit(control::JointHold hold, double h)
    : Unit("arm_hold", h),
      hold_(std::move(hold)),
      tau_(Eigen::VectorXd::Zero(hold_.params().size())) {
  const int n = static_cast<int>(tau_.size());
  add_input("arm", &arm_, {"ArmEncoderSample", n, "rad"}, /*feedthrough=*/true);
  add_output("tau", &tau_, torque_port(n));
}

TickResult JointHoldUnit::output(long long k) {
  (void)k;
  hold_.torques(arm_->q, arm_->qd, arm_->qd_valid, tau_);
  return TickResult::kContinue;
}

std::unique_ptr<UnitState> JointHoldUnit::save() { return copy_of(hold_, tau_); }
void JointHoldUnit::restore(const UnitState& state) { copy_back(state, hold_, tau_); }

}  // namespace footfall::scenarios::detail
