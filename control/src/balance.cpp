#include "footfall/control/balance.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace footfall::control {

namespace {
void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("balance: " + what);
}
bool nonneg(const Eigen::Vector3d& v) { return v.allFinite() && (v.array() >= 0).all(); }

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d S;
  S << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return S;
}
}  // namespace

void BalanceParams::validate() const {
  require(std::isfinite(mass) && mass > 0, "mass must be > 0 kg");
  require(inertia_B.allFinite() && (inertia_B.array() > 0).all(), "inertia_B must be > 0");
  require(p_BCom.allFinite(), "p_BCom must be finite");
  require(std::isfinite(gravity) && gravity >= 0, "gravity must be >= 0");
  require(nonneg(kp_p), "kp_p must be >= 0");
  require(nonneg(kd_p), "kd_p must be >= 0");
  require(nonneg(kp_R), "kp_R must be >= 0");
  require(nonneg(kd_w), "kd_w must be >= 0");
  require(std::isfinite(max_position_error) && max_position_error > 0,
          "max_position_error must be > 0 m");
  require(wrench_weights.allFinite() && (wrench_weights.array() > 0).all(),
          "wrench_weights must be > 0");
  require(std::isfinite(alpha) && alpha > 0, "alpha must be > 0");
  require(std::isfinite(beta) && beta >= 0, "beta must be >= 0");
  require(std::isfinite(mu) && mu > 0, "mu must be > 0");
  require(std::isfinite(fz_min) && fz_min >= 0, "fz_min must be >= 0 N");
  require(std::isfinite(fz_max) && fz_max > fz_min, "fz_max must be > fz_min");
}

BalanceController::BalanceController(const BalanceParams& params)
    : params_(params), qp_(12, 0, 24) {
  params_.validate();
  reset();
}

void BalanceController::reset() {
  for (auto& f : f_prev_) f.setZero();
  used_prev_.fill(false);
  result_ = BalanceResult{};
  for (auto& f : result_.f_W) f.setZero();
}

Eigen::Matrix<double, 6, 1> BalanceController::desired_wrench(const TrunkState& trunk,
                                                              const BalanceTarget& target) const {
  const auto& P = params_;
  const Eigen::Matrix3d R_WB = trunk.quat_WB.normalized().toRotationMatrix();
  const Eigen::Vector3d p_WCom = trunk.p_WB + R_WB * P.p_BCom;
  const Eigen::Vector3d e_p = (target.p_WCom_des - p_WCom)
                                  .cwiseMax(-P.max_position_error)
                                  .cwiseMin(P.max_position_error);
  // COM velocity ~ trunk origin velocity + w x (R p_BCom).
  const Eigen::Vector3d v_WCom = trunk.v_WB + trunk.w_WB.cross(R_WB * P.p_BCom);
  const Eigen::Vector3d a_des =
      P.kp_p.cwiseProduct(e_p) + P.kd_p.cwiseProduct(target.v_W_des - v_WCom);
  const Eigen::AngleAxisd e_R(target.quat_WB_des.normalized().toRotationMatrix() * R_WB.transpose());
  const Eigen::Vector3d e_w = e_R.angle() * e_R.axis();  // World-frame rotation error
  const Eigen::Vector3d wdot_des =
      P.kp_R.cwiseProduct(e_w) + P.kd_w.cwiseProduct(target.w_W_des - trunk.w_WB);
  const Eigen::Matrix3d I_W = R_WB * P.inertia_B.asDiagonal() * R_WB.transpose();
  Eigen::Matrix<double, 6, 1> b;
  b.head<3>() = P.mass * (a_des + Eigen::Vector3d(0, 0, P.gravity));
  b.tail<3>() = I_W * wdot_des;
  return b;
}

double BalanceController::upper_bound(double fz_upper) const {
  return std::isfinite(fz_upper) ? std::clamp(fz_upper, params_.fz_min, params_.fz_max)
                                 : params_.fz_max;
}

double BalanceController::lower_bound(double fz_lower, double upper) const {
  return std::isfinite(fz_lower) ? std::clamp(fz_lower, params_.fz_min, upper) : params_.fz_min;
}

const BalanceResult& BalanceController::update(const TrunkState& trunk,
                                               const BalanceTarget& target,
                                               const std::array<Eigen::Vector3d, kNumLegs>& p_WF,
                                               const std::array<bool, kNumLegs>& use) {
  std::array<double, kNumLegs> fz_upper;
  fz_upper.fill(params_.fz_max);
  return update(trunk, target, p_WF, use, fz_upper);
}

const BalanceResult& BalanceController::update(const TrunkState& trunk,
                                               const BalanceTarget& target,
                                               const std::array<Eigen::Vector3d, kNumLegs>& p_WF,
                                               const std::array<bool, kNumLegs>& use,
                                               const std::array<double, kNumLegs>& fz_upper) {
  std::array<double, kNumLegs> fz_lower;
  fz_lower.fill(params_.fz_min);
  return update(trunk, target, p_WF, use, fz_upper, fz_lower);
}

const BalanceResult& BalanceController::update(const TrunkState& trunk,
                                               const BalanceTarget& target,
                                               const std::array<Eigen::Vector3d, kNumLegs>& p_WF,
                                               const std::array<bool, kNumLegs>& use,
                                               const std::array<double, kNumLegs>& fz_upper,
                                               const std::array<double, kNumLegs>& fz_lower) {
  const auto& P = params_;
  BalanceResult& out = result_;
  for (auto& f : out.f_W) f.setZero();
  out.fallback = false;
  out.status = QpStatus::kOptimal;
  out.qp_iterations = 0;
  out.wrench_achieved.setZero();
  std::array<int, kNumLegs> legs{};
  int k = 0;
  for (int i = 0; i < kNumLegs; ++i)
    if (use[i]) legs[k++] = i;
  out.num_feet = k;

  bool finite = trunk.quat_WB.coeffs().allFinite() && trunk.p_WB.allFinite() &&
                trunk.v_WB.allFinite() && trunk.w_WB.allFinite() &&
                target.p_WCom_des.allFinite() && target.v_W_des.allFinite() &&
                target.quat_WB_des.coeffs().allFinite() && target.w_W_des.allFinite();
  for (int j = 0; j < k; ++j) finite = finite && p_WF[legs[j]].allFinite();
  if (!finite || trunk.quat_WB.norm() < 1e-9) {
    out.wrench_des.setZero();
    out.status = QpStatus::kInvalidInput;
    out.fallback = true;
    used_prev_.fill(false);
    return out;
  }
  out.wrench_des = desired_wrench(trunk, target);
  if (k == 0) {
    used_prev_.fill(false);
    return out;
  }

  const Eigen::Matrix3d R_WB = trunk.quat_WB.normalized().toRotationMatrix();
  const Eigen::Vector3d p_WCom = trunk.p_WB + R_WB * P.p_BCom;
  const int n = 3 * k;
  for (int j = 0; j < k; ++j) {
    A_.block<3, 3>(0, 3 * j).setIdentity();
    A_.block<3, 3>(3, 3 * j) = skew(p_WF[legs[j]] - p_WCom);
  }
  const auto A = A_.leftCols(n);
  const Eigen::Matrix<double, 6, 1>& b = out.wrench_des;
  const Eigen::Matrix<double, 6, 6> S = P.wrench_weights.asDiagonal();
  // Cost x^T (A^T S A + (alpha + beta) I) x - 2 (A^T S b + beta x_prev)^T x, halved for the
  // solver's 1/2 x^T H x + g^T x form (same minimizer).
  auto H = H_.topLeftCorner(n, n);
  H.noalias() = A.transpose() * S * A;
  H.diagonal().array() += P.alpha + P.beta;
  auto g = g_.head(n);
  g.noalias() = -(A.transpose() * (S * b));
  for (int j = 0; j < k; ++j)
    if (used_prev_[legs[j]]) g.segment<3>(3 * j) -= P.beta * f_prev_[legs[j]];

  auto C = C_.topLeftCorner(6 * k, n);
  C.setZero();
  auto c = c_.head(6 * k);
  for (int j = 0; j < k; ++j) {
    const int r = 6 * j, col = 3 * j;
    // mu fz - fx >= 0, mu fz + fx >= 0, mu fz - fy >= 0, mu fz + fy >= 0
    C(r + 0, col + 0) = -1; C(r + 0, col + 2) = P.mu;
    C(r + 1, col + 0) = 1;  C(r + 1, col + 2) = P.mu;
    C(r + 2, col + 1) = -1; C(r + 2, col + 2) = P.mu;
    C(r + 3, col + 1) = 1;  C(r + 3, col + 2) = P.mu;
    C(r + 4, col + 2) = 1;   // fz >= fz_min
    C(r + 5, col + 2) = -1;  // -fz >= -fz_max
    const double up = upper_bound(fz_upper[legs[j]]);
    c.segment<6>(r) << 0, 0, 0, 0, lower_bound(fz_lower[legs[j]], up), -up;
  }
  out.status = qp_.solve(H, g, E_.leftCols(n), e_, C, c);
  out.qp_iterations = qp_.iterations();
  const bool ok = out.status == QpStatus::kOptimal && qp_.x().allFinite();
  const double fz_fb = std::clamp(P.mass * P.gravity / k, P.fz_min, P.fz_max);
  used_prev_.fill(false);
  for (int j = 0; j < k; ++j) {
    const int i = legs[j];
    const double up = upper_bound(fz_upper[i]);
    const double fz_fb_i = std::clamp(fz_fb, lower_bound(fz_lower[i], up), up);
    out.f_W[i] = ok ? Eigen::Vector3d(qp_.x().segment<3>(3 * j)) : Eigen::Vector3d(0, 0, fz_fb_i);
    f_prev_[i] = out.f_W[i];
    used_prev_[i] = true;
    out.wrench_achieved += A.middleCols<3>(3 * j) * out.f_W[i];
  }
  out.fallback = !ok;
  return out;
}

}  // namespace footfall::control
