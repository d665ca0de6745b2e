// The fixed-step clock of an FMU that processes one sample per call (the time model of
// FmuEstimator and SlotEstimator): the first call at t0 initializes the FMU with startTime = t0
// and sets that sample's inputs in initialization mode; call k (k >= 1) must come at
// t0 + k dt (within 1e-6 dt) and runs doStep(t0 + (k - 1) dt, dt), which commits sample k - 1,
// then sets sample k's inputs. Sample times are t0 + k dt computed from k, never accumulated,
// so a caller passing k dt with t0 = 0 sees exactly its own times.
#pragma once

#include <cmath>
#include <cstdint>
#include <string>

#include "footfall/fmu/importer.hpp"

namespace footfall::fmu {

struct SampleClock {
  double dt = 0.0;           // sample period [s]
  double t0 = 0.0;           // time of the first sample [s]
  std::uint64_t steps = 0;   // doStep calls so far (the current sample's index)
  bool initialized = false;  // the first sample has been processed

  // The current sample's time t0 + steps dt [s].
  double time() const { return t0 + static_cast<double>(steps) * dt; }

  // Brings `in` to the sample at t_s as described above and calls set_inputs() there; returns
  // what set_inputs() returns. `who` names the caller in the FmuError a wrong t_s throws.
  template <class SetInputs>
  auto advance(FmuInstance& in, double t_s, const char* who, SetInputs&& set_inputs) {
    if (!initialized) {
      if (!std::isfinite(t_s))
        throw FmuError(std::string(who) + ": the first sample time is not finite");
      t0 = t_s;
      steps = 0;
      in.check(in.enter_initialization(t0), "EnterInitializationMode");
      auto result = set_inputs();
      in.check(in.exit_initialization(), "ExitInitializationMode");
      initialized = true;
      return result;
    }
    const double expected = t0 + static_cast<double>(steps + 1) * dt;
    if (!(std::abs(t_s - expected) <= 1e-6 * dt)) {
      throw FmuError(std::string(who) + ": sample time " + std::to_string(t_s) +
                     " s is not the next sample time " + std::to_string(expected) +
                     " s (the FMU has a fixed step of " + std::to_string(dt) + " s)");
    }
    in.check(in.do_step(time(), dt), "DoStep");  // commits the previous sample
    ++steps;
    return set_inputs();
  }
};

}  // namespace footfall::fmu
