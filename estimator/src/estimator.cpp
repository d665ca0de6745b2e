#include "footfall/estimator/estimator.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "validate.hpp"

namespace footfall::estimator {
namespace {

constexpr int kMinNu = leg_dof_start(kNumLegs - 1) + 3;  // 18
constexpr double kSnapshotMagic = 4605040.0;              // "FFE" + format version, see below
constexpr double kSnapshotVersion = 2.0;  // 2: force_valid, resynced, resyncs

ObserverParams with_kind(double cutoff_hz, double dt, ObserverKind kind) {
  ObserverParams p;
  p.kind = kind;
  p.cutoff_hz = cutoff_hz;
  p.dt = dt;
  return p;
}

void check_dynamics_sizes(const DynamicsTerms& dyn, int nu) {
  const auto check = [nu](Eigen::Index n, const char* name) {
    if (n != nu) {
      throw std::invalid_argument(std::string("footfall::estimator: DynamicsTerms::") + name +
                                  " has size " + std::to_string(n) + ", the estimator's nu is " +
                                  std::to_string(nu));
    }
  };
  check(dyn.p.size(), "p");
  check(dyn.CTu.size(), "CTu");
  check(dyn.g.size(), "g");
  check(dyn.Stau.size(), "Stau");
}

bool dynamics_finite(const DynamicsTerms& dyn) {
  if (!dyn.p.allFinite() || !dyn.CTu.allFinite() || !dyn.g.allFinite() || !dyn.Stau.allFinite())
    return false;
  for (int i = 0; i < kNumLegs; ++i) {
    if (!dyn.J_leg[i].allFinite() || !dyn.p_WF[i].allFinite()) return false;
  }
  return dyn.qd.allFinite();
}

// The observers' torque input: dyn.Stau, or it minus the nominal friction (scratch `out`).
const Eigen::VectorXd& torque_input(const FrictionCompensationParams& friction,
                                    const DynamicsTerms& dyn, Eigen::VectorXd& out) {
  if (!friction.enabled) return dyn.Stau;
  compensate_friction(friction, dyn.Stau, dyn.qd, out);
  return out;
}

}  // namespace

std::string_view update_status_name(UpdateStatus status) {
  switch (status) {
    case UpdateStatus::kOk: return "ok";
    case UpdateStatus::kRejectedNonFinite: return "rejected: non-finite or unusable input";
    case UpdateStatus::kRejectedTime: return "rejected: time not increasing";
  }
  return "unknown";
}

void validate(const EstimatorParams& params) {
  detail::require(params.nu >= kMinNu && params.nu <= 100000, "nu", params.nu,
                  "in [18, 100000] (6 base dofs + 4 legs x 3 joints at least)");
  if (const auto problem = find_problem(params))
    detail::throw_bad_parameter(problem->param->name, problem->value, problem->rule);
}

Estimator::Estimator(const EstimatorParams& params)
    : params_((validate(params), params)),
      observer_(params.observer, params.nu),
      force_map_(params.force_map),
      fusion_(params.contact),
      hysteresis_{Hysteresis(params.hysteresis), Hysteresis(params.hysteresis),
                  Hysteresis(params.hysteresis), Hysteresis(params.hysteresis)},
      fsm_(params.fsm),
      stau_(Eigen::VectorXd::Zero(params.nu)) {
  reset();
}

void Estimator::reset() {
  observer_.reset();
  for (auto& h : hysteresis_) h.set_state(params_.fsm.start_in_stance);
  fsm_.reset();
  has_time_ = false;
  out_ = EstimatorOutput{};
  out_.tau_d = Eigen::VectorXd::Zero(params_.nu);
  for (int i = 0; i < kNumLegs; ++i) {
    LegEstimate& leg = out_.legs[i];
    leg.mode = fsm_.mode(i);
    leg.s_hat = hysteresis_[i].state();
    const LegFlags fl = fsm_.flags(i);
    leg.hold_foot = fl.hold_foot;
    leg.balance_available = fl.balance_available;
    leg.extend_to_ground = fl.extend_to_ground;
  }
}

void Estimator::check_sizes(const DynamicsTerms& dyn) const {
  check_dynamics_sizes(dyn, params_.nu);
}

bool Estimator::all_finite(double t_s, const DynamicsTerms& dyn,
                           const std::array<double, kNumLegs>& phi) {
  if (!std::isfinite(t_s)) return false;
  for (double v : phi) {
    if (!std::isfinite(v)) return false;
  }
  return dynamics_finite(dyn);
}

const EstimatorOutput& Estimator::update(double t_s, const DynamicsTerms& dyn,
                                         const std::array<bool, kNumLegs>& s_phi,
                                         const std::array<double, kNumLegs>& phi) {
  check_sizes(dyn);
  if (!all_finite(t_s, dyn, phi)) {
    out_.status = UpdateStatus::kRejectedNonFinite;
    ++out_.rejected;
    return out_;
  }
  if (has_time_ && !(t_s > out_.time_s)) {
    out_.status = UpdateStatus::kRejectedTime;
    ++out_.rejected;
    return out_;
  }

  // A gap (more than 1.5 dt since the last accepted sample): bridge it.
  const double dt = params_.observer.dt;
  const bool gap = has_time_ && t_s - out_.time_s > 1.5 * dt;
  const Eigen::VectorXd& stau = torque_input(params_.friction_compensation, dyn, stau_);
  if (gap) {
    const double m = std::round((t_s - out_.time_s) / dt);
    observer_.bridge(dyn.p, dyn.CTu, dyn.g, stau, m < 1e9 ? static_cast<int>(m) : 1000000000);
  } else {
    observer_.update(dyn.p, dyn.CTu, dyn.g, stau);
  }
  const Eigen::VectorXd& tau_d = observer_.tau_d();
  out_.tau_d = tau_d;
  out_.resynced = gap;
  if (gap) ++out_.resyncs;

  std::array<bool, kNumLegs> s_hat{};
  for (int i = 0; i < kNumLegs; ++i) {
    LegEstimate& leg = out_.legs[i];
    const Eigen::Vector3d tau_leg = tau_d.segment<3>(leg_dof_start(i));
    const FootForce ff = force_map_.map(dyn.J_leg[i], tau_leg);
    leg.f_hat_W = ff.f_W;
    leg.sigma_min_J_m = ff.sigma_min_m;
    leg.force_regularized = ff.regularized;
    leg.force_valid = ff.valid;
    const LegContactProbabilities pc =
        fusion_.evaluate(s_phi[i], phi[i], dyn.p_WF[i].z(), ff.f_W.z(), ff.valid);
    leg.p_phase = pc.phase;
    leg.p_height = pc.height;
    leg.p_force = pc.force;
    leg.p_contact = pc.fused;
    s_hat[i] = hysteresis_[i].update(pc.fused);
    leg.s_hat = s_hat[i];
  }

  out_.transitions = fsm_.update(t_s, s_phi, s_hat);
  for (int i = 0; i < kNumLegs; ++i) {
    LegEstimate& leg = out_.legs[i];
    leg.mode = fsm_.mode(i);
    const LegFlags fl = leg_mode_flags(leg.mode);
    leg.hold_foot = fl.hold_foot;
    leg.balance_available = fl.balance_available;
    leg.extend_to_ground = fl.extend_to_ground;
  }
  out_.status = UpdateStatus::kOk;
  out_.time_s = t_s;
  has_time_ = true;
  ++out_.accepted;
  return out_;
}

void Estimator::save_checkpoint(Checkpoint& cp) const {
  observer_.mark(cp.observer);
  cp.saved = true;
  cp.hysteresis = hysteresis_;
  fsm_.save_checkpoint(cp.fsm);
  cp.has_time = has_time_;
  cp.out = out_;
}

void Estimator::rollback(const Checkpoint& cp) {
  if (!cp.saved) throw std::logic_error("footfall::estimator: rollback without a checkpoint");
  if (cp.observer.x.size() != 5 * static_cast<Eigen::Index>(params_.nu))
    throw std::logic_error("footfall::estimator: rollback to another estimator's checkpoint");
  observer_.undo_to(cp.observer);
  hysteresis_ = cp.hysteresis;
  fsm_.rollback(cp.fsm);
  has_time_ = cp.has_time;
  out_ = cp.out;
}

// Snapshot layout: magic, version, nu, observer kind, cutoff_hz, dt, log capacity (checked
// on load), then observer, hysteresis x4, FSM (with its log), has_time, and the output struct.
std::vector<double> Estimator::serialize() const {
  std::vector<double> data;
  data.reserve(64 + 5 * static_cast<std::size_t>(params_.nu) +
               5 * static_cast<std::size_t>(fsm_.log().size()));
  StateWriter w(data);
  w.put(kSnapshotMagic);
  w.put(kSnapshotVersion);
  w.put_int(params_.nu);
  w.put_int(static_cast<int>(params_.observer.kind));
  w.put(params_.observer.cutoff_hz);
  w.put(params_.observer.dt);
  w.put_int(params_.fsm.log_capacity);
  observer_.save_state(w);
  for (const auto& h : hysteresis_) h.save_state(w);
  fsm_.save_state(w);
  w.put_bool(has_time_);
  w.put_int(static_cast<int>(out_.status));
  w.put(out_.time_s);
  w.put_vector(out_.tau_d);
  for (const LegEstimate& leg : out_.legs) {
    for (int k = 0; k < 3; ++k) w.put(leg.f_hat_W[k]);
    w.put(leg.sigma_min_J_m);
    w.put_bool(leg.force_regularized);
    w.put_bool(leg.force_valid);
    w.put(leg.p_phase);
    w.put(leg.p_height);
    w.put(leg.p_force);
    w.put(leg.p_contact);
    w.put_bool(leg.s_hat);
    w.put_int(static_cast<int>(leg.mode));
    w.put_bool(leg.hold_foot);
    w.put_bool(leg.balance_available);
    w.put_bool(leg.extend_to_ground);
  }
  w.put_int(out_.transitions);
  w.put_bool(out_.resynced);
  w.put_int(static_cast<std::int64_t>(out_.accepted));
  w.put_int(static_cast<std::int64_t>(out_.rejected));
  w.put_int(static_cast<std::int64_t>(out_.resyncs));
  return data;
}

void Estimator::deserialize(std::span<const double> state) {
  // Load into a copy first so a bad snapshot leaves this estimator unchanged.
  Estimator tmp(*this);
  StateReader r(state);
  const auto expect = [](bool ok, const std::string& what) {
    if (!ok) throw std::invalid_argument("footfall::estimator: state snapshot " + what);
  };
  expect(r.get() == kSnapshotMagic, "is not an estimator snapshot (bad magic number)");
  expect(r.get() == kSnapshotVersion, "has an unsupported format version");
  expect(r.get_int() == params_.nu, "was made with another nu");
  expect(r.get_int() == static_cast<int>(params_.observer.kind),
         "was made with another observer kind");
  expect(r.get() == params_.observer.cutoff_hz, "was made with another observer cutoff");
  expect(r.get() == params_.observer.dt, "was made with another dt");
  expect(r.get_int() == params_.fsm.log_capacity, "was made with another log capacity");
  tmp.observer_.load_state(r);
  for (auto& h : tmp.hysteresis_) h.load_state(r);
  tmp.fsm_.load_state(r);
  tmp.has_time_ = r.get_bool();
  const std::int64_t status = r.get_int();
  expect(status >= 0 && status <= 2, "holds an invalid status");
  tmp.out_.status = static_cast<UpdateStatus>(status);
  tmp.out_.time_s = r.get();
  r.get_vector(tmp.out_.tau_d);
  for (LegEstimate& leg : tmp.out_.legs) {
    for (int k = 0; k < 3; ++k) leg.f_hat_W[k] = r.get();
    leg.sigma_min_J_m = r.get();
    leg.force_regularized = r.get_bool();
    leg.force_valid = r.get_bool();
    leg.p_phase = r.get();
    leg.p_height = r.get();
    leg.p_force = r.get();
    leg.p_contact = r.get();
    leg.s_hat = r.get_bool();
    const std::int64_t mode = r.get_int();
    expect(mode >= 0 && mode < kNumLegModes, "holds an invalid leg mode");
    leg.mode = static_cast<LegMode>(mode);
    leg.hold_foot = r.get_bool();
    leg.balance_available = r.get_bool();
    leg.extend_to_ground = r.get_bool();
  }
  tmp.out_.transitions = static_cast<int>(r.get_int());
  tmp.out_.resynced = r.get_bool();
  const std::int64_t accepted = r.get_int();
  const std::int64_t rejected = r.get_int();
  const std::int64_t resyncs = r.get_int();
  expect(accepted >= 0 && rejected >= 0 && resyncs >= 0, "holds negative counters");
  tmp.out_.accepted = static_cast<std::uint64_t>(accepted);
  tmp.out_.rejected = static_cast<std::uint64_t>(rejected);
  tmp.out_.resyncs = static_cast<std::uint64_t>(resyncs);
  expect(r.at_end(), "is longer than expected (" + std::to_string(state.size()) + " entries)");
  *this = tmp;
}

// ---------------------------------------------------------------------------------------------
ObserverBank::ObserverBank(double cutoff_hz, double dt, int nu, const ForceMapParams& force_map,
                           const FrictionCompensationParams& friction)
    : observers_{MomentumObserver(with_kind(cutoff_hz, dt, ObserverKind::kContinuous), nu),
                 MomentumObserver(with_kind(cutoff_hz, dt, ObserverKind::kDiscrete), nu),
                 MomentumObserver(with_kind(cutoff_hz, dt, ObserverKind::kIntegral), nu)},
      force_map_(force_map),
      friction_(friction),
      stau_(Eigen::VectorXd::Zero(nu)) {
  detail::require(nu >= kMinNu, "nu", nu, "at least 18 for the foot forces");
  validate(friction_);
}

bool ObserverBank::update(const DynamicsTerms& dyn) {
  check_dynamics_sizes(dyn, observers_[0].nu());
  if (!dynamics_finite(dyn)) {
    ++missed_;
    return false;
  }
  const Eigen::VectorXd& stau = torque_input(friction_, dyn, stau_);
  for (int k = 0; k < kNumObserverKinds; ++k) {
    observers_[k].bridge(dyn.p, dyn.CTu, dyn.g, stau, 1 + missed_);
    const Eigen::VectorXd& tau_d = observers_[k].tau_d();
    for (int i = 0; i < kNumLegs; ++i) {
      forces_[k][i] = force_map_.map(dyn.J_leg[i], tau_d.segment<3>(leg_dof_start(i)));
    }
  }
  missed_ = 0;
  return true;
}

}  // namespace footfall::estimator
