// The closed loop's units between the plant and the torques (private to scenarios/; unit.hpp
// for the tick, master.hpp for the wiring; the built-in wiring is loop_wiring() below).
//
//  unit          inputs (feedthrough unless marked "held")     outputs
//  plant         tau (held)                                    measured, truth*, state*, arm,
//                                                              tau_held          (plant_unit.hpp)
//  sensor_faults measured                                      measured, faulted
//  trunk_state   measured, estimate (held: the next tick's     measured
//                leg trust)
//  hold          measured, faulted                             measured (the last sample
//                                                              without a fault: zero-order hold)
//  scheduler     -                                             gait
//  estimator     measured, gait, arm, tau_held                 estimate, sensed
//  dynamics      measured (held), gait, arm, tau_held,         terms, w_W
//                faulted, estimate
//  observers     terms, faulted                                bank
//  controller    measured (held), terms, w_W, estimate, gait   output, legs, fmu_tau, clipped
//  arm_hold      arm                                           tau          (plant_unit.hpp)
//  torques       legs, arm                                     tau          (plant_unit.hpp)
//  torque_faults tau                                           tau
//  probe         (loop_probe.hpp)
// (* ground truth: probes only.) Every unit runs at the sample period h; sample k at t_k = k h.
//
// What each does at t_k is what the loop did before it was split, in the same order, so the
// traces are bit-identical to it: the sensor faults (never on sample 0) corrupt the sample;
// the trunk-state filter (kalman) replaces p_WB, v_WB, else passes the sample; the estimator
// gets the (possibly corrupted) sample with the schedule and the arm's encoders; the
// controller, the observer bank and the dynamics terms get the held sample while a fault is
// on. The dynamics terms reuse the in-process estimator's, computed from the same sample on
// the same model, when it has them (no fault, a valid attitude).
#pragma once

#include <Eigen/Core>
#include <array>
#include <memory>

#include "footfall/control/locomotion.hpp"
#include "footfall/estimator/estimator.hpp"
#include "footfall/fmu/sensor_estimator.hpp"
#include "footfall/fmu/slot_controller.hpp"
#include "footfall/model/plant.hpp"
#include "footfall/model/sensors.hpp"
#include "footfall/scenarios/master.hpp"
#include "footfall/scenarios/simulation.hpp"
#include "plant_unit.hpp"
#include "trunk_state.hpp"

namespace footfall::scenarios::detail {

// The built-in closed loop's wiring (the table above, probe included).
const Wiring& loop_wiring();

class SensorFaultUnit final : public Unit {
 public:
  SensorFaultUnit(const model::SensorFaultParams& faults, double h, long long samples);
  TickResult output(long long k) override;
  std::unique_ptr<UnitState> save() override;
  void restore(const UnitState& state) override;
  long faulted_samples() const { return faulted_samples_; }

 private:
  bool inject_;
  model::SensorFaultInjector injector_;
  model::MeasuredSample measured_;
  bool faulted_ = false;
  long faulted_samples_ = 0;
  const model::MeasuredSample* in_ = nullptr;
};

class TrunkStateUnit final : public Unit {
 public:
  // filter null: the sensors' p_WB, v_WB pass (truth_noise); p_contact: whether the
  // estimator's P(c) is available (else its s_hat as 0 / 1 is the trust).
  TrunkStateUnit(std::unique_ptr<TrunkStateFilter> filter, bool p_contact, double h);
  TickResult output(long long k) override;
  std::unique_ptr<UnitState> save() override;
  void restore(const UnitState& state) override;
  void update(long long k) override;

 private:
  std::unique_ptr<TrunkStateFilter> filter_;
  bool p_contact_;
  model::MeasuredSample measured_;
  const model::MeasuredSample* in_ = nullptr;
  const estimator::EstimatorOutput* estimate_ = nullptr;
};

class SampleHoldUnit final : public Unit {
 public:
  explicit SampleHoldUnit(double h);
  TickResult output(long long k) override;
  std::unique_ptr<UnitState> save() override;
  void restore(const UnitState& state) override;

 private:
  model::MeasuredSample held_;
  const model::MeasuredSample* in_ = nullptr;
  const bool* faulted_ = nullptr;
};

// The gait schedule of footfall's controller (control::LocomotionController::schedule), a
// unit without feedthrough; the controller unit runs the same controller object.
class SchedulerUnit final : public Unit {
 public:
  SchedulerUnit(const control::LocomotionController& controller, double h);
  TickResult output(long long k) override;
  std::unique_ptr<UnitState> save() override;
  void restore(const UnitState& state) override;

 private:
  const control::LocomotionController& controller_;
  control::GaitState gait_;
};

// The estimator's sensor-level input (fmu::SensorSample) from a measured sample, the
// schedule, the arm's encoders and the torques held over (t_k-1, t_k] (their arm rows).
void fill_sensed(const model::MeasuredSample& m, const control::GaitState& gait,
                 const ArmEncoderSample& arm, const Eigen::VectorXd& tau_held,
                 fmu::SensorSample& out);

class EstimatorUnit final : public Unit {
 public:
  EstimatorUnit(fmu::SensorEstimator& estimator, int n_arm, double h);
  TickResult output(long long k) override;
  std::unique_ptr<UnitState> save() override;
  void restore(const UnitState& state) override;

 private:
  fmu::SensorEstimator& estimator_;
  fmu::SensorSample sensed_;
  const model::MeasuredSample* measured_ = nullptr;
  const control::GaitState* gait_ = nullptr;
  const ArmEncoderSample* arm_ = nullptr;
  const Eigen::VectorXd* tau_held_ = nullptr;
};

// The estimator's rigid-body terms of the held sample, for the controller and the observer
// bank: the in-process estimator's own (`shared`, may be null) when it computed them from
// the same sample, else computed here. Its output `terms` is a pointer to them.
class DynamicsUnit final : public Unit {
 public:
  DynamicsUnit(const model::RobotModel& estimator_model, model::RotorModel rotors,
               const fmu::InProcessEstimator* shared, int n_arm, double h);
  TickResult output(long long k) override;
  std::unique_ptr<UnitState> save() override;
  void restore(const UnitState& state) override;

 private:
  model::EstimatorTermsEvaluator eval_;
  const fmu::InProcessEstimator* shared_;
  estimator::DynamicsTerms computed_;
  const estimator::DynamicsTerms* terms_ = nullptr;
  Eigen::Vector3d w_W_ = Eigen::Vector3d::Zero();
  Eigen::VectorXd q_, u_, tau_;
  fmu::SensorSample sensed_;
  const model::MeasuredSample* held_ = nullptr;
  const control::GaitState* gait_ = nullptr;
  const ArmEncoderSample* arm_ = nullptr;
  const Eigen::VectorXd* tau_held_ = nullptr;
  const bool* faulted_ = nullptr;
  const estimator::EstimatorOutput* estimate_ = nullptr;
};

// The three momentum observers of the paper's comparison (estimator::ObserverBank) on the
// held sample's terms; a faulted sample is a missed one.
class ObserverUnit final : public Unit {
 public:
  ObserverUnit(estimator::ObserverBank bank, double h);
  TickResult output(long long k) override;
  std::unique_ptr<UnitState> save() override;
  void restore(const UnitState& state) override;

 private:
  estimator::ObserverBank bank_;
  const estimator::DynamicsTerms* const* terms_ = nullptr;
  const bool* faulted_ = nullptr;
};

// footfall's controller, or an FMU in the controller slot (footfall's controller then only
// schedules): outputs its ControllerOutput (an empty one for the FMU), the leg torques for the
// plant (the FMU's clipped to the URDF's effort limits, as footfall's controller clips its
// own), the FMU's torques as it gave them, and how many it clipped.
class ControllerUnit final : public Unit {
 public:
  ControllerUnit(control::LocomotionController& controller, fmu::SlotController* fmu,
                 const control::Command& command, double h);
  TickResult output(long long k) override;
  std::unique_ptr<UnitState> save() override;
  void restore(const UnitState& state) override;

 private:
  control::LocomotionController& controller_;
  fmu::SlotController* fmu_;
  bool event_mode_;
  control::ControllerInput in_;
  control::ControllerOutput none_;  // the FMU's runs: no actions, no QP
  fmu::ControllerSlotSample slot_;
  Eigen::VectorXd legs_;
  fmu::JointVector fmu_tau_ = fmu::JointVector::Zero();
  int clipped_ = 0;
  const model::MeasuredSample* held_ = nullptr;
  const estimator::DynamicsTerms* const* terms_ = nullptr;
  const Eigen::Vector3d* w_W_ = nullptr;
  const estimator::EstimatorOutput* estimate_ = nullptr;
  const control::GaitState* gait_ = nullptr;
};

// A non-finite torque on one joint at one sample (FaultInjection::nan_torque_*).
class TorqueFaultUnit final : public Unit {
 public:
  TorqueFaultUnit(long long k_fault, int joint, int nu, double h);
  TickResult output(long long k) override;
  std::unique_ptr<UnitState> save() override;
  void restore(const UnitState& state) override;

 private:
  long long k_fault_;
  int joint_;
  Eigen::VectorXd tau_;
  const Eigen::VectorXd* in_ = nullptr;
};

}  // namespace footfall::scenarios::detail
