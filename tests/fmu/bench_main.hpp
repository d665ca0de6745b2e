// Shared by the FMU benchmarks (fmu_bench, plant_fmu_bench): run every benchmark with 5
// repetitions in random interleaved order unless the command line says otherwise (so a load
// change on the shared machine hits every benchmark alike), collect each run's CPU time, and
// take medians.
#pragma once

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstring>
#include <map>
#include <string>
#include <vector>

namespace footfall::fmu::bench {

// CPU time per iteration of every repetition, by "function/args" name, in nanoseconds.
class Collector : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const auto& r : runs) {
      if (r.run_type == Run::RT_Iteration && !r.error_occurred) {
        const std::string name =
            r.run_name.function_name + (r.run_name.args.empty() ? "" : "/" + r.run_name.args);
        const double to_ns = r.time_unit == benchmark::kMicrosecond   ? 1e3
                             : r.time_unit == benchmark::kMillisecond ? 1e6
                             : r.time_unit == benchmark::kSecond      ? 1e9
                                                                      : 1.0;
        ns[name].push_back(r.GetAdjustedCPUTime() * to_ns);
        for (const auto& [key, c] : r.counters) counter[name][key].push_back(c.value);
      }
    }
    ConsoleReporter::ReportRuns(runs);
  }
  std::map<std::string, std::vector<double>> ns;
  // Each repetition's user counters, by benchmark name and counter name.
  std::map<std::string, std::map<std::string, std::vector<double>>> counter;
};

inline double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}
inline double minimum(const std::vector<double>& v) {
  return *std::min_element(v.begin(), v.end());
}

// Initializes Google Benchmark with the defaults above and runs every benchmark into `reporter`.
inline void run_all(int argc, char** argv, Collector& reporter) {
  const auto has_flag = [&](const char* prefix) {
    for (int i = 1; i < argc; ++i)
      if (std::strncmp(argv[i], prefix, std::strlen(prefix)) == 0) return true;
    return false;
  };
  std::vector<char*> args(argv, argv + argc);
  static std::string reps = "--benchmark_repetitions=5";
  static std::string interleave = "--benchmark_enable_random_interleaving=true";
  if (!has_flag("--benchmark_repetitions")) args.push_back(reps.data());
  if (!has_flag("--benchmark_enable_random_interleaving")) args.push_back(interleave.data());
  int n = static_cast<int>(args.size());
  args.push_back(nullptr);
  benchmark::Initialize(&n, args.data());
  benchmark::RunSpecifiedBenchmarks(&reporter);
}

}  // namespace footfall::fmu::bench
