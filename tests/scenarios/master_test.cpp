// The co-simulation master (scenarios/master.hpp) on toy units: the closed form of a sampled
// feedback loop, the tick's order and its Moore / Mealy semantics, stops and interrupts, and
// every wiring refusal, each naming the ports; a run that goes on where it ended, and save /
// restore of the units (the rest of the run again, bit for bit, in this master or a new one).
#include "footfall/scenarios/master.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace footfall::scenarios {
namespace {

const PortInfo kScalar{"double", 1, "m"};

// x_{k+1} = x_k + h u_k, output x_k: no feedthrough (u is read in update only).
class Integrator final : public Unit {
 public:
  Integrator(double x0, double h) : Unit("integrator", h), x_(x0) {
    add_output("x", &x_, kScalar);
    add_input("u", &u_, kScalar, /*feedthrough=*/false);
  }
  TickResult output(long long) override { return TickResult::kContinue; }
  void update(long long) override {
    x_ += period() * *u_;
    ++updates;
  }
  std::unique_ptr<UnitState> save() override { return copy_of(x_, updates); }
  void restore(const UnitState& s) override { copy_back(s, x_, updates); }
  int updates = 0;

 private:
  double x_;
  const double* u_ = nullptr;
};

// y = gain x: feedthrough.
class Gain final : public Unit {
 public:
  Gain(std::string name, double gain, double h, bool truth_out = false)
      : Unit(std::move(name), h), gain_(gain) {
    add_input("in", &in_, kScalar, /*feedthrough=*/true);
    add_output("out", &out_, kScalar, truth_out);
  }
  TickResult output(long long) override {
    out_ = gain_ * *in_;
    return TickResult::kContinue;
  }
  std::unique_ptr<UnitState> save() override { return copy_of(out_); }
  void restore(const UnitState& s) override { copy_back(s, out_); }

 private:
  double gain_, out_ = 0;
  const double* in_ = nullptr;
};

// Records (x_k, u_k) at every output(k); stops the run at `stop_at`; raises *interrupt at
// `interrupt_at`.
class Recorder final : public Unit {
 public:
  explicit Recorder(double h, long long stop_at = -1)
      : Unit("probe", h, /*probe=*/true), stop_at_(stop_at) {
    add_input("x", &x_, kScalar, /*feedthrough=*/true);
    add_input("u", &u_, kScalar, /*feedthrough=*/true);
  }
  TickResult output(long long k) override {
    ks.push_back(k);
    xs.push_back(*x_);
    us.push_back(*u_);
    if (interrupt != nullptr && k == interrupt_at) interrupt->store(15);
    return k == stop_at_ ? TickResult::kStop : TickResult::kContinue;
  }
  std::unique_ptr<UnitState> save() override { return copy_of(ks, xs, us); }
  void restore(const UnitState& s) override { copy_back(s, ks, xs, us); }
  std::vector<long long> ks;
  std::vector<double> xs, us;
  std::atomic<int>* interrupt = nullptr;
  long long interrupt_at = -1;

 private:
  long long stop_at_;
  const double* x_ = nullptr;
  const double* u_ = nullptr;
};

const Wiring kLoop = {{"integrator.x", "controller.in"},
                      {"controller.out", "integrator.u"},
                      {"integrator.x", "probe.x"},
                      {"controller.out", "probe.u"}};

// x_{k+1} = x_k + h (-a x_k) = (1 - a h) x_k: with h = 0.25, a = 2 every step halves x exactly
// in binary floating point, so the trajectory is the closed form x_0 2^-k bit for bit; and
// u_k = -a x_k pairs each sample's output with the same sample's input (feedthrough), while
// the integrator sees u only in update(k) (no feedthrough).
TEST(Master, SampledFeedbackLoopIsItsClosedFormAndOrdersByFeedthrough) {
  const double h = 0.25;
  Recorder probe(h);
  Gain controller("controller", -2.0, h);
  Integrator plant(3.0, h);
  // Given in the reverse of the order they must run in.
  Master master({&probe, &controller, &plant}, kLoop);
  ASSERT_EQ(master.order().size(), 3u);
  EXPECT_EQ(master.order()[0], &plant);
  EXPECT_EQ(master.order()[1], &controller);
  EXPECT_EQ(master.order()[2], &probe);
  const RunEnd end = master.run(10);
  EXPECT_EQ(end.kind, RunEnd::Kind::kCompleted);
  EXPECT_EQ(end.k, 10);
  ASSERT_EQ(probe.xs.size(), 11u);
  for (int k = 0; k <= 10; ++k) {
    EXPECT_EQ(probe.ks[k], k);
    EXPECT_EQ(probe.xs[k], std::ldexp(3.0, -k)) << k;
    EXPECT_EQ(probe.us[k], -2.0 * probe.xs[k]) << k;
  }
  EXPECT_EQ(plant.updates, 10);  // not after the last sample
}

void expect_closed_form(const Recorder& probe, int n) {
  ASSERT_EQ(probe.xs.size(), static_cast<std::size_t>(n + 1));
  for (int k = 0; k <= n; ++k) {
    EXPECT_EQ(probe.ks[k], k);
    EXPECT_EQ(probe.xs[k], std::ldexp(3.0, -k)) << k;
    EXPECT_EQ(probe.us[k], -2.0 * probe.xs[k]) << k;
  }
}

// run(4) then run(10): update(4) first, then samples 5 .. 10 - the calls of run(10).
TEST(Master, ARunGoesOnWhereItEnded) {
  const double h = 0.25;
  Recorder probe(h);
  Gain controller("controller", -2.0, h);
  Integrator plant(3.0, h);
  Master master({&plant, &controller, &probe}, kLoop);
  EXPECT_EQ(master.run(4).k, 4);
  EXPECT_EQ(plant.updates, 4);
  EXPECT_EQ(master.next_sample(), 5);
  EXPECT_EQ(master.run(4).k, 4);  // nothing left to do up to 4
  EXPECT_EQ(plant.updates, 4);
  EXPECT_EQ(master.run(10).k, 10);
  EXPECT_EQ(plant.updates, 10);
  expect_closed_form(probe, 10);
}

// Saved after sample 4, run to 10, restored: samples 5 .. 10 again, the same (the closed form);
// restored into a master of new units: the same again.
TEST(Master, RestoreRepeatsTheRestOfTheRun) {
  const double h = 0.25;
  Recorder probe(h);
  Gain controller("controller", -2.0, h);
  Integrator plant(3.0, h);
  Master master({&plant, &controller, &probe}, kLoop);
  master.run(4);
  const MasterState saved = master.save();
  EXPECT_EQ(saved.next, 5);
  EXPECT_TRUE(saved.pending);
  master.run(10);
  master.restore(saved);
  EXPECT_EQ(probe.xs.size(), 5u);
  EXPECT_EQ(plant.updates, 4);
  master.run(10);
  expect_closed_form(probe, 10);
  EXPECT_EQ(plant.updates, 10);

  Recorder probe2(h);
  Gain controller2("controller", -2.0, h);
  Integrator plant2(100.0, h);  // another start: the state replaces it
  Master other({&plant2, &controller2, &probe2}, kLoop);
  other.restore(saved);
  other.run(10);
  expect_closed_form(probe2, 10);
}

// A unit without save(), a state of another unit or master, a run after a stop.
TEST(Master, SaveAndRestoreRefusalsNameTheUnit) {
  class Constant final : public Unit {
   public:
    explicit Constant(double h) : Unit("constant", h) { add_output("y", &y_, kScalar); }
    TickResult output(long long) override { return TickResult::kContinue; }

   private:
    double y_ = 1.0;
  };
  Constant c(1.0);
  Gain g("gain", 2.0, 1.0);
  Master m({&c, &g}, {{"constant.y", "gain.in"}});
  m.run(2);
  try {
    (void)m.save();
    FAIL() << "saved a unit without save()";
  } catch (const std::logic_error& e) {
    EXPECT_STREQ(e.what(), "unit 'constant' cannot save its state");
  }
  Integrator plant(1.0, 1.0);
  Gain controller("controller", -0.5, 1.0);
  Recorder probe(1.0, /*stop_at=*/3);
  Master loop({&plant, &controller, &probe}, kLoop);
  loop.run(1);
  const MasterState good = loop.save();
  MasterState s = good;
  std::swap(s.units[0], s.units[1]);  // the gain's state for the integrator
  try {
    loop.restore(s);
    FAIL() << "restored another unit's state";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "unit 'integrator': the state to restore is not one it saved");
  }
  s.units.pop_back();
  EXPECT_THROW(loop.restore(s), std::invalid_argument);
  // A restore that threw leaves the master refusing to go on until one succeeds.
  EXPECT_THROW(loop.run(100), std::logic_error);
  loop.restore(good);
  EXPECT_EQ(loop.run(100).kind, RunEnd::Kind::kStopped);
  try {
    loop.run(200);
    FAIL() << "a stopped run went on";
  } catch (const std::logic_error& e) {
    EXPECT_STREQ(e.what(), "master: the run was stopped at sample 3; it cannot go on");
  }
}

TEST(Master, AStopEndsAfterTheSamplesOutputsWithoutUpdating) {
  Recorder probe(1.0, /*stop_at=*/3);
  Gain controller("controller", -0.5, 1.0);
  Integrator plant(1.0, 1.0);
  Master master({&plant, &controller, &probe}, kLoop);
  const RunEnd end = master.run(100);
  EXPECT_EQ(end.kind, RunEnd::Kind::kStopped);
  EXPECT_EQ(end.k, 3);
  EXPECT_EQ(end.by, &probe);
  EXPECT_EQ(probe.xs.size(), 4u);
  EXPECT_EQ(plant.updates, 3);
}

TEST(Master, AnInterruptEndsBeforeTheNextSample) {
  std::atomic<int> interrupt{0};
  std::atomic<long long> done{-1};
  Recorder probe(1.0);
  probe.interrupt = &interrupt;
  probe.interrupt_at = 2;
  Gain controller("controller", -0.5, 1.0);
  Integrator plant(1.0, 1.0);
  Master master({&plant, &controller, &probe}, kLoop);
  const RunEnd end = master.run(100, &interrupt, &done);
  EXPECT_EQ(end.kind, RunEnd::Kind::kInterrupted);
  EXPECT_EQ(end.signal, 15);
  EXPECT_EQ(end.k, 2);
  EXPECT_EQ(done.load(), 2);
  EXPECT_EQ(plant.updates, 3);  // update(2) ran: the interval after the last sample is done
  EXPECT_EQ(probe.xs.size(), 3u);
}

// The refusal for `wiring` over (plant, controller, probe) at period h each.
std::string refusal(const Wiring& wiring, double h_controller = 1.0, bool truth = false) {
  Recorder probe(1.0);
  Gain controller("controller", -0.5, h_controller, truth);
  Integrator plant(1.0, 1.0);
  try {
    Master master({&plant, &controller, &probe}, wiring);
  } catch (const WiringError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(Master, RefusesBadWiringsNamingThePorts) {
  Wiring w = kLoop;
  w[0].from = "integrator.y";
  EXPECT_EQ(refusal(w), "wiring: 'integrator.y': unit 'integrator' has no output 'y'");
  w = kLoop;
  w[0].to = "controler.in";
  EXPECT_EQ(refusal(w), "wiring: 'controler.in': no unit 'controler'");
  w = kLoop;
  w[0].from = "integrator";
  EXPECT_EQ(refusal(w), "wiring: the output end 'integrator' is not of the form unit.port");
  w = kLoop;
  w.push_back({"controller.out", "controller.in"});
  EXPECT_EQ(refusal(w),
            "wiring: input 'controller.in' is connected twice (from 'integrator.x' "
            "and 'controller.out')");
  w = kLoop;
  w.erase(w.begin() + 1);
  EXPECT_EQ(refusal(w), "wiring: input 'integrator.u' is not connected");
  EXPECT_EQ(refusal(kLoop, 0.5),
            "wiring: integrator.x -> controller.in: unit 'integrator' runs at 1 s, unit "
            "'controller' at 0.5 s (one grid per run)");
  EXPECT_EQ(refusal(kLoop, 1.0, /*truth=*/true),
            "wiring: controller.out -> integrator.u: 'controller.out' is ground truth, and "
            "'integrator' is not a probe (only probes may read the truth)");
  EXPECT_EQ(refusal(kLoop), "(accepted)");
}

// A port of another size, unit or type.
class Odd final : public Unit {
 public:
  explicit Odd(PortInfo info) : Unit("odd", 1.0), info_(std::move(info)) {
    add_output("v", &v_, info_);
    add_output("i", &i_, kScalar);
  }
  TickResult output(long long) override { return TickResult::kContinue; }

 private:
  PortInfo info_;
  double v_ = 0;
  int i_ = 0;
};

std::string odd_refusal(const PortInfo& info, const std::string& port = "odd.v") {
  Odd odd(info);
  Gain g("gain", 1.0, 1.0);
  try {
    Master master({&odd, &g}, {{port, "gain.in"}});
  } catch (const WiringError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(Master, RefusesTypeSizeAndUnitMismatches) {
  EXPECT_EQ(
      odd_refusal({"double", 3, "m"}),
      "wiring: odd.v -> gain.in: the output is double[3] in m, the input takes double[1] in m");
  EXPECT_EQ(odd_refusal({"double", 1, "rad"}),
            "wiring: odd.v -> gain.in: the output is in 'rad', the input takes 'm'");
  // Same declared info, another C++ type (int): refused on the type itself.
  EXPECT_EQ(odd_refusal(kScalar, "odd.i"),
            "wiring: odd.i -> gain.in: both ends are declared double[1] in m but hold different "
            "C++ types (a unit declares its port wrongly)");
  EXPECT_EQ(odd_refusal(kScalar), "(accepted)");
}

TEST(Master, RefusesAnAlgebraicLoopNamingItsEdges) {
  Gain a("a", 1.0, 1.0), b("b", 2.0, 1.0);
  try {
    Master master({&a, &b}, {{"a.out", "b.in"}, {"b.out", "a.in"}});
    FAIL() << "accepted an algebraic loop";
  } catch (const WiringError& e) {
    EXPECT_EQ(std::string(e.what()),
              "wiring: an algebraic loop over feedthrough inputs: a.out -> b.in, b.out -> a.in");
  }
  // The same loop through a unit without feedthrough is well posed.
  Integrator i(1.0, 1.0);
  EXPECT_NO_THROW(Master({&a, &i}, {{"integrator.x", "a.in"}, {"a.out", "integrator.u"}}));
}

// A probe observes: its outputs feed nothing.
class ProbeWithOutput final : public Unit {
 public:
  ProbeWithOutput() : Unit("recorder", 1.0, /*probe=*/true) { add_output("y", &y_, kScalar); }
  TickResult output(long long) override { return TickResult::kContinue; }

 private:
  double y_ = 0;
};

TEST(Master, RefusesAProbeThatFeedsAUnit) {
  ProbeWithOutput p;
  Gain g("gain", 1.0, 1.0);
  try {
    Master master({&p, &g}, {{"recorder.y", "gain.in"}});
    FAIL() << "accepted a probe's output";
  } catch (const WiringError& e) {
    EXPECT_EQ(std::string(e.what()),
              "wiring: recorder.y -> gain.in: 'recorder' is a probe (a probe's outputs feed "
              "nothing)");
  }
}

TEST(Master, RefusesTwoUnitsOfOneName) {
  Gain a("a", 1.0, 1.0), b("a", 2.0, 1.0);
  EXPECT_THROW(Master({&a, &b}, {{"a.out", "a.in"}}), WiringError);
  try {
    Master master({&a, &b}, {});
  } catch (const WiringError& e) {
    EXPECT_EQ(std::string(e.what()), "wiring: two units are named 'a'");
  }
}

}  // namespace
}  // namespace footfall::scenarios
