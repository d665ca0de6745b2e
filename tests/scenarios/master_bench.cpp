// The master's own cost per tick (scenarios/master.hpp), on the built-in closed loop's shape:
// 13 units and 39 connections (loop_units.hpp's table), every unit a relay whose output sums
// its three inputs and whose update adds one number, so the units' own work is a few
// nanoseconds and the figure is an upper bound on the master's overhead. Target: <= 1 us per
// tick.
//   BM_MasterTick   master.run over 10^5 ticks: CPU seconds per tick (counter s_per_tick, printed
//                   with an SI prefix: 59.1n is 59.1 ns)
//   BM_HandLoop     the same units' output() and update() called by a hand-written loop in
//                   the same order: what a loop without the master costs
// Run: build/tests/scenarios/master_bench (the README shows the figures).
#include <benchmark/benchmark.h>

#include <memory>
#include <string>
#include <vector>

#include "footfall/scenarios/master.hpp"

namespace fsc = footfall::scenarios;

namespace {

constexpr int kUnits = 13;
constexpr int kInputsPerUnit = 3;
constexpr long long kTicks = 100000;
const fsc::PortInfo kPort{"double", 1, "m"};

// "u<i>" + suffix, appended (GCC 12's -Wrestrict misfires on operator+ of short strings).
std::string port(int i, const char* suffix) {
  std::string s = "u";
  s += std::to_string(i);
  s += suffix;
  return s;
}

class Relay final : public fsc::Unit {
 public:
  explicit Relay(int i) : Unit(port(i, ""), 1e-3) {
    add_output("y", &y_, kPort);
    // Unit 0's inputs come from the last unit without feedthrough (the plant's place).
    for (int j = 0; j < kInputsPerUnit; ++j)
      add_input(std::string(1, 'x') += std::to_string(j), &x_[j], kPort, /*feedthrough=*/i > 0);
  }
  fsc::TickResult output(long long) override {
    y_ = state_ + *x_[0] + *x_[1] + *x_[2];
    return fsc::TickResult::kContinue;
  }
  void update(long long) override { state_ += 1e-9 * y_; }

 private:
  double y_ = 0, state_ = 0;
  const double* x_[kInputsPerUnit] = {nullptr, nullptr, nullptr};
};

// Unit i > 0 reads units i-1, i-2, i-3 (unit 0 for those before it), unit 0 the last three
// without feedthrough: 39 connections, no algebraic loop.
fsc::Wiring ring_wiring() {
  fsc::Wiring w;
  for (int i = 0; i < kUnits; ++i)
    for (int j = 0; j < kInputsPerUnit; ++j) {
      const int back = i - 1 - j;  // unit 0 reads the last three; the others earlier ones
      const int from = i == 0 ? kUnits - 1 - j : (back >= 0 ? back : 0);
      const std::string x[] = {".x0", ".x1", ".x2"};
      w.push_back({port(from, ".y"), port(i, x[j].c_str())});
    }
  return w;
}

struct Loop {
  std::vector<std::unique_ptr<Relay>> owned;
  std::vector<fsc::Unit*> units;
  Loop() {
    for (int i = 0; i < kUnits; ++i) {
      owned.push_back(std::make_unique<Relay>(i));
      units.push_back(owned.back().get());
    }
  }
};

void BM_MasterTick(benchmark::State& state) {
  Loop loop;
  fsc::Master master(loop.units, ring_wiring());
  // Each iteration goes on for the next kTicks samples (a run goes on where it ended).
  long long last = -1;
  for (auto _ : state) {
    last += kTicks;
    benchmark::DoNotOptimize(master.run(last));
  }
  state.counters["s_per_tick"] = benchmark::Counter(
      static_cast<double>(kTicks),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BM_HandLoop(benchmark::State& state) {
  Loop loop;
  fsc::Master master(loop.units, ring_wiring());  // binds the inputs; the loop is by hand
  const std::vector<fsc::Unit*>& order = master.order();
  long long next = 0;  // the same calls as the master's: update(k - 1), then output(k)
  for (auto _ : state) {
    for (long long j = 0; j < kTicks; ++j, ++next) {
      if (next > 0)
        for (fsc::Unit* u : order) u->update(next - 1);
      for (fsc::Unit* u : order) (void)u->output(next);
    }
    benchmark::ClobberMemory();
  }
  state.counters["s_per_tick"] = benchmark::Counter(
      static_cast<double>(kTicks),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

}  // namespace

BENCHMARK(BM_MasterTick)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_HandLoop)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
