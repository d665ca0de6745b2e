// Per-tick cost of the estimator's dynamics terms (p = M u, C^T u, g, S^T tau, 3x3 leg
// Jacobians, foot positions) on the Cheetah 3 model at a trotting-like state, by the Eigen
// recursive Newton-Euler of rigid_body_terms.hpp. Target: at most 15 us per tick.
#include <benchmark/benchmark.h>

#include "footfall/model/plant.hpp"
#include "footfall/model/robot_description.hpp"

namespace fm = footfall::model;

namespace {

void BM_EstimatorTerms(benchmark::State& state) {
  const fm::RobotModel model(fm::load_quadruped(fm::embedded_cheetah3_urdf()));
  fm::EstimatorTermsEvaluator eval(model);
  Eigen::VectorXd joints(12), rates(12);
  for (int leg = 0; leg < 4; ++leg) {
    joints.segment<3>(3 * leg) << 0.05 * leg, -0.8 + 0.1 * leg, 1.6 - 0.05 * leg;
    rates.segment<3>(3 * leg) << 0.5, 3.0 - leg, -4.0 + leg;
  }
  const Eigen::VectorXd q = model.make_q(
      Eigen::Quaterniond(Eigen::AngleAxisd(0.03, Eigen::Vector3d(1, 2, 3).normalized())),
      Eigen::Vector3d(0.1, 0, 0.48), joints);
  Eigen::VectorXd u = model.make_u(Eigen::Vector3d(0.1, -0.2, 0.05), Eigen::Vector3d(0.3, 0, 0.02), rates);
  const Eigen::VectorXd tau = Eigen::VectorXd::LinSpaced(12, -20, 20);
  footfall::estimator::DynamicsTerms terms;
  eval.compute(q, u, tau, terms);
  double flip = 1e-9;
  for (auto _ : state) {
    u[6] += flip;  // a new state every tick (no cached stage can be reused)
    flip = -flip;
    eval.compute(q, u, tau, terms);
    benchmark::DoNotOptimize(terms.CTu.data());
  }
}
BENCHMARK(BM_EstimatorTerms)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
