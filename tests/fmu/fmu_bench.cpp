// doStep cost through the importer (FMI 2 and FMI 3 FMUs) versus the in-process estimator
// path doing the same work (SensorSample -> RigidBodyTerms -> Estimator). Each iteration is
// one 1 kHz tick of the synthetic sequence (inputs precomputed, so only the estimator path is
// timed). Prints both and the ratio (target <= 1.1).
// Each benchmark runs 5 repetitions (interleaved order); the ratio uses the minimum CPU
// time per tick of each.
//   build-fmu/tests/fmu/fmu_bench [--benchmark_min_time=1]
#include <benchmark/benchmark.h>

#include <cstdio>
#include <map>
#include <string>

#include "fmu_test_util.hpp"

namespace {

using namespace footfall;
using namespace footfall::fmu;

constexpr double kDt = 1e-3;
constexpr int kSamples = 4000;

const std::vector<SensorSample>& samples() {
  static const std::vector<SensorSample> s = [] {
    std::vector<SensorSample> v;
    for (int k = 0; k < kSamples; ++k) v.push_back(test::synthetic_sample(k));
    return v;
  }();
  return s;
}

void drive(benchmark::State& state, SensorEstimator& e) {
  const auto& s = samples();
  std::int64_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(e.update(static_cast<double>(k) * kDt, s[k % kSamples]).legs[0].p_contact);
    ++k;
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_InProcess(benchmark::State& state) {
  const auto robot = test::cheetah();
  InProcessEstimator e(robot, {});
  drive(state, e);
}

void BM_Fmu(benchmark::State& state) {
  FmuEstimator e(test::fmu_path(static_cast<int>(state.range(0))), {});
  drive(state, e);
}

BENCHMARK(BM_InProcess)->Unit(benchmark::kMicrosecond)->Repetitions(5);
BENCHMARK(BM_Fmu)->Arg(2)->Arg(3)->Unit(benchmark::kMicrosecond)->Repetitions(5);

class Collector : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const auto& r : runs) {
      if (r.run_type == Run::RT_Iteration && !r.error_occurred) {
        // Minimum CPU time over the repetitions: the machine is shared, so the least
        // disturbed repetition is the best estimate of the cost.
        const std::string name = r.run_name.function_name +
                                 (r.run_name.args.empty() ? "" : "/" + r.run_name.args);
        const double ns = r.GetAdjustedCPUTime() * 1000.0;  // us -> ns
        auto it = per_tick_ns.find(name);
        if (it == per_tick_ns.end() || ns < it->second) per_tick_ns[name] = ns;
      }
    }
    ConsoleReporter::ReportRuns(runs);
  }
  std::map<std::string, double> per_tick_ns;
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  Collector reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  const auto& t = reporter.per_tick_ns;
  const auto in = t.find("BM_InProcess");
  if (in != t.end()) {
    std::printf("\nper tick (min CPU time of 5 repetitions): in-process %.0f ns\n", in->second);
    for (const char* name : {"BM_Fmu/2", "BM_Fmu/3"}) {
      const auto f = t.find(name);
      if (f == t.end()) continue;
      std::printf("per tick: %s %.0f ns, ratio fmu / in-process = %.3f (target <= 1.1)\n", name,
                  f->second, f->second / in->second);
    }
  }
  benchmark::Shutdown();
  return 0;
}
