// doStep cost through the importer (FMI 2 and FMI 3 FMUs) versus the in-process estimator
// path doing the same work (SensorSample -> RigidBodyTerms -> Estimator). Each iteration is
// one 1 kHz tick of the synthetic sequence (inputs precomputed, so only the estimator path is
// timed). Prints both and the ratios (target <= 1.1): paired (BM_Paired, the figure to quote:
// both in one benchmark, taking turns) and from separate benchmarks (BM_Fmu over BM_InProcess).
// By default every benchmark runs 5 repetitions in random interleaved order (so a load change
// on the shared machine hits them alike); the separate ratios use the median (and, for
// reference, the minimum) CPU time per tick over the repetitions. Both defaults can be
// overridden (--benchmark_repetitions=N, --benchmark_enable_random_interleaving=false).
//   build/tests/fmu/fmu_bench [--benchmark_min_time=0.3] [--benchmark_repetitions=9]
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <memory>
#include <string>
#include <vector>

#include "bench_main.hpp"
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
    benchmark::DoNotOptimize(
        e.update(static_cast<double>(k) * kDt, s[k % kSamples]).legs[0].p_contact);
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

// The ratio itself, paired: the in-process estimator and the FMU take turns in blocks of
// kBlock ticks (which goes first alternates), each block timed in thread CPU time, so a load
// change on the shared machine hits both alike; counter "ratio" = FMU time / in-process time
// over the repetition. The two walk the sample sequence half a period apart, so neither reads
// samples the other has just brought into the cache.
double thread_cpu_ns() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return 1e9 * static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec);
}

void BM_Paired(benchmark::State& state) {
  constexpr int kBlock = 100;
  const auto robot = test::cheetah();
  InProcessEstimator in_process(robot, {});
  FmuEstimator fmu(test::fmu_path(static_cast<int>(state.range(0))), {});
  const auto& s = samples();
  std::int64_t k_in = 0, k_fmu = 0;
  const auto block = [&](SensorEstimator& e, std::int64_t& k, std::int64_t offset) {
    const double t0 = thread_cpu_ns();
    for (int i = 0; i < kBlock; ++i, ++k) {
      benchmark::DoNotOptimize(
          e.update(static_cast<double>(k) * kDt, s[(k + offset) % kSamples]).legs[0].p_contact);
    }
    return thread_cpu_ns() - t0;
  };
  double ns_in = 0.0, ns_fmu = 0.0;
  bool fmu_first = false;
  for (auto _ : state) {
    if (fmu_first) ns_fmu += block(fmu, k_fmu, kSamples / 2);
    ns_in += block(in_process, k_in, 0);
    if (!fmu_first) ns_fmu += block(fmu, k_fmu, kSamples / 2);
    fmu_first = !fmu_first;
  }
  state.counters["ratio"] = ns_fmu / ns_in;
  state.counters["in_ns"] = ns_in / static_cast<double>(k_in);
  state.counters["fmu_ns"] = ns_fmu / static_cast<double>(k_fmu);
}

// Diagnostic: only the per-tick value transfer through the importer (the same sets and gets
// FmuEstimator makes, no doStep), in step mode. Its time is the FMI layer's share of BM_Fmu.
std::vector<std::uint32_t> vrs_of(const FmuInstance& in, int version,
                                  std::initializer_list<std::pair<const char*, int>> rows) {
  std::vector<std::uint32_t> out;
  for (const auto& [name, n] : rows) {
    const std::uint32_t vr = in.vr(name == std::string("f_hat_W") && version == 2 ? "f_hat_W[0,0]"
                                   : version == 2 && n > 1 ? (std::string(name) + "[0]").c_str()
                                                           : name);
    if (version == 3) {
      out.push_back(vr);
    } else {
      for (int i = 0; i < n; ++i) out.push_back(vr + static_cast<std::uint32_t>(i));
    }
  }
  return out;
}

// The value transfer of one tick without the estimator's work: the inputs' set calls alone
// (range(1) = 0) and the outputs' get calls alone (range(1) = 1; the outputs were computed
// before the loop, so these gets only copy; a get after a set would compute the estimate:
// the outputs are direct feedthrough). Value transfer per tick = set + get.
void BM_FmuIo(benchmark::State& state) {
  const int version = static_cast<int>(state.range(0));
  const bool gets = state.range(1) == 1;
  FmuEstimator e(test::fmu_path(version), {});
  e.update(0.0, samples()[0]);  // initialize: step mode
  FmuInstance& in = e.instance();
  const auto in_f64 = vrs_of(in, version,
                             {{"q_joint", 12},
                              {"qd_joint", 12},
                              {"tau_joint", 12},
                              {"quat_WB", 4},
                              {"w_B", 3},
                              {"p_WB", 3},
                              {"v_WB", 3},
                              {"phi", 4}});
  const auto in_bool = vrs_of(in, version, {{"s_phi", 4}});
  const auto out_f64 = vrs_of(in, version,
                              {{"p_contact", 4},
                               {"p_phase", 4},
                               {"p_height", 4},
                               {"p_force", 4},
                               {"f_hat_W", 12},
                               {"sigma_min_J", 4},
                               {"tau_d", 18}});
  const auto out_i32 =
      vrs_of(in, version, {{"mode", 4}, {"estimator_status", 1}, {"fsm_transitions", 1}});
  const auto out_bool = vrs_of(in, version,
                               {{"s_hat", 4},
                                {"hold_foot", 4},
                                {"balance_available", 4},
                                {"extend_to_ground", 4},
                                {"force_regularized", 4}});
  std::vector<double> f_in(53, 0.1), f_out(50);
  f_in[36] = 1.0;  // quat w
  std::vector<std::int32_t> i_out(6);
  bool b_in[4] = {true, false, true, false}, b_out[20];
  const auto set_all = [&] {
    return in.set_float64(in_f64.data(), in_f64.size(), f_in.data(), f_in.size()) |
           in.set_bool(in_bool.data(), in_bool.size(), b_in, 4);
  };
  const auto get_all = [&] {
    return in.get_float64(out_f64.data(), out_f64.size(), f_out.data(), f_out.size()) |
           in.get_int32(out_i32.data(), out_i32.size(), i_out.data(), i_out.size()) |
           in.get_bool(out_bool.data(), out_bool.size(), b_out, 20);
  };
  if (gets && (set_all() | get_all()) != 0) state.SkipWithError("an FMI call failed");
  for (auto _ : state) {
    const int st = gets ? get_all() : set_all();
    if (st != 0) {
      state.SkipWithError(("an FMI call failed: " + in.last_error()).c_str());
      break;
    }
    benchmark::DoNotOptimize(f_out.data());
    benchmark::DoNotOptimize(b_out);
  }
}

BENCHMARK(BM_InProcess)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Fmu)->Arg(2)->Arg(3)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Paired)->Arg(2)->Arg(3)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FmuIo)->Args({2, 0})->Args({2, 1})->Args({3, 0})->Args({3, 1})->Unit(
    benchmark::kNanosecond);

using bench::median;
using bench::minimum;

// --count-ticks {0|2|3}: 2,000 ticks of one path (0 in-process, 2 / 3 the FMI 2 / FMI 3 FMU)
// after 500 untimed ones, each through count_tick(), for an instruction count that load does
// not move:
//   valgrind --tool=callgrind --toggle-collect='*count_tick*' build/tests/fmu/fmu_bench
//   --count-ticks 2   (callgrind_annotate: total / 2,000 = instructions a tick)
[[gnu::noinline]] double count_tick(SensorEstimator& e, std::int64_t k) {
  return e.update(static_cast<double>(k) * kDt, samples()[k % kSamples]).legs[0].p_contact;
}

int count_ticks(const std::string& path) {
  if (path != "0" && path != "2" && path != "3") {
    std::fprintf(stderr, "fmu_bench: --count-ticks takes 0 (in-process), 2 or 3, not '%s'\n",
                 path.c_str());
    return 2;
  }
  const auto robot = test::cheetah();
  std::unique_ptr<SensorEstimator> e;
  if (path == "0") {
    e = std::make_unique<InProcessEstimator>(robot, estimator::EstimatorParams{});
  } else {
    e = std::make_unique<FmuEstimator>(test::fmu_path(std::stoi(path)),
                                       estimator::EstimatorParams{});
  }
  double sum = 0.0;
  for (std::int64_t k = 0; k < 500; ++k)
    sum += e->update(static_cast<double>(k) * kDt, samples()[k]).legs[0].p_contact;
  for (std::int64_t k = 500; k < 2500; ++k) sum += count_tick(*e, k);
  std::printf("2000 ticks of path %s (sum of p_contact %.6f)\n", path.c_str(), sum);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc >= 2 && std::string(argv[1]) == "--count-ticks")
    return count_ticks(argc >= 3 ? argv[2] : "");
  bench::Collector reporter;
  bench::run_all(argc, argv, reporter);
  const auto& t = reporter.ns;
  for (const char* v : {"2", "3"}) {
    const auto p = reporter.counter.find(std::string("BM_Paired/") + v);
    if (p == reporter.counter.end() || p->second.count("ratio") == 0) continue;
    const std::vector<double>& r = p->second.at("ratio");
    std::printf(
        "paired (blocks of 100 ticks taking turns): FMI %s FMU / in-process = %.3f (median of "
        "%zu repetitions; range %.3f-%.3f; in-process %.0f ns, FMU %.0f ns a tick) target <= "
        "1.1: %s\n",
        v, median(r), r.size(), minimum(r), *std::max_element(r.begin(), r.end()),
        median(p->second.at("in_ns")), median(p->second.at("fmu_ns")),
        median(r) <= 1.1 ? "met" : "NOT met");
  }
  const auto in = t.find("BM_InProcess");
  if (in != t.end()) {
    const double in_med = median(in->second), in_min = minimum(in->second);
    std::printf("\nper tick, CPU time over %zu repetitions: in-process median %.0f ns (min %.0f)\n",
                in->second.size(), in_med, in_min);
    for (const char* name : {"BM_Fmu/2", "BM_Fmu/3"}) {
      const auto f = t.find(name);
      if (f == t.end()) continue;
      const double med = median(f->second), mn = minimum(f->second);
      std::printf(
          "per tick: %s median %.0f ns (min %.0f): ratio fmu / in-process = %.3f "
          "(medians; mins %.3f) target <= 1.1: %s\n",
          name, med, mn, med / in_med, mn / in_min, med / in_med <= 1.1 ? "met" : "NOT met");
    }
    for (const char* v : {"2", "3"}) {
      const auto set = t.find(std::string("BM_FmuIo/") + v + "/0");
      const auto get = t.find(std::string("BM_FmuIo/") + v + "/1");
      if (set == t.end() || get == t.end()) continue;
      const double ns = median(set->second) + median(get->second);
      std::printf(
          "per tick: FMI %s value transfer (set inputs + get outputs, no estimator work) "
          "median %.0f ns = %.1f %% of in-process\n",
          v, ns, 100.0 * ns / in_med);
    }
  }
  benchmark::Shutdown();
  return 0;
}
