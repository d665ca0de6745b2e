// Small dense strictly convex QP solver (Goldfarb-Idnani dual active-set method, 1983):
//
//   minimize    1/2 x^T H x + g^T x
//   subject to  A_eq x  = b_eq          (n_eq rows)
//               A_in x >= b_in          (n_in rows)
//
// with H symmetric positive definite (n x n). Optimality (KKT) at the returned x:
//   H x + g = A_eq^T lambda_eq + A_in^T lambda_in,  lambda_in >= 0,
//   lambda_in_j (A_in x - b_in)_j = 0.
//
// Why our own: Debian 12 packages no C/C++ QP library that fits (no OSQP, qpOASES, proxsuite,
// eiquadprog or quadprog for C++; only R's quadprog). The balance QP is tiny (at most 12
// variables and 24 inequalities) and strictly convex, which is exactly the case the dual
// method is made for: it starts from the unconstrained minimum (no feasible start point
// needed), adds the most violated constraint at a time, keeps H^{-1} factored as J J^T with
// J = L^{-T} (Cholesky L), and updates a QR-like factor of the active normals with Givens
// rotations. It detects infeasibility exactly (no step can reduce a violated constraint).
//
// Workspace sized once at construction; solve() does not allocate (problem sizes up to the
// capacities). Not thread-safe per instance; one instance per controller.
#pragma once

#include <Eigen/Core>
#include <string_view>

namespace footfall::control {

enum class QpStatus {
  kOptimal = 0,
  kInfeasible = 1,    // the constraints admit no point (or equalities are dependent/inconsistent)
  kNotConvex = 2,     // H is not (numerically) positive definite
  kMaxIterations = 3,
  kInvalidInput = 4,  // sizes beyond the capacity or non-finite data
};
std::string_view qp_status_name(QpStatus status);

class DenseQp {
 public:
  DenseQp(int max_vars, int max_eq, int max_ineq);  // capacities, >= 0 (max_vars >= 1)

  // Sizes come from the arguments: n = H.rows(); A_eq is n_eq x n, A_in is n_in x n (either may
  // have zero rows). Only the lower triangle of H is read.
  QpStatus solve(const Eigen::Ref<const Eigen::MatrixXd>& H,
                 const Eigen::Ref<const Eigen::VectorXd>& g,
                 const Eigen::Ref<const Eigen::MatrixXd>& A_eq,
                 const Eigen::Ref<const Eigen::VectorXd>& b_eq,
                 const Eigen::Ref<const Eigen::MatrixXd>& A_in,
                 const Eigen::Ref<const Eigen::VectorXd>& b_in);

  // Results of the last solve (x and multipliers valid for kOptimal; otherwise the last
  // iterate, which need not be feasible).
  auto x() const { return x_.head(n_); }
  auto lambda_eq() const { return lambda_eq_.head(n_eq_); }
  auto lambda_in() const { return lambda_in_.head(n_in_); }
  double objective() const { return objective_; }
  int iterations() const { return iterations_; }
  int num_active() const { return q_; }
  QpStatus status() const { return status_; }

  int max_vars() const { return static_cast<int>(x_.size()); }
  int max_eq() const { return static_cast<int>(lambda_eq_.size()); }
  int max_ineq() const { return static_cast<int>(lambda_in_.size()); }

  // Constraint tolerance (violation threshold, scaled by the row norm) [same units as b].
  void set_feasibility_tolerance(double tol) { feas_tol_ = tol; }
  void set_max_iterations(int iters) { max_iter_ = iters; }

 private:
  void add_to_active(int q);    // factor update after d = J^T n_p, new column q of R
  void drop_from_active(int k); // remove active constraint at position k
  void compute_directions(const Eigen::Ref<const Eigen::VectorXd>& n_p);

  int n_ = 0, n_eq_ = 0, n_in_ = 0, q_ = 0;
  Eigen::MatrixXd J_, R_;
  Eigen::VectorXd x_, d_, z_, r_, u_, np_;
  Eigen::VectorXi active_;   // constraint id per active slot: eq i -> i, ineq j -> n_eq + j
  Eigen::Matrix<bool, Eigen::Dynamic, 1> is_active_;  // per inequality
  Eigen::VectorXd lambda_eq_, lambda_in_;
  double objective_ = 0;
  int iterations_ = 0;
  QpStatus status_ = QpStatus::kInvalidInput;
  double feas_tol_ = 1e-9;
  int max_iter_ = 0;  // 0: 10 (n + n_eq + n_in) + 20
};

}  // namespace footfall::control
