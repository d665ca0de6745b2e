// The model an FMU call-sequence fuzzer drives (tests/fuzz/fmi2_calls_fuzz.cpp and
// fmi3_calls_fuzz.cpp are each compiled twice, tests/fuzz/fmu.cmake): the estimator by
// default, the quadruped plant with FOOTFALL_FUZZ_PLANT defined. A FuzzModel gives the harness
// the variable table (value-reference palettes), the instantiation token, the sample-period
// parameter (the only step size the FMU accepts), a plausible value for each input of a tick,
// and the cost model that bounds the work of one input.
//
// Work bound. libFuzzer runs with -timeout=10 under ASan + UBSan, so no input may run longer
// than a few seconds on a loaded machine. Each input gets kBudget cost units; the harness
// charges an accepted doStep (one the FMU would run: valid time and step size) step_cost()
// units, and skips the call when the budget is spent (refused calls are cheap and never
// skipped).
//   * Estimator: 1 unit per doStep (about 1 ms under the sanitizers), 8 units: as before the
//     plant targets existed (its corpus replays the same calls).
//   * Plant: one sample of the default plant (h = 1 ms, about 1 CVODE step, ~1.8 ms under the
//     sanitizers) is 1 unit. Its work grows with the simulated time per sample and with
//     anything that makes CVODE's steps tiny: tight tolerances, stiff contact, stiff friction,
//     huge torques without the actuator model, ..., up to IntegratorConfig::max_steps = 20000
//     steps per sample before CVODE gives up (CV_TOO_MUCH_WORK). Such a sample is too long for
//     any budget: stiffness 1e9 and tolerances 1e-12 with the feet on the ground took 11 s
//     under the sanitizers for one doStep. The FMU's parameter ranges rightly allow those
//     values (tight-tolerance reference runs use rtol 1e-10, atol_q 1e-12), so the bound is the
//     harness's: it reads the parameters and torques back from the instance before each
//     accepted doStep; inside the nominal box below a doStep costs max(1, h / 1 ms) units (x4
//     with restart_at_samples: a Jacobian per sample; x16 in the wider fine box), outside the
//     fine box the harness skips the doStep (out-of-range values are still set and refused by
//     exitInitializationMode; in-range extremes still initialize, publish sample 0 and are
//     saved and restored, but are not stepped). kBudget = 500
//     units: 0.9 s for an input of the default plant, 2.6 s at the nominal box's corner (feet
//     on the ground, every parameter at its bound) and 0.6 s at the fine box's (x16), measured
//     under the sanitizers at load 2.3 on 2 cores; a 4x margin to -timeout=10.
//     The integrator's own settings enter the same way: integrator_max_step > 0 forces at least
//     h / max_step steps per doStep (counted as that many units); a new Jacobian and LU at
//     every step (integrator_jac_max_steps < 51, _lsetup_max_steps < 20, _dgamma_lsetup < 0.3
//     or restart_at_samples) multiplies the cost by kJacobianEveryStep = 4, a difference-
//     quotient Jacobian (integrator_analytic_jacobian off: 37 right-hand sides) by
//     kDqJacobian = 4 and, at every step, by kDqJacobianEveryStep = 32. Measured per sample
//     against the defaults' (build/tests/fmu/plant_dostep_bench BM_Work, Release, load 2):
//     analytic off 1.3x, Jacobian and LU every step 2.0x, both 14.5x, max_step 1e-4 at
//     h = 1 ms 5.0x (charged 10). And integrator_max_steps caps any doStep at that many CVODE
//     steps (CV_TOO_MUCH_WORK after them): a doStep costs at most max_steps units (x the
//     Jacobian factor), so one outside the fine box still runs when that fits the budget. At
//     the extremes (BM_ExtremeDoStep: stiffness 1e9, tolerances 1e-12, ...) a CVODE step costs
//     about 44 us of CPU, less than the 71 us of a default sample (1 unit); with the default
//     max_steps such a doStep is still never run (20000 units).
//     An FMU state's restore replays its torque history (plant_model.hpp), so setFMUState is
//     charged the cost of the history it holds (the harness tracks it per instance and records
//     it with every state it gets; a deserialized state passes the FMU's checks only with the
//     payload it was serialized with (FNV-1a hash), so it carries the record of the serialized
//     state); a restore that may rebuild the robot and each exitInitializationMode (which
//     builds it: URDF, Simbody system) cost kBuildCost.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

#include "footfall/fmu/fmi_table.hpp"
#if defined(FOOTFALL_FUZZ_PLANT)
#include "footfall/fmu/plant_variables.hpp"
#else
#include "footfall/fmu/variables.hpp"
#endif

namespace footfall::fmu::fuzz {

#if defined(FOOTFALL_FUZZ_PLANT)

struct FuzzModel {
  using Tab = PlantTable;
  static constexpr const char* kName = "plant";
  static std::string token() { return plant_instantiation_token(); }
  static constexpr std::uint32_t kSamplePeriodVr = plant_var(PlantVar::kSamplePeriod).vr;

  static constexpr long kBudget = 500;
  static constexpr long kOutside = kBudget + 1;  // a doStep outside the nominal box: never run
  static constexpr long kBuildCost = 20;
  static constexpr bool kReplayCosts = true;

  // A plausible torque [N.m] from one fuzz byte: -32 .. 31.75.
  static double tick_input(const VariableDef& /*row*/, int /*element*/, std::uint8_t b) {
    return static_cast<std::int8_t>(b) / 4.0;
  }

  // The boxes: per Float64 parameter that sets CVODE's work (the defaults inside the nominal
  // box; noise parameters and the ground height do not matter to the integrator), the
  // nominal range [lo, hi] and the wider fine one [fine_lo, fine_hi] (tight tolerances, stiff
  // friction: up to 10x the work per sample measured at its corner, feet on the ground).
  struct Box {
    PlantVar id;
    double lo, hi, fine_lo, fine_hi;
  };
  static constexpr Box kBoxes[] = {
      {PlantVar::kSamplePeriod, 1e-4, 0.05, 1e-4, 0.05},
      {PlantVar::kInitialClearance, 0.0, 0.5, 0.0, 0.5},
      {PlantVar::kGravity, 0.0, 20.0, 0.0, 20.0},
      {PlantVar::kContactStiffness, 1e2, 1e6, 1e2, 1e6},
      {PlantVar::kContactDissipation, 0.0, 10.0, 0.0, 10.0},
      {PlantVar::kFrictionCoefficient, 0.0, 2.0, 0.0, 2.0},
      {PlantVar::kSlipVelocity, 5e-3, 10.0, 1e-3, 10.0},
      {PlantVar::kJointLimitScale, 0.0, 10.0, 0.0, 10.0},
      {PlantVar::kRtol, 1e-6, 1.0, 1e-6, 1.0},
      {PlantVar::kAtolQ, 1e-6, 1.0, 1e-8, 1.0},
      {PlantVar::kAtolU, 3e-3, 10.0, 1e-5, 10.0},
  };
  static constexpr long kFineFactor = 16;
  static constexpr long kJacobianEveryStep = 4, kDqJacobian = 4, kDqJacobianEveryStep = 32;
  static constexpr double kMaxNominalTorque = 100.0;  // [N.m], without the actuator model

  // Read: real(row, out) reads a Float64 row's elements (false if refused), boolean(row) (false
  // if refused).
  // The Jacobian and LU work per CVODE step (see above): a new Jacobian and LU at every step
  // can be forced by integrator_jac_max_steps / _lsetup_max_steps below CVODE's defaults, a
  // small _dgamma_lsetup or restart_at_samples; a difference-quotient Jacobian (analytic off)
  // costs 37 right-hand sides.
  template <class Read>
  static long jacobian_factor(Read& read) {
    std::int32_t jac = 0, lsetup = 0;
    double dgamma[1] = {0};
    if (!read.integer(plant_var(PlantVar::kJacMaxSteps), jac) ||
        !read.integer(plant_var(PlantVar::kLsetupMaxSteps), lsetup) ||
        !read.real(plant_var(PlantVar::kDgammaLsetup), dgamma))
      return kOutside;
    const bool analytic = read.boolean(plant_var(PlantVar::kAnalyticJacobian));
    const bool every_step = read.boolean(plant_var(PlantVar::kRestartAtSamples)) || jac < 51 ||
                            lsetup < 20 || !(dgamma[0] >= 0.3);
    if (every_step) return analytic ? kJacobianEveryStep : kDqJacobianEveryStep;
    return analytic ? 1 : kDqJacobian;
  }

  template <class Read>
  static long step_cost(Read& read) {
    double x[12];
    // Not a readable instance (NULL, freed, foreign, or in no mode that steps): the FMU
    // refuses the doStep at once.
    if (!read.real(plant_var(PlantVar::kSamplePeriod), x)) return 0;
    const double h = x[0];
    const long jacobian = jacobian_factor(read);
    std::int32_t max_steps = 0;
    if (jacobian >= kOutside || !read.integer(plant_var(PlantVar::kMaxSteps), max_steps))
      return kOutside;
    // integrator_max_steps bounds any doStep: CVODE gives up after that many steps.
    const long capped = std::min<long>(max_steps, kOutside) * jacobian;
    return std::min(capped, nominal_cost(read, h) * jacobian);
  }

  // A doStep's cost with the default Jacobian settings from the boxes (kOutside outside).
  template <class Read>
  static long nominal_cost(Read& read, double h) {
    double x[12];
    long factor = 1;
    for (const Box& b : kBoxes) {
      if (!read.real(plant_var(b.id), x) || !(x[0] >= b.fine_lo && x[0] <= b.fine_hi))
        return kOutside;
      if (!(x[0] >= b.lo && x[0] <= b.hi)) factor = kFineFactor;
    }
    if (!read.boolean(plant_var(PlantVar::kActuator))) {
      if (!read.real(plant_var(PlantVar::kTauJoint), x)) return kOutside;
      for (const double t : x) {
        if (!(std::abs(t) <= kMaxNominalTorque)) return kOutside;
      }
    }
    long steps = std::max(1L, std::lround(h / 1e-3));  // about 1 step per 1 ms
    if (!read.real(plant_var(PlantVar::kMaxStep), x)) return kOutside;
    if (x[0] > 0.0) {  // at least h / max_step steps
      if (h / x[0] > static_cast<double>(kOutside)) return kOutside;
      steps = std::max(steps, static_cast<long>(std::ceil(h / x[0])));
    }
    return std::min(kOutside, factor * steps);
  }
};

#else

struct FuzzModel {
  using Tab = EstimatorTable;
  static constexpr const char* kName = "estimator";
  static std::string token() { return instantiation_token(); }
  static constexpr std::uint32_t kSamplePeriodVr = var(Var::kSamplePeriod).vr;

  // doSteps per input that the FMU would accept (those that run the estimator, about 1 ms each
  // under ASan + UBSan + coverage): with the initializations this bounds an input to some
  // 15 ms.
  static constexpr long kBudget = 8;
  static constexpr long kBuildCost = 0;
  static constexpr bool kReplayCosts = false;

  // A plausible input: a unit quaternion (w, x, y, z) near identity, small signals elsewhere.
  static double tick_input(const VariableDef& row, int element, std::uint8_t b) {
    const auto d = static_cast<std::int8_t>(b);
    if (row.id == Var::kQuatWB) return (element == 0 ? 1.0 : 0.0) + d / 512.0;
    return d / 64.0;
  }

  template <class Read>
  static long step_cost(Read& /*read*/) {
    return 1;
  }
};

#endif

// The work of one input so far (see above).
class Budget {
 public:
  // Charges `cost` units if they are left (true: make the call).
  bool charge(long cost) {
    if (used_ + cost > FuzzModel::kBudget) return false;
    used_ += cost;
    return true;
  }
  bool spent() const { return used_ >= FuzzModel::kBudget; }

 private:
  long used_ = 0;
};

}  // namespace footfall::fmu::fuzz
