// DenseQp (Goldfarb-Idnani) against the KKT conditions, brute-force active-set enumeration,
// and infeasible / degenerate inputs. Tolerances are about 10x the largest residual measured
// over the random problems (printed by the tests).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include "footfall/control/qp.hpp"

namespace footfall::control {
namespace {

struct Problem {
  Eigen::MatrixXd H, Aeq, Ain;
  Eigen::VectorXd g, beq, bin;
};

// Strictly convex, strictly feasible (around a random x_f) problem.
Problem random_problem(std::mt19937_64& rng, int n, int meq, int min) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), pos(0.05, 1.0);
  auto rnd = [&](int r, int c) {
    Eigen::MatrixXd M(r, c);
    for (int i = 0; i < r; ++i)
      for (int j = 0; j < c; ++j) M(i, j) = u(rng);
    return M;
  };
  Problem p;
  const Eigen::MatrixXd M = rnd(n, n);
  p.H = M * M.transpose() + 0.1 * Eigen::MatrixXd::Identity(n, n);
  p.g = rnd(n, 1) * 5.0;
  const Eigen::VectorXd xf = rnd(n, 1);
  p.Aeq = rnd(meq, n);
  p.beq = p.Aeq * xf;
  p.Ain = rnd(min, n);
  p.bin = p.Ain * xf;
  for (int i = 0; i < min; ++i) p.bin[i] -= pos(rng);
  return p;
}

struct Kkt {
  double stationarity = 0, primal = 0, dual = 0, complementarity = 0;
};

Kkt kkt(const Problem& p, const DenseQp& qp) {
  const Eigen::VectorXd x = qp.x(), le = qp.lambda_eq(), li = qp.lambda_in();
  Kkt k;
  Eigen::VectorXd r = p.H * x + p.g;
  if (p.Aeq.rows() > 0) r -= p.Aeq.transpose() * le;
  if (p.Ain.rows() > 0) r -= p.Ain.transpose() * li;
  k.stationarity = r.lpNorm<Eigen::Infinity>();
  if (p.Aeq.rows() > 0) k.primal = (p.Aeq * x - p.beq).lpNorm<Eigen::Infinity>();
  if (p.Ain.rows() > 0) {
    const Eigen::VectorXd s = p.Ain * x - p.bin;
    k.primal = std::max(k.primal, std::max(0.0, -s.minCoeff()));
    k.dual = std::max(0.0, -li.minCoeff());
    k.complementarity = (li.array() * s.array()).abs().maxCoeff();
  }
  return k;
}

TEST(DenseQp, RandomProblemsSatisfyKkt) {
  std::mt19937_64 rng(12345);
  DenseQp qp(12, 6, 30);
  Kkt worst;
  int active_total = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const int n = 1 + static_cast<int>(rng() % 12);
    const int meq = static_cast<int>(rng() % (std::min(n, 6) + 1)) % n;  // < n
    const int min = static_cast<int>(rng() % 31);
    const Problem p = random_problem(rng, n, meq, min);
    ASSERT_EQ(qp.solve(p.H, p.g, p.Aeq, p.beq, p.Ain, p.bin), QpStatus::kOptimal) << trial;
    const Kkt k = kkt(p, qp);
    worst.stationarity = std::max(worst.stationarity, k.stationarity);
    worst.primal = std::max(worst.primal, k.primal);
    worst.dual = std::max(worst.dual, k.dual);
    worst.complementarity = std::max(worst.complementarity, k.complementarity);
    active_total += qp.num_active();
    EXPECT_NEAR(qp.objective(), 0.5 * qp.x().dot(p.H * qp.x()) + p.g.dot(qp.x()), 1e-9);
  }
  std::printf("KKT worst over 2000: stationarity %.2e primal %.2e dual %.2e compl %.2e; "
              "mean active %.2f\n",
              worst.stationarity, worst.primal, worst.dual, worst.complementarity,
              active_total / 2000.0);
  EXPECT_LT(worst.stationarity, 1e-12);
  EXPECT_LT(worst.primal, 1e-12);
  EXPECT_EQ(worst.dual, 0.0);  // multipliers are clamped at 0 (negative ones never returned)
  EXPECT_LT(worst.complementarity, 1e-12);
}

// Brute force: every subset of the inequalities as the active set (plus the equalities); the
// optimum is the lowest-objective KKT point that is primal and dual feasible.
Eigen::VectorXd brute_force(const Problem& p, double* best_obj) {
  const int n = static_cast<int>(p.H.rows()), meq = static_cast<int>(p.Aeq.rows()),
            min = static_cast<int>(p.Ain.rows());
  double best = std::numeric_limits<double>::infinity();
  Eigen::VectorXd xbest;
  for (int mask = 0; mask < (1 << min); ++mask) {
    std::vector<int> act;
    for (int j = 0; j < min; ++j)
      if (mask & (1 << j)) act.push_back(j);
    const int m = meq + static_cast<int>(act.size());
    if (m > n) continue;
    Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n + m, n + m);
    Eigen::VectorXd rhs(n + m);
    K.topLeftCorner(n, n) = p.H;
    rhs.head(n) = -p.g;
    for (int i = 0; i < meq; ++i) {
      K.block(n + i, 0, 1, n) = p.Aeq.row(i);
      K.block(0, n + i, n, 1) = -p.Aeq.row(i).transpose();
      rhs[n + i] = p.beq[i];
    }
    for (int a = 0; a < static_cast<int>(act.size()); ++a) {
      K.block(n + meq + a, 0, 1, n) = p.Ain.row(act[a]);
      K.block(0, n + meq + a, n, 1) = -p.Ain.row(act[a]).transpose();
      rhs[n + meq + a] = p.bin[act[a]];
    }
    Eigen::FullPivLU<Eigen::MatrixXd> lu(K);
    if (lu.rank() < n + m) continue;
    const Eigen::VectorXd sol = lu.solve(rhs);
    const Eigen::VectorXd x = sol.head(n);
    bool ok = true;
    for (int a = 0; a < static_cast<int>(act.size()); ++a) ok = ok && sol[n + meq + a] >= -1e-10;
    if (min > 0) ok = ok && (p.Ain * x - p.bin).minCoeff() >= -1e-10;
    if (!ok) continue;
    const double obj = 0.5 * x.dot(p.H * x) + p.g.dot(x);
    if (obj < best) {
      best = obj;
      xbest = x;
    }
  }
  *best_obj = best;
  return xbest;
}

TEST(DenseQp, MatchesBruteForceOnSmallProblems) {
  std::mt19937_64 rng(777);
  DenseQp qp(4, 2, 8);
  double worst = 0;
  for (int trial = 0; trial < 500; ++trial) {
    const int n = 1 + static_cast<int>(rng() % 4);
    const int meq = static_cast<int>(rng() % n) % 3;  // 0..min(n-1, 2)
    const int min = static_cast<int>(rng() % 9);
    const Problem p = random_problem(rng, n, meq, min);
    ASSERT_EQ(qp.solve(p.H, p.g, p.Aeq, p.beq, p.Ain, p.bin), QpStatus::kOptimal);
    double obj_bf = 0;
    const Eigen::VectorXd xbf = brute_force(p, &obj_bf);
    ASSERT_EQ(xbf.size(), n);
    worst = std::max(worst, (qp.x() - xbf).lpNorm<Eigen::Infinity>());
    EXPECT_NEAR(qp.objective(), obj_bf, 1e-9);
  }
  std::printf("max |x - x_bruteforce| over 500: %.2e\n", worst);
  EXPECT_LT(worst, 1e-12);
}

TEST(DenseQp, EqualityConstrained) {
  // min |x|^2 / 2 s.t. x0 + x1 + x2 = 3 -> x = (1, 1, 1), lambda = 1.
  DenseQp qp(3, 1, 0);
  const Eigen::MatrixXd H = Eigen::Matrix3d::Identity();
  const Eigen::VectorXd g = Eigen::Vector3d::Zero();
  Eigen::MatrixXd Aeq(1, 3);
  Aeq << 1, 1, 1;
  const Eigen::VectorXd beq = Eigen::VectorXd::Constant(1, 3.0);
  ASSERT_EQ(qp.solve(H, g, Aeq, beq, Eigen::MatrixXd(0, 3), Eigen::VectorXd(0)), QpStatus::kOptimal);
  EXPECT_LT((qp.x() - Eigen::Vector3d(1, 1, 1)).norm(), 1e-14);
  EXPECT_NEAR(qp.lambda_eq()[0], 1.0, 1e-14);
}

TEST(DenseQp, KnownSolutionWithBounds) {
  // min (x - 2)^2 + (y + 1)^2 s.t. x <= 1, y >= 0 -> (1, 0), multipliers 2 and 2.
  DenseQp qp(2, 0, 2);
  const Eigen::MatrixXd H = 2 * Eigen::Matrix2d::Identity();
  const Eigen::VectorXd g = Eigen::Vector2d(-4, 2);
  Eigen::MatrixXd A(2, 2);
  A << -1, 0, 0, 1;
  const Eigen::VectorXd b = Eigen::Vector2d(-1, 0);
  ASSERT_EQ(qp.solve(H, g, Eigen::MatrixXd(0, 2), Eigen::VectorXd(0), A, b), QpStatus::kOptimal);
  EXPECT_LT((qp.x() - Eigen::Vector2d(1, 0)).norm(), 1e-14);
  EXPECT_NEAR(qp.lambda_in()[0], 2.0, 1e-13);
  EXPECT_NEAR(qp.lambda_in()[1], 2.0, 1e-13);
}

TEST(DenseQp, DetectsInfeasibleInequalities) {
  DenseQp qp(3, 1, 6);
  const Eigen::MatrixXd H = Eigen::Matrix3d::Identity();
  const Eigen::VectorXd g = Eigen::Vector3d(1, 2, 3);
  // x0 >= 1 and -x0 >= 0 (x0 <= 0): empty.
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2, 3);
  A(0, 0) = 1;
  A(1, 0) = -1;
  const Eigen::VectorXd b = Eigen::Vector2d(1, 0);
  EXPECT_EQ(qp.solve(H, g, Eigen::MatrixXd(0, 3), Eigen::VectorXd(0), A, b), QpStatus::kInfeasible);
  // Three half-planes with empty intersection: x0 >= 1, x1 >= 1, -x0 - x1 >= -1.
  Eigen::MatrixXd A3(3, 3);
  A3 << 1, 0, 0, 0, 1, 0, -1, -1, 0;
  const Eigen::VectorXd b3 = Eigen::Vector3d(1, 1, -1);
  EXPECT_EQ(qp.solve(H, g, Eigen::MatrixXd(0, 3), Eigen::VectorXd(0), A3, b3), QpStatus::kInfeasible);
  // Equality against an inequality: x0 = 2, x0 <= 1.
  Eigen::MatrixXd E = Eigen::MatrixXd::Zero(1, 3);
  E(0, 0) = 1;
  Eigen::MatrixXd A1 = Eigen::MatrixXd::Zero(1, 3);
  A1(0, 0) = -1;
  EXPECT_EQ(qp.solve(H, g, E, Eigen::VectorXd::Constant(1, 2.0), A1, Eigen::VectorXd::Constant(1, -1.0)),
            QpStatus::kInfeasible);
}

TEST(DenseQp, DependentEqualitiesAreReported) {
  DenseQp qp(2, 2, 0);
  Eigen::MatrixXd E(2, 2);
  E << 1, 1, 2, 2;
  EXPECT_EQ(qp.solve(Eigen::Matrix2d::Identity(), Eigen::Vector2d::Zero(), E, Eigen::Vector2d(1, 3),
                     Eigen::MatrixXd(0, 2), Eigen::VectorXd(0)),
            QpStatus::kInfeasible);
}

TEST(DenseQp, RejectsNonConvexAndBadInput) {
  DenseQp qp(2, 0, 1);
  Eigen::Matrix2d H;
  H << 1, 0, 0, -1;
  const Eigen::MatrixXd A0(0, 2);
  const Eigen::VectorXd b0(0);
  EXPECT_EQ(qp.solve(H, Eigen::Vector2d::Zero(), A0, b0, A0, b0), QpStatus::kNotConvex);
  EXPECT_EQ(qp.solve(Eigen::Matrix2d::Zero(), Eigen::Vector2d::Zero(), A0, b0, A0, b0),
            QpStatus::kNotConvex);
  Eigen::Vector2d gnan(std::numeric_limits<double>::quiet_NaN(), 0);
  EXPECT_EQ(qp.solve(Eigen::Matrix2d::Identity(), gnan, A0, b0, A0, b0), QpStatus::kInvalidInput);
  EXPECT_EQ(qp.solve(Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), Eigen::MatrixXd(0, 3),
                     b0, Eigen::MatrixXd(0, 3), b0),
            QpStatus::kInvalidInput);  // beyond capacity
  EXPECT_THROW(DenseQp(0, 0, 0), std::invalid_argument);
}

TEST(DenseQp, RedundantAndDegenerateConstraints) {
  // The same constraint three times, and one implied by it: solution and KKT still hold.
  DenseQp qp(2, 0, 4);
  const Eigen::MatrixXd H = Eigen::Matrix2d::Identity();
  const Eigen::VectorXd g = Eigen::Vector2d(1, 1);  // unconstrained min (-1, -1)
  Eigen::MatrixXd A(4, 2);
  A << 1, 0, 1, 0, 1, 0, 2, 0;
  const Eigen::VectorXd b = Eigen::Vector4d(0, 0, 0, 0);
  ASSERT_EQ(qp.solve(H, g, Eigen::MatrixXd(0, 2), Eigen::VectorXd(0), A, b), QpStatus::kOptimal);
  EXPECT_NEAR(qp.x()[0], 0.0, 1e-14);
  EXPECT_NEAR(qp.x()[1], -1.0, 1e-14);
  const Eigen::VectorXd r = H * qp.x() + g - A.transpose() * qp.lambda_in();
  EXPECT_LT(r.norm(), 1e-13);
}

}  // namespace
}  // namespace footfall::control
