// The estimator box of one 1 kHz tick (paper Sections III, IV, VI):
//   dynamics terms -> momentum observer -> tau_d -> foot forces f_W (per leg)
//   -> phase / height / force models -> Kalman fusion -> P(c) -> hysteresis -> s_hat
//   -> event FSM -> per-leg mode and control flags.
//
// Const parameters (validated at construction; every out-of-range value throws
// std::invalid_argument naming the parameter and the value), per-instance state, no globals:
// any number of independent estimators may live in one process. All mutable state is plain
// members, so copying an Estimator is a full snapshot; serialize()/deserialize() give the same
// as a vector of doubles that restores bit-identically (for an FMU's get/set state).
// update() does not allocate.
//
// Bad input handling:
//  - wrong vector sizes are a caller bug: std::invalid_argument;
//  - a NaN or inf anywhere in the inputs, or a time that is not after the last accepted one,
//    refuses the step: the status says so, observer, FSM and hysteresis state stay untouched
//    (serialize() differs only in the status and the refusal counter), the outputs keep the
//    last accepted values, and the next good sample continues. A refused sample that is an
//    extra one (the next good sample is one dt after the last accepted) leaves no trace at all.
//  - a gap: when the next accepted sample is more than 1.5 dt after the last accepted one
//    (samples were refused or never delivered, e.g. a sensor dropout or a NaN burst), the
//    observer bridges the m = round(gap / dt) intervals (MomentumObserver::bridge: the
//    momentum change over the real elapsed time minus the trapezoid of the generalized force,
//    the filter advanced by pole^m) instead of reading the whole momentum change as one
//    interval's; the foot forces, contact models,
//    hysteresis and FSM then run on that sample as usual, and `resynced` is set on its output.
//  - FSM clock: the FSM's durations (t_delay, search_timeout) are measured in sample time,
//    which keeps running through refused samples, but the FSM is only ticked by accepted
//    samples. So no transition is ever made from invalid data or during a gap; the first
//    accepted sample after a gap sees the whole elapsed time (a search that ran out during
//    the gap times out on that sample; an early contact held through the gap goes to Stance
//    on that sample if s_hat, computed from that sample, still says contact).
//  - a near-singular leg Jacobian (foot_force.hpp): the force stays finite and is flagged
//    force_valid = false, and the force model is dropped from that leg's fusion while
//    flagged, so contact is never declared from an unobservable force.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "footfall/estimator/contact_model.hpp"
#include "footfall/estimator/dynamics_terms.hpp"
#include "footfall/estimator/event_fsm.hpp"
#include "footfall/estimator/foot_force.hpp"
#include "footfall/estimator/friction_compensation.hpp"
#include "footfall/estimator/observer.hpp"

namespace footfall::estimator {

struct EstimatorParams {
  // Number of generalized velocities; >= 18 (the legs' dofs start at leg_dof_start(0) = 6).
  int nu = 18;
  ObserverParams observer;  // kind, cutoff_hz (15), dt (1e-3 s) -- dt is the estimator's tick
  ForceMapParams force_map;
  ContactModelParams contact;
  HysteresisParams hysteresis;
  FsmParams fsm;  // fsm.start_in_stance also starts s_hat at 1
  // Nominal joint friction subtracted from the observer's torque input (off by default; needs
  // DynamicsTerms::qd when on).
  FrictionCompensationParams friction_compensation;
};

void validate(const EstimatorParams& params);

enum class UpdateStatus : int {
  kOk = 0,
  kRejectedNonFinite = 1,  // NaN/inf in the time, dynamics terms or subphases, or an unusable
                           // input upstream (fmu::SensorEstimator: a quaternion of norm outside
                           // [0.5, 2], handed on as a NaN time)
  kRejectedTime = 2,       // time not after the last accepted sample
};
std::string_view update_status_name(UpdateStatus status);

struct LegEstimate {
  Eigen::Vector3d f_hat_W = Eigen::Vector3d::Zero();  // force on the foot, World [N]
  double sigma_min_J_m = 0.0;     // smallest singular value of J_leg [m]
  bool force_regularized = false; // near-singular J_leg: damped solve
  bool force_valid = true;        // sigma_min_J_m >= force_map.sigma_valid_m: the force
                                  // model is fused; false: dropped from P(c) for this leg
  double p_phase = 0.0;           // P(c | s_phi, phi)
  double p_height = 0.0;          // P(c | p_z)
  double p_force = 0.0;           // P(c | f_z)
  double p_contact = 0.0;         // fused P(c), [0, 1]
  bool s_hat = false;             // detected contact (hysteresis on P(c))
  LegMode mode = LegMode::kSwing; // event-FSM mode
  bool hold_foot = false;         // see event_fsm.hpp
  bool balance_available = false;
  bool extend_to_ground = false;
};

struct EstimatorOutput {
  UpdateStatus status = UpdateStatus::kOk;  // of the latest update() call
  double time_s = 0.0;                      // time of the last ACCEPTED sample
  Eigen::VectorXd tau_d;                    // disturbance estimate (nu)
  std::array<LegEstimate, kNumLegs> legs{};
  int transitions = 0;                      // FSM transitions made by the last accepted tick
  bool resynced = false;                    // the last accepted sample came after a gap (the
                                            // observer bridged it)
  std::uint64_t accepted = 0;               // samples accepted so far
  std::uint64_t rejected = 0;               // samples refused so far
  std::uint64_t resyncs = 0;                // gaps bridged so far
};

class Estimator {
 public:
  explicit Estimator(const EstimatorParams& params = {});

  // One sample at time t_s [s] (see observer.hpp for which torque goes with which momentum).
  // s_phi: scheduled contact per leg; phi: that leg's subphase in [0, 1] of its scheduled
  // stance or swing. Returns the output, also available from output().
  const EstimatorOutput& update(double t_s, const DynamicsTerms& dyn,
                                const std::array<bool, kNumLegs>& s_phi,
                                const std::array<double, kNumLegs>& phi);

  const EstimatorOutput& output() const { return out_; }
  const EstimatorParams& params() const { return params_; }
  const MomentumObserver& observer() const { return observer_; }
  const ContactFusion& fusion() const { return fusion_; }
  const EventFsm& fsm() const { return fsm_; }
  const TransitionLog& transitions() const { return fsm_.log(); }
  void clear_transition_log() { fsm_.log().clear(); }
  // Back to the state right after construction.
  void reset();

  // Full mutable state as doubles; deserialize() into an estimator built with the same
  // parameters restores it bit-identically. Throws std::invalid_argument on a snapshot of a
  // different format, size or parameter set (nu, observer kind, cutoff, dt are checked).
  std::vector<double> serialize() const;
  void deserialize(std::span<const double> state);

  // A cheap restore point for a tentative update: an FMU computes the estimate of the sample
  // at its current communication point when an output is read, and redoes it when that
  // sample's inputs are set again. Copies the mutable state except the transition log's
  // ring (a few hundred bytes; no allocation once the checkpoint has been used).
  // rollback() restores this estimator bit-identically to the moment of save_checkpoint(),
  // provided at most one update() came in between (std::logic_error otherwise).
  struct Checkpoint {
    MomentumObserver::Mark observer;
    bool saved = false;  // set by save_checkpoint()
    std::array<Hysteresis, kNumLegs> hysteresis;
    EventFsm::Checkpoint fsm;
    bool has_time = false;
    EstimatorOutput out;
  };
  void save_checkpoint(Checkpoint& cp) const;
  void rollback(const Checkpoint& cp);

 private:
  void check_sizes(const DynamicsTerms& dyn) const;
  static bool all_finite(double t_s, const DynamicsTerms& dyn,
                         const std::array<double, kNumLegs>& phi);

  EstimatorParams params_;
  MomentumObserver observer_;
  FootForceMapper force_map_;
  ContactFusion fusion_;
  std::array<Hysteresis, kNumLegs> hysteresis_;
  EventFsm fsm_;
  bool has_time_ = false;  // a sample was accepted (out_.time_s is valid)
  EstimatorOutput out_;
  Eigen::VectorXd stau_;  // S^T tau after friction compensation (scratch)
};

// The three observers side by side on identical inputs (for the observer comparison), with
// the same foot-force mapping. Value type; update() does not allocate.
class ObserverBank {
 public:
  ObserverBank(double cutoff_hz, double dt, int nu, const ForceMapParams& force_map = {},
               const FrictionCompensationParams& friction = {});
  // Returns false (and changes nothing else) on NaN/inf input; sizes are checked (throws).
  // Every refused sample, and every skip(), counts as a missed sample period: the next
  // accepted sample bridges the gap (MomentumObserver::bridge; see Estimator).
  bool update(const DynamicsTerms& dyn);
  // A sample was missed (not delivered).
  void skip() { ++missed_; }
  const MomentumObserver& observer(ObserverKind kind) const {
    return observers_[static_cast<int>(kind)];
  }
  const Eigen::VectorXd& tau_d(ObserverKind kind) const { return observer(kind).tau_d(); }
  const FootForce& foot_force(ObserverKind kind, int leg) const {
    return forces_[static_cast<int>(kind)][leg];
  }

 private:
  std::array<MomentumObserver, kNumObserverKinds> observers_;
  FootForceMapper force_map_;
  std::array<std::array<FootForce, kNumLegs>, kNumObserverKinds> forces_{};
  int missed_ = 0;  // sample periods missed since the last accepted sample
  FrictionCompensationParams friction_;
  Eigen::VectorXd stau_;  // compensated S^T tau (scratch)
};

}  // namespace footfall::estimator
