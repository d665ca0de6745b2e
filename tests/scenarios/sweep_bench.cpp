// Sweep throughput and merge cost (printed; not run by ctest):
//   1. local throughput: the same sweep of 4 s paper trots (timed) with -j 1 and -j 2, runs per
//      minute and the 2-core scaling efficiency (rate(-j 2) / (2 rate(-j 1)));
//   2. the merge's cost against the number of results: synthetic sweep directories of N
//      results (copies of one real result with their own ids, the manifest listing them),
//      merged without plots; per-result cost and total.
//   build/tests/scenarios/sweep_bench [--runs K] [--merge N1,N2,...]
// (defaults: 6 runs per configuration; merge sizes 1000,10000,100000).
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "footfall/scenarios/sweep.hpp"

namespace fsc = footfall::scenarios;
namespace sfs = std::filesystem;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::string slurp(const sfs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

std::string hex16(unsigned long long v) {
  char b[17];
  std::snprintf(b, sizeof b, "%016llx", v);
  return b;
}

}  // namespace

int main(int argc, char** argv) {
  int runs = 6;
  std::vector<int> merge_sizes = {1000, 10000, 100000};
  for (int i = 1; i + 1 < argc; i += 2) {
    if (std::strcmp(argv[i], "--runs") == 0) runs = std::atoi(argv[i + 1]);
    if (std::strcmp(argv[i], "--merge") == 0) {
      merge_sizes.clear();
      std::stringstream ss(argv[i + 1]);
      for (std::string t; std::getline(ss, t, ',');) merge_sizes.push_back(std::stoi(t));
    }
  }
  const sfs::path tmp = sfs::temp_directory_path() / ("footfall_sweep_bench_" + std::to_string(::getpid()));
  sfs::create_directories(tmp);
  const std::string file = (tmp / "bench.yaml").string();
  std::ofstream(file) << "name: bench\nbase: " << FOOTFALL_SOURCE_DIR
                      << "/scenarios/suite/paper_flat_trot.yaml\nmodes: [timed]\nset:\n  duration: 4\n"
                      << "grid:\n  seed: range(0, " << runs << ")\n";
  const fsc::Sweep sw = fsc::load_sweep(file);
  std::ostringstream sink;
  double rate1 = 0;
  std::printf("local throughput: %d runs of the 4 s paper trot (timed), 2-core machine\n", runs);
  for (int jobs : {1, 2}) {
    fsc::SweepOptions o;
    o.out_dir = (tmp / ("j" + std::to_string(jobs))).string();
    o.jobs = jobs;
    o.progress = false;
    const auto t0 = std::chrono::steady_clock::now();
    const fsc::SweepReport r = fsc::run_sweep(sw, o, sink, sink);
    const double s = seconds_since(t0);
    const double rate = 60.0 * r.ran / s;
    if (jobs == 1) rate1 = rate;
    std::printf("  -j %d: %d runs in %.1f s = %.1f runs/min (%.2f s per run)%s\n", jobs, r.ran, s,
                rate, s / r.ran,
                jobs == 2 ? ("; scaling efficiency " + std::to_string(rate / (2 * rate1))).c_str() : "");
  }
  // Merge cost on synthetic results: the template is one real result.
  const sfs::path one = tmp / "j1";
  const std::string manifest = slurp(one / "sweep.json");
  const std::string tmpl = slurp(one / "runs" / (sw.runs[0].id + ".json"));
  const std::string head = manifest.substr(0, manifest.find("\"runs\": [") + 9);
  const std::string entry0 = manifest.substr(manifest.find("{\"id\"", head.size()));
  const std::string entry = entry0.substr(0, entry0.find('}', entry0.find("\"axes\"")) + 2);
  std::printf("merge (no plots): synthetic sweeps of N copies of one result, each with its own id\n");
  for (int n : merge_sizes) {
    const sfs::path dir = tmp / ("m" + std::to_string(n));
    sfs::create_directories(dir / "runs");
    std::ofstream m(dir / "sweep.json");
    m << head << "\n";
    for (int i = 0; i < n; ++i) {
      const std::string id = hex16(0x1000000000000000ull + static_cast<unsigned long long>(i));
      std::string e = entry;
      e.replace(e.find(sw.runs[0].id), 16, id);
      m << (i ? ",\n  " : "  ") << e;
      std::string j = tmpl;
      j.replace(j.rfind(sw.runs[0].id), 16, id);
      std::ofstream(dir / "runs" / (id + ".json")) << j;
    }
    m << "\n]}\n";
    m.close();
    fsc::MergeOptions mo;
    mo.dir = dir.string();
    mo.plots = false;
    const auto t0 = std::chrono::steady_clock::now();
    const fsc::MergeReport r = fsc::merge_sweep(mo, sink, sink);
    const double s = seconds_since(t0);
    std::printf("  N = %6d: merged %d in %.2f s = %.0f us per result (exit %d)\n", n, r.merged, s,
                1e6 * s / n, r.exit_code);
    sfs::remove_all(dir);
  }
  sfs::remove_all(tmp);
  return 0;
}
