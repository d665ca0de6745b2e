// The plant FMU's cost per sample through footfall's importer (FMI 2 and FMI 3) against the
// in-process plant unit (model::SampledPlant with the loop's options: no snapshot history,
// accelerometer on) doing the same work: the embedded Cheetah 3 held by a joint PD on its
// measured encoders with a 2 Hz hip sway (the feet stay loaded, the torques change every
// sample), 6000 samples per repetition from the same start, so every benchmark integrates the
// same trajectory and only the FMI layer differs (set tau_joint, doStep, get q_joint, qd_joint;
// the FMU also keeps its snapshot history). Prints the ratios (target <= 1.05).
//   build/tests/fmu/plant_fmu_bench [--benchmark_repetitions=5]
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "bench_main.hpp"
#include "footfall/fmu/importer.hpp"
#include "footfall/model/robot_description.hpp"
#include "footfall/model/sampled_plant.hpp"
#include "footfall/model/terrain.hpp"

namespace {

namespace fm = footfall::model;
namespace ffmu = footfall::fmu;

constexpr int kSamples = 6000;
constexpr double kH = 1e-3;

void pd(int k, const double* q, const double* qd, double* tau) {
  const double sway = 0.1 * std::sin(2 * std::numbers::pi * 2 * k * kH);
  for (int j = 0; j < 12; ++j) {
    const double nominal = j % 3 == 0 ? 0.0 : (j % 3 == 1 ? -0.8 + sway : 1.6);
    tau[j] = 300.0 * (nominal - q[j]) - 8.0 * qd[j];
  }
}

void BM_PlantInProcess(benchmark::State& state) {
  const auto terrain = fm::make_terrain(fm::TerrainSpec{});
  fm::ModelOptions options;
  options.joint_friction = true;
  const fm::RobotModel robot(fm::load_quadruped(fm::embedded_cheetah3_urdf()), options, terrain,
                             fm::ContactParams{});
  Eigen::VectorXd stand(12);
  for (int leg = 0; leg < 4; ++leg) stand.segment<3>(3 * leg) = Eigen::Vector3d(0, -0.8, 1.6);
  const Eigen::VectorXd q0 =
      robot.standing_q(stand, *terrain, 0.001);
  fm::SampledPlantOptions loop;
  loop.snapshots = false;
  for (auto _ : state) {
    state.PauseTiming();
    auto unit =
        std::make_unique<fm::SampledPlant>(robot, q0, Eigen::VectorXd::Zero(robot.nu()),
                                           fm::IntegratorConfig{}, fm::SensorParams{}, loop);
    Eigen::VectorXd tau(12);
    state.ResumeTiming();
    for (int k = 0; k < kSamples; ++k) {
      const fm::MeasuredSample& m = unit->sample().measured;
      pd(k, m.q.data(), m.qd.data(), tau.data());
      unit->step(tau);
    }
    benchmark::DoNotOptimize(unit->sample().truth.p_WB.z());
  }
  state.SetItemsProcessed(state.iterations() * kSamples);
}

void BM_PlantFmu(benchmark::State& state) {
  const int version = static_cast<int>(state.range(0));
  auto fmu = std::make_shared<const ffmu::Fmu>(version == 2 ? FOOTFALL_PLANT_FMU2_PATH
                                                            : FOOTFALL_PLANT_FMU3_PATH);
  auto vrs = [&](const ffmu::FmuInstance& inst, const std::string& name) {
    std::vector<std::uint32_t> v;
    if (version == 3) return std::vector<std::uint32_t>{inst.vr(name)};
    for (int i = 0; i < 12; ++i) v.push_back(inst.vr(name + "[" + std::to_string(i) + "]"));
    return v;
  };
  for (auto _ : state) {
    state.PauseTiming();
    auto inst = std::make_unique<ffmu::FmuInstance>(fmu, "bench");
    inst->check(inst->enter_initialization(0.0), "enter_initialization");
    inst->check(inst->exit_initialization(), "exit_initialization");
    const auto tau_vr = vrs(*inst, "tau_joint"), q_vr = vrs(*inst, "q_joint"),
               qd_vr = vrs(*inst, "qd_joint");
    double q[12], qd[12], tau[12];
    state.ResumeTiming();
    for (int k = 0; k < kSamples; ++k) {
      inst->get_float64(q_vr.data(), q_vr.size(), q, 12);
      inst->get_float64(qd_vr.data(), qd_vr.size(), qd, 12);
      pd(k, q, qd, tau);
      inst->set_float64(tau_vr.data(), tau_vr.size(), tau, 12);
      if (inst->do_step(k * kH, kH) != ffmu::kFmiOk) state.SkipWithError("doStep failed");
    }
    state.PauseTiming();
    inst.reset();  // freeing the instance (and its history) is not timed
    state.ResumeTiming();
  }
  state.SetItemsProcessed(state.iterations() * kSamples);
}

BENCHMARK(BM_PlantInProcess)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_PlantFmu)->Arg(2)->Arg(3)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

int main(int argc, char** argv) {
  footfall::fmu::bench::Collector reporter;
  footfall::fmu::bench::run_all(argc, argv, reporter);
  const auto in = reporter.ns.find("BM_PlantInProcess");
  if (in != reporter.ns.end()) {
    const double in_med = footfall::fmu::bench::median(in->second);
    std::printf("\nper sample, CPU time, medians of %zu repetitions: in-process %.2f us\n",
                in->second.size(), 1e-3 * in_med / kSamples);
    for (const char* name : {"BM_PlantFmu/2", "BM_PlantFmu/3"}) {
      const auto f = reporter.ns.find(name);
      if (f == reporter.ns.end()) continue;
      const double med = footfall::fmu::bench::median(f->second);
      std::printf("per sample: %s %.2f us: ratio fmu / in-process = %.3f, target <= 1.05: %s\n",
                  name, 1e-3 * med / kSamples, med / in_med,
                  med / in_med <= 1.05 ? "met" : "NOT met");
    }
  }
  benchmark::Shutdown();
  return 0;
}
