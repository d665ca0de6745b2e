// The co-simulation master: units (unit.hpp) connected by a wiring, stepped on one grid.
//
// Wiring: data, a table of connections "unit.output" -> "unit.input". Before a run the master
// checks it (as Drake's DiagramBuilder does), and refuses it with a WiringError naming the
// ports when
//   - a connection names a unit or port that does not exist, or two units share a name;
//   - an input is connected twice, or not at all;
//   - the two ends' types, sizes or units differ, or their units' periods do;
//   - a ground-truth output reaches a unit that is not a probe, or a probe's output feeds a unit;
//   - the feedthrough edges (an output to a feedthrough input) form a cycle: an algebraic loop,
//     whose values at t_k would depend on themselves.
// Order: a topological order of the feedthrough edges; among the units free to go next, the
// first in the list given (so the order, and with it every run, is deterministic).
//
// Tick k (t_k = k h): output(k) of every unit in that order, then, unless the run ends at k,
// update(k) of every unit in the same order. run(n) ends after sample n (update(n) is not
// called), when a unit's output returns kStop (sample k's outputs are finished first), or
// when *interrupt becomes non-zero (checked before each sample after the first: the run ends
// after update(k - 1), before output(k)). An exception from a unit propagates; last_sample()
// says which sample it came from.
//
// Going on: a later run(n2 > n) continues where run(n) ended: it first calls update(n), then
// ticks n + 1 .. n2, so run(m) then run(n) gives the units exactly the calls of run(n) (a
// run(n2 <= n) does nothing). Not after kStop or an exception (std::logic_error).
// Save / restore: save() after a run returned (not after an exception) holds every unit's
// state (unit.hpp) and where the run is; restore() of it into this master, or one with the
// same units built the same way and the same wiring, puts every unit back, and the next
// run(n) makes the same calls, with the same results bit for bit, as it would have made
// after the save.
#pragma once

#include <atomic>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "footfall/scenarios/unit.hpp"

namespace footfall::scenarios {

struct Connection {
  std::string from;  // "unit.output"
  std::string to;    // "unit.input"
};
using Wiring = std::vector<Connection>;

class WiringError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

struct RunEnd {
  enum class Kind { kCompleted, kStopped, kInterrupted };
  Kind kind = Kind::kCompleted;
  long long k = 0;           // the last sample whose outputs were computed
  const Unit* by = nullptr;  // kStopped: the unit that asked
  int signal = 0;            // kInterrupted: *interrupt's value
};

// Master::save(): opaque but for where the run is.
struct MasterState {
  long long next = 0;       // the next sample to compute
  bool pending = false;     // update(next - 1) is still to be called
  bool stopped = false;     // a unit asked the run to end
  std::vector<std::shared_ptr<const UnitState>> units;  // in the master's order
};

class Master {
 public:
  // Checks and binds the wiring (throws WiringError); the units must outlive the master.
  Master(std::vector<Unit*> units, const Wiring& wiring);

  const std::vector<Unit*>& order() const { return order_; }
  double period() const { return period_; }

  // Samples 0 .. n. `interrupt` and `samples_done` may be null (samples_done: k of the sample
  // being computed, for a progress display).
  RunEnd run(long long n, const std::atomic<int>* interrupt = nullptr,
             std::atomic<long long>* samples_done = nullptr);
  long long last_sample() const { return k_; }
  long long next_sample() const { return next_; }

  // std::logic_error after an exception from a unit, or from a unit that cannot save.
  MasterState save();
  // std::invalid_argument for a state of another master (unit count) or unit; a unit's
  // restore that throws may leave the units before it restored, and the master then refuses
  // to run or save until a restore succeeds.
  void restore(const MasterState& state);

 private:
  std::vector<Unit*> order_;
  double period_ = 0;
  long long k_ = -1;
  long long next_ = 0;
  bool pending_ = false;  // update(next_ - 1) not yet called
  bool stopped_ = false;
  bool broken_ = false;   // a unit threw: the units' states are not a tick boundary
};

}  // namespace footfall::scenarios
