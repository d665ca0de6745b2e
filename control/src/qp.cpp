#include "footfall/control/qp.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace footfall::control {

std::string_view qp_status_name(QpStatus status) {
  switch (status) {
    case QpStatus::kOptimal: return "optimal";
    case QpStatus::kInfeasible: return "infeasible";
    case QpStatus::kNotConvex: return "not convex";
    case QpStatus::kMaxIterations: return "max iterations";
    case QpStatus::kInvalidInput: return "invalid input";
  }
  return "?";
}

DenseQp::DenseQp(int max_vars, int max_eq, int max_ineq) {
  if (max_vars < 1 || max_eq < 0 || max_ineq < 0)
    throw std::invalid_argument("DenseQp: capacities must be max_vars >= 1, max_eq >= 0, "
                                "max_ineq >= 0");
  const int n = max_vars, m = max_eq + max_ineq;
  J_.setZero(n, n);
  R_.setZero(n, n);
  x_.setZero(n);
  d_.setZero(n);
  z_.setZero(n);
  r_.setZero(n);
  u_.setZero(n + 1);
  np_.setZero(n);
  active_.setZero(std::max(n, 1));
  is_active_.setConstant(std::max(max_ineq, 1), false);
  lambda_eq_.setZero(max_eq);
  lambda_in_.setZero(max_ineq);
  (void)m;
}

// Givens rotation that maps (a, b) to (h, 0) with h = hypot(a, b) >= 0.
namespace {
struct Givens {
  double c = 1, s = 0, h = 0;
};
Givens make_givens(double a, double b) {
  Givens g;
  g.h = std::hypot(a, b);
  if (g.h > 0) {
    g.c = a / g.h;
    g.s = b / g.h;
  }
  return g;
}
}  // namespace

void DenseQp::compute_directions(const Eigen::Ref<const Eigen::VectorXd>& n_p) {
  const int n = n_, q = q_;
  auto J = J_.topLeftCorner(n, n);
  d_.head(n).noalias() = J.transpose() * n_p;
  // Primal direction z = J2 d2 (J2 = columns q.. of J span the null space of the active normals
  // in the H metric); dual direction r = R^{-1} d1.
  z_.head(n).noalias() = J.rightCols(n - q) * d_.segment(q, n - q);
  for (int i = q - 1; i >= 0; --i) {
    double s = d_[i];
    for (int k = i + 1; k < q; ++k) s -= R_(i, k) * r_[k];
    r_[i] = s / R_(i, i);
  }
}

void DenseQp::add_to_active(int q) {
  // Rotate d(q..n-1) into d(q) (columns of J rotated alike, so d = J^T n_p stays true), then
  // d(0..q) is the new column of R.
  const int n = n_;
  for (int j = n - 1; j > q; --j) {
    const Givens G = make_givens(d_[j - 1], d_[j]);
    if (G.h == 0) continue;
    d_[j - 1] = G.h;
    d_[j] = 0;
    for (int k = 0; k < n; ++k) {
      const double a = J_(k, j - 1), b = J_(k, j);
      J_(k, j - 1) = G.c * a + G.s * b;
      J_(k, j) = -G.s * a + G.c * b;
    }
  }
  for (int i = 0; i <= q; ++i) R_(i, q) = d_[i];
}

void DenseQp::drop_from_active(int k) {
  const int n = n_;
  const int q = q_;
  const int id = active_[k];
  if (id >= n_eq_) is_active_[id - n_eq_] = false;
  for (int j = k; j < q - 1; ++j) {
    active_[j] = active_[j + 1];
    u_[j] = u_[j + 1];
    for (int i = 0; i <= j + 1; ++i) R_(i, j) = R_(i, j + 1);
  }
  u_[q - 1] = u_[q];  // the multiplier of the constraint being added rides in slot q
  // R is now upper Hessenberg in columns k..q-2: restore the triangle with row rotations
  // (and the matching column rotations of J).
  for (int j = k; j < q - 1; ++j) {
    const Givens G = make_givens(R_(j, j), R_(j + 1, j));
    if (G.h == 0) continue;
    R_(j, j) = G.h;
    R_(j + 1, j) = 0;
    for (int c = j + 1; c < q - 1; ++c) {
      const double a = R_(j, c), b = R_(j + 1, c);
      R_(j, c) = G.c * a + G.s * b;
      R_(j + 1, c) = -G.s * a + G.c * b;
    }
    for (int i = 0; i < n; ++i) {
      const double a = J_(i, j), b = J_(i, j + 1);
      J_(i, j) = G.c * a + G.s * b;
      J_(i, j + 1) = -G.s * a + G.c * b;
    }
  }
  q_ = q - 1;
}

QpStatus DenseQp::solve(const Eigen::Ref<const Eigen::MatrixXd>& H,
                        const Eigen::Ref<const Eigen::VectorXd>& g,
                        const Eigen::Ref<const Eigen::MatrixXd>& A_eq,
                        const Eigen::Ref<const Eigen::VectorXd>& b_eq,
                        const Eigen::Ref<const Eigen::MatrixXd>& A_in,
                        const Eigen::Ref<const Eigen::VectorXd>& b_in) {
  const int n = static_cast<int>(H.rows());
  const int meq = static_cast<int>(A_eq.rows());
  const int min = static_cast<int>(A_in.rows());
  iterations_ = 0;
  q_ = 0;
  objective_ = std::numeric_limits<double>::quiet_NaN();
  n_ = std::clamp(n, 0, max_vars());
  n_eq_ = std::clamp(meq, 0, max_eq());
  n_in_ = std::clamp(min, 0, max_ineq());
  auto fail = [this](QpStatus s) { return status_ = s; };
  if (n < 1 || n > max_vars() || meq > max_eq() || min > max_ineq() || H.cols() != n ||
      g.size() != n || (meq > 0 && A_eq.cols() != n) || b_eq.size() != meq ||
      (min > 0 && A_in.cols() != n) || b_in.size() != min || meq > n)
    return fail(QpStatus::kInvalidInput);
  if (!H.allFinite() || !g.allFinite() || !A_eq.allFinite() || !b_eq.allFinite() ||
      !A_in.allFinite() || !b_in.allFinite())
    return fail(QpStatus::kInvalidInput);
  lambda_eq_.head(meq).setZero();
  lambda_in_.head(min).setZero();
  is_active_.head(std::max(min, 0)).setConstant(false);

  // Cholesky H = L L^T (L in R_'s storage for now), then J = L^{-T} (upper triangular).
  auto L = R_.topLeftCorner(n, n);
  L.setZero();
  double hmax = 0;
  for (int i = 0; i < n; ++i) hmax = std::max(hmax, std::abs(H(i, i)));
  for (int j = 0; j < n; ++j) {
    double s = H(j, j);
    for (int k = 0; k < j; ++k) s -= L(j, k) * L(j, k);
    if (!(s > 1e-14 * hmax) || hmax == 0) return fail(QpStatus::kNotConvex);
    L(j, j) = std::sqrt(s);
    for (int i = j + 1; i < n; ++i) {
      double t = H(i, j);
      for (int k = 0; k < j; ++k) t -= L(i, k) * L(j, k);
      L(i, j) = t / L(j, j);
    }
  }
  auto J = J_.topLeftCorner(n, n);
  J.setZero();
  for (int c = 0; c < n; ++c) {
    for (int i = c; i >= 0; --i) {  // solve L^T j = e_c; j_i = 0 for i > c
      double s = (i == c) ? 1.0 : 0.0;
      for (int k = i + 1; k <= c; ++k) s -= L(k, i) * J(k, c);
      J(i, c) = s / L(i, i);
    }
  }
  L.setZero();

  // Unconstrained minimum x = -H^{-1} g = -J J^T g.
  d_.head(n).noalias() = J.transpose() * g;
  x_.head(n).noalias() = -J * d_.head(n);

  const int max_iter = max_iter_ > 0 ? max_iter_ : 10 * (n + meq + min) + 20;
  auto row_norm = [](const auto& row) { return std::max(row.norm(), 1e-300); };

  // Equality constraints: added first, never dropped; their multipliers have either sign.
  for (int i = 0; i < meq; ++i) {
    np_.head(n) = A_eq.row(i).transpose();
    compute_directions(np_.head(n));
    const double d2 = d_.segment(q_, n - q_).squaredNorm();
    if (!(d2 > 1e-20 * d_.head(n).squaredNorm()) || d2 == 0) return fail(QpStatus::kInfeasible);
    const double t = -(np_.head(n).dot(x_.head(n)) - b_eq[i]) / d2;
    x_.head(n) += t * z_.head(n);
    u_.head(q_) -= t * r_.head(q_);
    u_[q_] = t;
    add_to_active(q_);
    active_[q_] = i;
    ++q_;
  }

  // Main loop: add the most violated inequality (scaled by its row norm) until none is left.
  for (;;) {
    if (++iterations_ > max_iter) return fail(QpStatus::kMaxIterations);
    int p = -1;
    double worst = 0;
    for (int j = 0; j < min; ++j) {
      if (is_active_[j]) continue;
      const double nrm = row_norm(A_in.row(j));
      const double s = (A_in.row(j).dot(x_.head(n)) - b_in[j]) / nrm;
      const double tol = feas_tol_ * (1.0 + std::abs(b_in[j]) / nrm);
      if (s < -tol && s < worst) {
        worst = s;
        p = j;
      }
    }
    if (p < 0) break;
    np_.head(n) = A_in.row(p).transpose();
    u_[q_] = 0;  // multiplier of p while it is being added
    for (;;) {
      if (++iterations_ > max_iter) return fail(QpStatus::kMaxIterations);
      compute_directions(np_.head(n));
      // Partial (dual) step: largest t keeping the active inequality multipliers >= 0.
      double t1 = std::numeric_limits<double>::infinity();
      int l = -1;
      double rmax = 0;
      for (int k = 0; k < q_; ++k) rmax = std::max(rmax, std::abs(r_[k]));
      for (int k = meq; k < q_; ++k) {
        if (r_[k] > 1e-12 * std::max(1.0, rmax)) {
          const double t = u_[k] / r_[k];
          if (t < t1) {
            t1 = t;
            l = k;
          }
        }
      }
      // Full (primal) step: makes constraint p active; z . n_p = |d2|^2.
      const double d2 = d_.segment(q_, n - q_).squaredNorm();
      double t2 = std::numeric_limits<double>::infinity();
      if (d2 > 1e-20 * d_.head(n).squaredNorm() && d2 > 0)
        t2 = -(np_.head(n).dot(x_.head(n)) - b_in[p]) / d2;
      const double t = std::min(t1, t2);
      if (!std::isfinite(t)) return fail(QpStatus::kInfeasible);  // no way to satisfy p
      if (std::isfinite(t2)) x_.head(n) += t * z_.head(n);
      u_.head(q_) -= t * r_.head(q_);
      u_[q_] += t;
      if (t == t2) {
        const double up = u_[q_];
        add_to_active(q_);
        active_[q_] = meq + p;
        u_[q_] = up;
        is_active_[p] = true;
        ++q_;
        break;
      }
      drop_from_active(l);  // shifts u_[q] (p's multiplier) down with it
    }
  }

  for (int k = 0; k < q_; ++k) {
    const int id = active_[k];
    if (id < meq) lambda_eq_[id] = u_[k];
    else lambda_in_[id - meq] = std::max(u_[k], 0.0);
  }
  // Objective 1/2 x^T H x + g^T x from the lower triangle of H.
  double quad = 0;
  for (int j = 0; j < n; ++j) {
    quad += 0.5 * H(j, j) * x_[j] * x_[j];
    for (int i = j + 1; i < n; ++i) quad += H(i, j) * x_[i] * x_[j];
  }
  objective_ = quad + g.dot(x_.head(n));
  return status_ = QpStatus::kOptimal;
}

}  // namespace footfall::control
