// The plant's right-hand side and its 1 ms sample with Simbody's RHS (arg 0, the default) and
// the Eigen one (arg 1, IntegratorConfig::rhs = kEigen), Cheetah 3 with exact rotors, actuator
// model, joint friction and limits, standing on flat ground under joint PD:
//  - BM_Rhs: one Plant::state_derivative at a standing state with every foot loaded;
//  - BM_Sample: one set_joint_torques + advance_to(t + 1 ms) of the joint-PD stand (CVODE's
//    steps, right-hand sides, Jacobians and LU factorizations, the sample's Simbody State).
#include <benchmark/benchmark.h>

#include <memory>

#include "footfall/model/plant.hpp"
#include "footfall/model/robot_description.hpp"
#include "footfall/model/terrain.hpp"

namespace fm = footfall::model;

namespace {

struct Setup {
  std::shared_ptr<const fm::Terrain> terrain =
      std::make_shared<fm::FlatTerrain>(fm::FlatParams{0.0});
  fm::ContactParams contact;
  std::unique_ptr<fm::RobotModel> model;
  Eigen::VectorXd q0;
  Setup() {
    fm::ModelOptions options;
    options.joint_friction = true;
    model = std::make_unique<fm::RobotModel>(fm::load_quadruped(fm::embedded_cheetah3_urdf()),
                                             options, terrain, contact);
    q0 = model->standing_q(Eigen::Vector3d(0, -0.8, 1.6), *terrain, 1e-3);
  }
};

const Setup& setup() {
  static const Setup s;
  return s;
}

fm::IntegratorConfig config(const benchmark::State& state) {
  fm::IntegratorConfig c;
  c.rhs = state.range(0) ? fm::IntegratorConfig::Rhs::kEigen : fm::IntegratorConfig::Rhs::kSimbody;
  return c;
}

Eigen::VectorXd pd(const fm::RobotModel& m, const fm::Plant& p) {
  Eigen::VectorXd ref(fm::kNumJoints);
  for (int leg = 0; leg < fm::kNumLegs; ++leg) ref.segment<3>(3 * leg) << 0, -0.8, 1.6;
  return 300.0 * (ref - m.joint_angles(p.q())) - 8.0 * m.joint_rates(p.u());
}

void BM_Rhs(benchmark::State& state) {
  const Setup& s = setup();
  fm::Plant plant(*s.model, s.q0, Eigen::VectorXd::Zero(s.model->nu()), config(state));
  for (int i = 0; i < 500; ++i) {  // settle onto the feet
    plant.set_joint_torques(pd(*s.model, plant));
    plant.advance_to(plant.time() + 1e-3);
  }
  Eigen::VectorXd y(s.model->nq() + s.model->nu());
  y << plant.q(), plant.u();
  for (auto _ : state) benchmark::DoNotOptimize(plant.state_derivative(y));
}
BENCHMARK(BM_Rhs)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

void BM_Sample(benchmark::State& state) {
  const Setup& s = setup();
  fm::Plant plant(*s.model, s.q0, Eigen::VectorXd::Zero(s.model->nu()), config(state));
  for (auto _ : state) {
    plant.set_joint_torques(pd(*s.model, plant));
    plant.advance_to(plant.time() + 1e-3);
  }
  const fm::IntegratorStats st = plant.stats();
  const auto n = double(state.iterations());
  state.counters["steps_per_sample"] = double(st.steps) / n;
  state.counters["rhs_per_sample"] = double(st.rhs_evals) / n;
  state.counters["jac_per_sample"] = double(st.jac_evals) / n;
}
BENCHMARK(BM_Sample)->Arg(0)->Arg(1)->Iterations(3000)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
