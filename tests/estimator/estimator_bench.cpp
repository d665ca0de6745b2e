// Cost of one estimator tick for 4 legs (observer + force mapping + fusion + hysteresis +
// FSM), nu = 18, dynamics terms precomputed. Target: <= 2 us per update.
//   estimator_bench --benchmark_filter=EstimatorUpdate
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "footfall/estimator/estimator.hpp"
#include "test_support.hpp"

namespace fe = footfall::estimator;

namespace {

constexpr double kDt = 1e-3;
constexpr int kSamples = 1000;  // one 1 s trot cycle, replayed

struct Stream {
  std::vector<fe::DynamicsTerms> dyn;
  std::vector<std::array<bool, 4>> s_phi;
  std::vector<std::array<double, 4>> phi;
};

// Trot, period 0.5 s, half stance: FR+RL and FL+RR alternate; stance feet carry ~110 N.
const Stream& stream() {
  static const Stream s = [] {
    Stream out;
    fe::testing::FakeQuadruped robot(kDt);
    for (int k = 0; k < kSamples; ++k) {
      const double cyc = std::fmod(k * kDt, 0.5) / 0.5;
      std::array<bool, 4> sp{};
      std::array<double, 4> ph{};
      std::array<Eigen::Vector3d, 4> f_W{};
      for (int i = 0; i < 4; ++i) {
        const double c = std::fmod(cyc + ((i == 0 || i == 3) ? 0.0 : 0.5), 1.0);
        sp[i] = c < 0.5;
        ph[i] = sp[i] ? c / 0.5 : (c - 0.5) / 0.5;
        f_W[i] = sp[i] ? Eigen::Vector3d(3.0, -2.0, 110.0) : Eigen::Vector3d::Zero();
      }
      Eigen::VectorXd Stau(18);
      for (int j = 0; j < 18; ++j) Stau[j] = 5.0 * std::sin(0.02 * k + j);
      // Move the leg Jacobians a little so the solves see changing matrices.
      for (int i = 0; i < 4; ++i) {
        robot.terms().J_leg[i] =
            fe::testing::leg_jacobian(0.05, -0.8 + 0.2 * std::sin(0.01 * k + i),
                                      1.6 + 0.3 * std::cos(0.01 * k), i % 2 ? 1.0 : -1.0);
        robot.terms().p_WF[i].z() = sp[i] ? 0.0 : 0.06 * std::sin(std::numbers::pi * ph[i]);
      }
      out.dyn.push_back(robot.step(Stau, f_W));
      out.s_phi.push_back(sp);
      out.phi.push_back(ph);
    }
    return out;
  }();
  return s;
}

void BM_EstimatorUpdate(benchmark::State& state) {
  const Stream& s = stream();
  fe::EstimatorParams params;
  params.observer.kind = static_cast<fe::ObserverKind>(state.range(0));
  fe::Estimator est(params);
  int k = 0;
  double t = 0.0;
  for (auto _ : state) {
    const auto& out = est.update(t, s.dyn[k], s.s_phi[k], s.phi[k]);
    benchmark::DoNotOptimize(&out);
    t += kDt;
    if (++k == kSamples) k = 0;
  }
  state.SetLabel(std::string(fe::observer_kind_name(params.observer.kind)) +
                 " observer, 4 legs, nu=18; target <= 2000 ns");
  state.counters["updates_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_EstimatorUpdate)->Arg(1)->Arg(0)->Arg(2);

// The parts, for where the time goes.
void BM_ObserverOnly(benchmark::State& state) {
  const Stream& s = stream();
  fe::MomentumObserver obs(fe::ObserverParams{}, 18);
  int k = 0;
  for (auto _ : state) {
    const auto& d = s.dyn[k];
    benchmark::DoNotOptimize(obs.update(d.p, d.CTu, d.g, d.Stau).data());
    if (++k == kSamples) k = 0;
  }
}
BENCHMARK(BM_ObserverOnly);

void BM_ForceMapFourLegs(benchmark::State& state) {
  const Stream& s = stream();
  const fe::FootForceMapper mapper;
  int k = 0;
  for (auto _ : state) {
    const auto& d = s.dyn[k];
    for (int i = 0; i < 4; ++i) {
      const fe::FootForce ff = mapper.map(d.J_leg[i], d.p.segment<3>(fe::leg_dof_start(i)));
      benchmark::DoNotOptimize(ff);
    }
    if (++k == kSamples) k = 0;
  }
}
BENCHMARK(BM_ForceMapFourLegs);

void BM_FusionFourLegs(benchmark::State& state) {
  const Stream& s = stream();
  const fe::ContactFusion fusion;
  int k = 0;
  for (auto _ : state) {
    for (int i = 0; i < 4; ++i) {
      const auto pc = fusion.evaluate(s.s_phi[k][i], s.phi[k][i], s.dyn[k].p_WF[i].z(),
                                      20.0 + 0.1 * k);
      benchmark::DoNotOptimize(pc);
    }
    if (++k == kSamples) k = 0;
  }
}
BENCHMARK(BM_FusionFourLegs);

void BM_FsmFourLegs(benchmark::State& state) {
  const Stream& s = stream();
  fe::EventFsm fsm;
  int k = 0;
  double t = 0.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(fsm.update(t, s.s_phi[k], s.s_phi[(k + 3) % kSamples]));
    t += kDt;
    if (++k == kSamples) k = 0;
  }
}
BENCHMARK(BM_FsmFourLegs);

void BM_ObserverBankThreeObservers(benchmark::State& state) {
  const Stream& s = stream();
  fe::ObserverBank bank(15.0, kDt, 18);
  int k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(bank.update(s.dyn[k]));
    if (++k == kSamples) k = 0;
  }
}
BENCHMARK(BM_ObserverBankThreeObservers);

}  // namespace

BENCHMARK_MAIN();
