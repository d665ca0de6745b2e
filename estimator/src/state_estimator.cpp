#include "footfall/estimator/state_estimator.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "validate.hpp"

namespace footfall::estimator {
namespace {

constexpr double kSnapshotMagic = 5217.0;  // "trunk state" snapshot tag
constexpr double kSnapshotVersion = 1.0;
constexpr int kN = StateEstimator::kStateSize;

int foot_index(int leg) { return 6 + 3 * leg; }
int row_index(int leg) { return StateEstimator::kRowsPerLeg * leg; }

// The parameters in a fixed order (snapshot check).
std::array<double, 19> param_values(const StateEstimatorParams& p) {
  return {p.dt,
          p.gravity,
          p.accel_noise_std,
          p.position_noise_std,
          p.foot_stance_noise_std,
          p.foot_swing_noise_std,
          p.kinematic_position_std,
          p.kinematic_velocity_stance_std,
          p.kinematic_velocity_swing_std,
          p.use_foot_height ? 1.0 : 0.0,
          p.foot_height,
          p.foot_height_stance_std,
          p.foot_height_swing_std,
          p.initial_position_std,
          p.initial_velocity_std,
          p.initial_foot_std,
          p.estimate_accel_bias ? 1.0 : 0.0,
          p.accel_bias_noise_std,
          p.initial_accel_bias_std};
}

}  // namespace

void validate(const StateEstimatorParams& p) {
  using detail::in_open_closed;
  using detail::require;
  // dt and gravity are the estimator's sample_period and the model's gravity (not rows).
  require(in_open_closed(p.dt, 0.0, 1.0), "sample_period", p.dt, "in (0, 1] s");
  require(in_open_closed(p.gravity, 0.0, 100.0), "gravity", p.gravity, "in (0, 100] m/s2");
  if (const auto problem = find_problem(p))
    detail::throw_bad_parameter(problem->param->name, problem->value, problem->rule);
}

void leg_kinematics(const DynamicsTerms& dyn, const Eigen::Vector3d& p_WB_used,
                    const Eigen::Vector3d& w_W, const Eigen::Matrix<double, 12, 1>& qd,
                    StateEstimatorInput& in) {
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const Eigen::Vector3d r = dyn.p_WF[leg] - p_WB_used;
    in.r_W[leg] = r;
    in.rdot_W[leg] = dyn.J_leg[leg] * qd.segment<3>(3 * leg) + w_W.cross(r);
  }
}

std::string_view state_estimator_status_name(StateEstimatorStatus status) {
  switch (status) {
    case StateEstimatorStatus::kOk: return "ok";
    case StateEstimatorStatus::kRejectedNonFinite: return "rejected_non_finite";
    case StateEstimatorStatus::kRejectedTime: return "rejected_time";
    case StateEstimatorStatus::kRejectedNumeric: return "rejected_numeric";
  }
  return "unknown";
}

double StateEstimator::blend_std(double stance_std, double swing_std, double c) {
  const double w = std::clamp(c, 0.0, 1.0);
  return std::exp(w * std::log(stance_std) + (1.0 - w) * std::log(swing_std));
}

StateEstimator::StateEstimator(const StateEstimatorParams& params) : params_(params) {
  validate(params_);
  // Constant measurement matrix: per leg, rows 0-2 r_i = p_WF_i - p_WB, rows 3-5 v_WB,
  // row 6 e_z^T p_WF_i (zero when the height rows are off: with y = 0 and R = 1 such a row
  // changes nothing, and every product keeps its fixed size).
  H_.setZero();
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const int r0 = row_index(leg);
    H_.block<3, 3>(r0, 0) = -Eigen::Matrix3d::Identity();
    H_.block<3, 3>(r0, foot_index(leg)) = Eigen::Matrix3d::Identity();
    H_.block<3, 3>(r0 + 3, 3) = Eigen::Matrix3d::Identity();
    if (params_.use_foot_height) H_(r0 + 6, foot_index(leg) + 2) = 1.0;
  }
  rows_ = params_.use_foot_height ? kMaxRows : kMaxRows - kNumLegs;
  reset();
}

void StateEstimator::reset(const Eigen::Vector3d& p_WB, const Eigen::Vector3d& v_WB) {
  initialized_ = false;
  t_last_ = 0.0;
  R_last_.setIdentity();
  f_last_B_.setZero();
  trust_.fill(1.0);
  x_.setZero();
  x_.segment<3>(0) = p_WB;
  x_.segment<3>(3) = v_WB;
  for (int leg = 0; leg < kNumLegs; ++leg) x_.segment<3>(foot_index(leg)) = p_WB;
  P_.setZero();
  const double sp = params_.initial_position_std, sv = params_.initial_velocity_std,
               sf = params_.initial_foot_std;
  P_.diagonal().segment<3>(0).setConstant(sp * sp);
  P_.diagonal().segment<3>(3).setConstant(sv * sv);
  P_.diagonal().segment<3 * kNumLegs>(6).setConstant(sf * sf);
  const double sb = params_.estimate_accel_bias ? params_.initial_accel_bias_std : 0.0;
  P_.diagonal().segment<3>(kBiasIndex).setConstant(sb * sb);  // 0: bias states off
  out_ = StateEstimatorOutput{};
  publish();
}

bool StateEstimator::all_finite(const StateEstimatorInput& in) {
  bool ok = std::isfinite(in.t_s) && in.quat_WB.coeffs().allFinite() && in.w_B.allFinite() &&
            in.f_B.allFinite();
  for (int leg = 0; leg < kNumLegs; ++leg)
    ok = ok && in.r_W[leg].allFinite() && in.rdot_W[leg].allFinite() &&
         in.u_stance_W[leg].allFinite() && std::isfinite(in.foot_radius[leg]) &&
         std::isfinite(in.contact[leg]);
  return ok;
}

Eigen::Vector3d StateEstimator::world_acceleration(const Eigen::Matrix3d& R_WB,
                                                   const Eigen::Vector3d& f_B) const {
  return R_WB * (f_B - x_.segment<3>(kBiasIndex)) + Eigen::Vector3d(0.0, 0.0, -params_.gravity);
}

void StateEstimator::initialize_feet(const StateEstimatorInput& in) {
  for (int leg = 0; leg < kNumLegs; ++leg)
    x_.segment<3>(foot_index(leg)) = x_.segment<3>(0) + in.r_W[leg];
}

// x- = F x + (input terms), P- = F P F^T + Q (see the header).
void StateEstimator::predict(const StateEstimatorInput& in, const Eigen::Matrix3d& R_WB,
                             int intervals) {
  const Eigen::Vector3d& f_B = in.f_B;
  const double h = intervals * params_.dt;
  const Eigen::Vector3d a_prev = world_acceleration(R_last_, f_last_B_);
  const Eigen::Vector3d a_now = world_acceleration(R_WB, f_B);
  x_.segment<3>(0) += h * x_.segment<3>(3) + (h * h / 6.0) * (2.0 * a_prev + a_now);
  x_.segment<3>(3) += (0.5 * h) * (a_prev + a_now);
  for (int leg = 0; leg < kNumLegs; ++leg)
    x_.segment<3>(foot_index(leg)) += (h * trust_[leg]) * in.u_stance_W[leg];
  // F P F^T with F = I + E (E: F_pv, F_pb, F_vb; see the header) as row operations, then the
  // same as column operations. The position rows first (they use the old velocity rows); the
  // bias rows never change.
  const Eigen::Matrix3d F_pb = (-h * h / 6.0) * (2.0 * R_last_ + R_WB);
  const Eigen::Matrix3d F_vb = (-h / 2.0) * (R_last_ + R_WB);
  constexpr int b = kBiasIndex;
  P_.middleRows<3>(0) += h * P_.middleRows<3>(3) + F_pb * P_.middleRows<3>(b);
  P_.middleRows<3>(3) += F_vb * P_.middleRows<3>(b);
  P_.middleCols<3>(0) += h * P_.middleCols<3>(3) + P_.middleCols<3>(b) * F_pb.transpose();
  P_.middleCols<3>(3) += P_.middleCols<3>(b) * F_vb.transpose();
  const double qa = params_.accel_noise_std * params_.accel_noise_std * params_.dt;
  const double qp = params_.position_noise_std * params_.position_noise_std;
  for (int i = 0; i < 3; ++i) {
    P_(i, i) += qa * h * h * h / 3.0 + qp * h;
    P_(i, 3 + i) += qa * h * h / 2.0;
    P_(3 + i, i) += qa * h * h / 2.0;
    P_(3 + i, 3 + i) += qa * h;
  }
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const double sf =
        blend_std(params_.foot_stance_noise_std, params_.foot_swing_noise_std, trust_[leg]);
    for (int i = 0; i < 3; ++i) P_(foot_index(leg) + i, foot_index(leg) + i) += sf * sf * h;
  }
  if (params_.estimate_accel_bias) {
    const double sb = params_.accel_bias_noise_std;
    for (int i = 0; i < 3; ++i) P_(b + i, b + i) += sb * sb * h;
  }
}

bool StateEstimator::correct(const StateEstimatorInput& in) {
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const int r0 = row_index(leg);
    const double c = trust_[leg];
    const double sr = params_.kinematic_position_std;
    const double sv = blend_std(params_.kinematic_velocity_stance_std,
                                params_.kinematic_velocity_swing_std, c);
    y_.segment<3>(r0) = in.r_W[leg];
    y_.segment<3>(r0 + 3) = in.u_stance_W[leg] - in.rdot_W[leg];
    r_diag_.segment<3>(r0).setConstant(sr * sr);
    r_diag_.segment<3>(r0 + 3).setConstant(sv * sv);
    if (params_.use_foot_height) {
      const double sz =
          blend_std(params_.foot_height_stance_std, params_.foot_height_swing_std, c);
      y_[r0 + 6] = params_.foot_height + in.foot_radius[leg];
      r_diag_[r0 + 6] = sz * sz;
    } else {
      y_[r0 + 6] = 0.0;  // H row is zero: no effect
      r_diag_[r0 + 6] = 1.0;
    }
  }
  innovation_.noalias() = y_ - H_ * x_;
  PHt_.noalias() = P_ * H_.transpose();
  S_.noalias() = H_ * PHt_;
  S_.diagonal() += r_diag_;
  const Eigen::LLT<Eigen::Matrix<double, kMaxRows, kMaxRows>> llt(S_);
  if (llt.info() != Eigen::Success) return false;
  // K = P H^T S^-1 = (S^-1 H P)^T (S and P symmetric).
  K_.transpose() = llt.solve(PHt_.transpose());
  if (!K_.allFinite()) return false;
  x_.noalias() += K_ * innovation_;
  IKH_.setIdentity();
  IKH_.noalias() -= K_ * H_;
  StateMatrix tmp;
  tmp.noalias() = IKH_ * P_;
  P_.noalias() = tmp * IKH_.transpose();
  P_.noalias() += K_ * r_diag_.asDiagonal() * K_.transpose();
  tmp = 0.5 * (P_ + P_.transpose());
  P_ = tmp;
  return true;
}

void StateEstimator::publish() {
  out_.p_WB = x_.segment<3>(0);
  out_.v_WB = x_.segment<3>(3);
  for (int leg = 0; leg < kNumLegs; ++leg) out_.p_WF[leg] = x_.segment<3>(foot_index(leg));
  out_.p_WB_std = P_.diagonal().segment<3>(0).cwiseSqrt();
  out_.v_WB_std = P_.diagonal().segment<3>(3).cwiseSqrt();
  out_.contact = trust_;
  out_.accel_bias_B = x_.segment<3>(kBiasIndex);
}

const StateEstimatorOutput& StateEstimator::update(const StateEstimatorInput& in) {
  const auto refuse = [&](StateEstimatorStatus s) -> const StateEstimatorOutput& {
    out_.status = s;
    ++out_.rejected;
    return out_;
  };
  if (!all_finite(in)) return refuse(StateEstimatorStatus::kRejectedNonFinite);
  if (initialized_ && !(in.t_s > t_last_)) return refuse(StateEstimatorStatus::kRejectedTime);
  const double qn = in.quat_WB.norm();
  if (!(qn > 0.5 && qn < 2.0)) return refuse(StateEstimatorStatus::kRejectedNonFinite);

  // Keep the state for a refusal by the numeric check.
  const StateVector x_before = x_;
  const StateMatrix P_before = P_;
  const std::array<double, kNumLegs> trust_before = trust_;
  for (int leg = 0; leg < kNumLegs; ++leg) trust_[leg] = std::clamp(in.contact[leg], 0.0, 1.0);
  const Eigen::Matrix3d R_WB = in.quat_WB.normalized().toRotationMatrix();
  int intervals = 0;
  if (!initialized_) {
    initialize_feet(in);
  } else {
    intervals = std::max(1, static_cast<int>(std::lround((in.t_s - t_last_) / params_.dt)));
    predict(in, R_WB, intervals);
  }
  if (!correct(in)) {
    x_ = x_before;
    P_ = P_before;
    trust_ = trust_before;
    return refuse(StateEstimatorStatus::kRejectedNumeric);
  }
  initialized_ = true;
  t_last_ = in.t_s;
  R_last_ = R_WB;
  f_last_B_ = in.f_B;
  out_.status = StateEstimatorStatus::kOk;
  out_.time_s = in.t_s;
  out_.a_W = world_acceleration(R_WB, in.f_B);  // with the updated bias
  out_.gap_intervals = intervals;
  ++out_.accepted;
  publish();
  return out_;
}

// Snapshot layout: magic, version, the parameters (checked on load), then initialized, t_last,
// R_last (9, column-major), f_last (3), trust (4), x (21), P (21 x 21, column-major), status,
// time, a_W (3),
// gap_intervals, accepted, rejected. The rest of the output is recomputed from x and P.
void StateEstimator::save_state(StateWriter& w) const {
  w.put(kSnapshotMagic);
  w.put(kSnapshotVersion);
  for (const double v : param_values(params_)) w.put(v);
  w.put_bool(initialized_);
  w.put(t_last_);
  for (int i = 0; i < 9; ++i) w.put(R_last_.data()[i]);
  for (int i = 0; i < 3; ++i) w.put(f_last_B_[i]);
  for (const double c : trust_) w.put(c);
  for (int i = 0; i < kN; ++i) w.put(x_[i]);
  for (int j = 0; j < kN; ++j)
    for (int i = 0; i < kN; ++i) w.put(P_(i, j));
  w.put_int(static_cast<int>(out_.status));
  w.put(out_.time_s);
  for (int i = 0; i < 3; ++i) w.put(out_.a_W[i]);
  w.put_int(out_.gap_intervals);
  w.put_int(static_cast<std::int64_t>(out_.accepted));
  w.put_int(static_cast<std::int64_t>(out_.rejected));
}

void StateEstimator::load_state(StateReader& r) {
  const auto expect = [](bool ok, const std::string& what) {
    if (!ok) throw std::invalid_argument("footfall::estimator: state estimator snapshot " + what);
  };
  expect(r.get() == kSnapshotMagic, "is not a state estimator snapshot (bad magic number)");
  expect(r.get() == kSnapshotVersion, "has an unsupported format version");
  for (const double v : param_values(params_))
    expect(r.get() == v, "was made with other parameters");
  StateEstimator tmp(*this);
  tmp.initialized_ = r.get_bool();
  tmp.t_last_ = r.get();
  for (int i = 0; i < 9; ++i) tmp.R_last_.data()[i] = r.get();
  for (int i = 0; i < 3; ++i) tmp.f_last_B_[i] = r.get();
  for (double& c : tmp.trust_) c = r.get();
  for (int i = 0; i < kN; ++i) tmp.x_[i] = r.get();
  for (int j = 0; j < kN; ++j)
    for (int i = 0; i < kN; ++i) tmp.P_(i, j) = r.get();
  const std::int64_t status = r.get_int();
  expect(status >= 0 && status <= 3, "holds an invalid status");
  tmp.out_.status = static_cast<StateEstimatorStatus>(status);
  tmp.out_.time_s = r.get();
  for (int i = 0; i < 3; ++i) tmp.out_.a_W[i] = r.get();
  tmp.out_.gap_intervals = static_cast<int>(r.get_int());
  const std::int64_t accepted = r.get_int(), rejected = r.get_int();
  expect(accepted >= 0 && rejected >= 0, "holds a negative counter");
  tmp.out_.accepted = static_cast<std::uint64_t>(accepted);
  tmp.out_.rejected = static_cast<std::uint64_t>(rejected);
  expect(tmp.x_.allFinite() && tmp.P_.allFinite() && tmp.R_last_.allFinite() &&
             tmp.f_last_B_.allFinite(),
         "holds a non-finite state");
  tmp.publish();
  *this = tmp;
}

std::vector<double> StateEstimator::serialize() const {
  std::vector<double> data;
  data.reserve(32 + kN + kN * kN);
  StateWriter w(data);
  save_state(w);
  return data;
}

void StateEstimator::deserialize(std::span<const double> state) {
  // Into a copy first, so a bad snapshot leaves this filter unchanged.
  StateEstimator tmp(*this);
  StateReader r(state);
  tmp.load_state(r);
  if (!r.at_end())
    throw std::invalid_argument(
        "footfall::estimator: state estimator snapshot has trailing values");
  *this = tmp;
}

}  // namespace footfall::estimator
