// What bounds one doStep of the plant FMU (footfall_plant_fmi3.fmu through footfall's importer):
//   BM_ExtremeDoStep/N   in-range extremes - contact.stiffness 1e8, every integrator tolerance
//                        1e-12, gravity 100, slip_velocity 1e-6, the feet on the ground
//                        (initial_clearance 0), zero torques - with integrator.max_steps = N,
//                        stepped (h = 1 ms) until a doStep fails or 100 samples (3 repetitions,
//                        up to ~20 s each): the Time column is the longest doStep's wall time
//                        (counters: failed runs, samples done). CVODE gives up after N steps in
//                        one doStep (CV_TOO_MUCH_WORK), so N bounds a doStep's time.
//   BM_Work/variant      200 samples of the stand under a joint PD with the Jacobian / LU
//                        settings of the fuzz harness's cost model (fmi_fuzz_model.hpp): 0 the
//                        defaults, 1 integrator.analytic_jacobian off, 2 integrator.jac_max_steps
//                        and integrator.lsetup_max_steps 1, 3 both, 4 integrator.max_step 1e-4.
//   build/tests/fmu/plant_dostep_bench [--benchmark_repetitions=5]
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "bench_main.hpp"
#include "footfall/fmu/importer.hpp"

namespace {

namespace ffmu = footfall::fmu;
constexpr int kExtremeSamples = 100;
using Settings = std::vector<std::pair<std::string, double>>;

std::unique_ptr<ffmu::FmuInstance> start(const std::shared_ptr<const ffmu::Fmu>& fmu,
                                         const Settings& settings) {
  auto inst = std::make_unique<ffmu::FmuInstance>(fmu, "bench", [](const ffmu::LogRecord&) {});
  inst->check(inst->enter_initialization(0.0), "enter_initialization");
  for (const auto& [name, value] : settings) {
    const std::uint32_t vr = inst->vr(name);
    const std::string type = inst->fmu().description().find(name)->type;
    if (type == "Float64") {
      inst->check(inst->set_float64(&vr, 1, &value, 1), name);
    } else if (type == "Boolean") {
      const bool b = value != 0.0;
      inst->check(inst->set_bool(&vr, 1, &b, 1), name);
    } else {
      const auto i = static_cast<std::int32_t>(value);
      inst->check(inst->set_int32(&vr, 1, &i, 1), name);
    }
  }
  inst->check(inst->exit_initialization(), "exit_initialization");
  return inst;
}

std::shared_ptr<const ffmu::Fmu> plant_fmu() {
  static const auto fmu = std::make_shared<const ffmu::Fmu>(FOOTFALL_PLANT_FMU3_PATH);
  return fmu;
}

void BM_ExtremeDoStep(benchmark::State& state) {
  Settings s = {{"contact.stiffness", 1e8},   {"integrator.rtol", 1e-12},
                {"integrator.atol_q", 1e-12}, {"integrator.atol_u", 1e-12},
                {"initial_clearance", 0.0},   {"gravity", 100.0},
                {"contact.slip_velocity", 1e-6}, {"integrator.max_steps", 0.0}};
  s.back().second = static_cast<double>(state.range(0));
  double failed = 0, samples = 0;
  for (auto _ : state) {
    auto inst = start(plant_fmu(), s);
    double worst = 0;
    int k = 0;
    for (; k < kExtremeSamples; ++k) {  // zero torques: the robot sinks onto its feet
      const auto t0 = std::chrono::steady_clock::now();
      const int status = inst->do_step(k * 1e-3, 1e-3);
      const std::chrono::duration<double> dt = std::chrono::steady_clock::now() - t0;
      worst = std::max(worst, dt.count());
      if (status != ffmu::kFmiOk) {
        failed += 1;
        break;
      }
    }
    samples += k;
    state.SetIterationTime(worst);
  }
  state.counters["failed"] = failed / static_cast<double>(state.iterations());
  state.counters["samples"] = samples / static_cast<double>(state.iterations());
}

constexpr int kSamples = 200;
void BM_Work(benchmark::State& state) {
  const std::vector<Settings> variants = {
      {},
      {{"integrator.analytic_jacobian", 0}},
      {{"integrator.jac_max_steps", 1}, {"integrator.lsetup_max_steps", 1}},
      {{"integrator.analytic_jacobian", 0},
       {"integrator.jac_max_steps", 1},
       {"integrator.lsetup_max_steps", 1}},
      {{"integrator.max_step", 1e-4}},
  };
  const Settings& s = variants[static_cast<std::size_t>(state.range(0))];
  for (auto _ : state) {
    state.PauseTiming();
    auto inst = start(plant_fmu(), s);
    const std::uint32_t tau_vr = inst->vr("tau_joint"), q_vr = inst->vr("q_joint"),
                        qd_vr = inst->vr("qd_joint");
    double q[12], qd[12], tau[12];
    state.ResumeTiming();
    for (int k = 0; k < kSamples; ++k) {
      inst->get_float64(&q_vr, 1, q, 12);
      inst->get_float64(&qd_vr, 1, qd, 12);
      for (int j = 0; j < 12; ++j) {
        const double stand = j % 3 == 0 ? 0.0 : (j % 3 == 1 ? -0.8 : 1.6);
        tau[j] = 300.0 * (stand - q[j]) - 8.0 * qd[j];
      }
      inst->set_float64(&tau_vr, 1, tau, 12);
      if (inst->do_step(k * 1e-3, 1e-3) != ffmu::kFmiOk) state.SkipWithError("doStep failed");
    }
    state.PauseTiming();
    inst.reset();
    state.ResumeTiming();
  }
}

BENCHMARK(BM_ExtremeDoStep)
    ->Arg(20000)
    ->Arg(2000)
    ->Arg(200)
    ->Unit(benchmark::kMillisecond)
    ->UseManualTime()
    ->Iterations(1)
    ->Repetitions(3);
BENCHMARK(BM_Work)->DenseRange(0, 4)->Unit(benchmark::kMillisecond)->Iterations(2);

}  // namespace

int main(int argc, char** argv) {
  footfall::fmu::bench::Collector reporter;
  footfall::fmu::bench::run_all(argc, argv, reporter);
  std::printf(
      "\nmedians (CPU time; BM_ExtremeDoStep: its Time column is the longest doStep's "
      "wall time):\n");
  for (const auto& [name, ns] : reporter.ns) {
    if (name.rfind("BM_Work", 0) != 0) continue;
    std::printf("  %s: %.1f us per sample\n", name.c_str(),
                1e-3 * footfall::fmu::bench::median(ns) / kSamples);
  }
  benchmark::Shutdown();
  return 0;
}
