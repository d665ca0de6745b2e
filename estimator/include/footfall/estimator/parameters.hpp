// The estimator's parameter table: one row per setting of EstimatorParams, the single source
// of its name, kind, unit, valid range, default and meaning.
//
// Conventions
// - `name` is the parameter's one name everywhere: the key under `estimator:` in a scenario
//   file (a dot is a nested map: "height.variance" is estimator: {height: {variance: V}}), the
//   command line's `--set estimator.<name>=V`, the estimator FMU's variable (FMI structured
//   naming), tune's search space, the JSON, and every message of validate().
// - `unit` is an FMI unit string ("m2" is m^2, "N.m" is N m); "" = dimensionless.
// - A range [lo, hi] with open or closed ends; infinite ends are written as such. The value
//   must also be finite. kInteger values are whole numbers in the range; kBoolean is 0 or 1;
//   kChoice is an index into `choices` (the FMU variable is that Int32, a scenario file writes
//   the choice's name).
// - Rules that couple two parameters are not rows; validate() checks them after the rows:
//     cutoff_hz < 0.5 / sample_period (continuous, discrete: Nyquist), or
//     cutoff_hz < 1 / (2 pi sample_period) (integral: the Euler pole 1 - lambda dt > 0);
//     hysteresis.off_level <= hysteresis.on_level.
// - `scenario`: false for the one row a scenario sets itself (sample_period = the scenario's
//   dt) and for start_in_stance (the loop starts standing); they are FMU parameters only.
// - The defaults are EstimatorParams{}'s: default_value(row) reads them through the row, so a
//   default written in a struct cannot disagree with the table.
//
// Adding a parameter: a member in its struct, one row here. The scenario reader, the FMU's
// variables and their XML, tune's bounds check and scenarios/README's table follow (a test
// checks the README against `footfall parameters --markdown`).
#pragma once

#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "footfall/estimator/estimator.hpp"

namespace footfall::estimator {

enum class ParamKind : int { kReal, kInteger, kBoolean, kChoice };

// Which sub-struct a row lives in (the sub-structs' own validate() checks their rows).
enum class ParamGroup : int { kObserver, kForceMap, kContact, kHysteresis, kFsm, kFriction };

struct ParamRange {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;
  constexpr bool contains(double v) const {
    if (!(v == v) || v == std::numeric_limits<double>::infinity() ||
        v == -std::numeric_limits<double>::infinity())
      return false;
    return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
  }
};

struct ParamDef {
  std::string_view name;
  ParamKind kind;
  ParamGroup group;
  std::string_view unit;
  ParamRange range;
  std::span<const std::string_view> choices;  // kChoice only
  std::string_view doc;
  double (*get)(const EstimatorParams&);
  void (*set)(EstimatorParams&, double);
  bool scenario = true;
};

namespace detail {
inline constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr ParamRange closed(double lo, double hi) { return {lo, hi, false, false}; }
constexpr ParamRange open(double lo, double hi) { return {lo, hi, true, true}; }
constexpr ParamRange lopen(double lo, double hi) { return {lo, hi, true, false}; }  // (lo, hi]
constexpr ParamRange ropen(double lo, double hi) { return {lo, hi, false, true}; }  // [lo, hi)
inline constexpr std::array<std::string_view, 3> kObserverChoices = {"continuous", "discrete",
                                                                     "integral"};
}  // namespace detail

// A row's accessor pair over one member.
#define FOOTFALL_PARAM_ACCESS(member)                                          \
  [](const EstimatorParams& p) { return static_cast<double>(p.member); },      \
      [](EstimatorParams& p, double v) { p.member = static_cast<decltype(p.member)>(v); }

// clang-format off
inline constexpr ParamDef kEstimatorParameters[] = {
  // ---- momentum observers (observer.hpp) ----
  {"observer", ParamKind::kChoice, ParamGroup::kObserver, "", detail::closed(0, 2), detail::kObserverChoices,
   "Momentum observer: continuous (eq. 3), discrete (eq. 10) or integral",
   [](const EstimatorParams& p) { return static_cast<double>(static_cast<int>(p.observer.kind)); },
   [](EstimatorParams& p, double v) { p.observer.kind = static_cast<ObserverKind>(static_cast<int>(v)); }},
  {"cutoff_hz", ParamKind::kReal, ParamGroup::kObserver, "Hz", detail::open(0, detail::kInf), {},
   "Observer cutoff frequency f_c (below 0.5 / sample_period; integral: 1 / (2 pi sample_period))",
   FOOTFALL_PARAM_ACCESS(observer.cutoff_hz)},
  {"sample_period", ParamKind::kReal, ParamGroup::kObserver, "s", detail::lopen(0, 1), {},
   "Estimator sample period (a scenario's is its sample period; an FMU's is the only accepted step size)",
   FOOTFALL_PARAM_ACCESS(observer.dt), false},
  // ---- foot-force map (foot_force.hpp) ----
  {"force_map.sigma_threshold", ParamKind::kReal, ParamGroup::kForceMap, "m", detail::lopen(0, 1), {},
   "Damped foot-force solve below this smallest singular value of J_leg",
   FOOTFALL_PARAM_ACCESS(force_map.sigma_threshold_m)},
  {"force_map.damping_max", ParamKind::kReal, ParamGroup::kForceMap, "m", detail::lopen(0, 1), {},
   "Damping of the foot-force solve at a singular J_leg",
   FOOTFALL_PARAM_ACCESS(force_map.damping_max_m)},
  {"force_map.sigma_valid", ParamKind::kReal, ParamGroup::kForceMap, "m", detail::lopen(0, 1), {},
   "Below this smallest singular value of J_leg the foot force is flagged invalid (force_valid)",
   FOOTFALL_PARAM_ACCESS(force_map.sigma_valid_m)},
  // ---- contact models, Table I and Section V-A (contact_model.hpp) ----
  {"phase.mu_c0", ParamKind::kReal, ParamGroup::kContact, "", detail::closed(-1, 2), {},
   "Phase model, stance: expected subphase of touchdown", FOOTFALL_PARAM_ACCESS(contact.phase.mu_c0)},
  {"phase.var_c0", ParamKind::kReal, ParamGroup::kContact, "", detail::lopen(0, 10), {},
   "Phase model: variance of mu_c0", FOOTFALL_PARAM_ACCESS(contact.phase.var_c0)},
  {"phase.mu_c1", ParamKind::kReal, ParamGroup::kContact, "", detail::closed(-1, 2), {},
   "Phase model, stance: expected subphase of lift-off", FOOTFALL_PARAM_ACCESS(contact.phase.mu_c1)},
  {"phase.var_c1", ParamKind::kReal, ParamGroup::kContact, "", detail::lopen(0, 10), {},
   "Phase model: variance of mu_c1", FOOTFALL_PARAM_ACCESS(contact.phase.var_c1)},
  {"phase.mu_cbar0", ParamKind::kReal, ParamGroup::kContact, "", detail::closed(-1, 2), {},
   "Phase model, swing: expected subphase of lift-off", FOOTFALL_PARAM_ACCESS(contact.phase.mu_cbar0)},
  {"phase.var_cbar0", ParamKind::kReal, ParamGroup::kContact, "", detail::lopen(0, 10), {},
   "Phase model: variance of mu_cbar0", FOOTFALL_PARAM_ACCESS(contact.phase.var_cbar0)},
  {"phase.mu_cbar1", ParamKind::kReal, ParamGroup::kContact, "", detail::closed(-1, 2), {},
   "Phase model, swing: expected subphase of touchdown", FOOTFALL_PARAM_ACCESS(contact.phase.mu_cbar1)},
  {"phase.var_cbar1", ParamKind::kReal, ParamGroup::kContact, "", detail::lopen(0, 10), {},
   "Phase model: variance of mu_cbar1", FOOTFALL_PARAM_ACCESS(contact.phase.var_cbar1)},
  {"height.mean", ParamKind::kReal, ParamGroup::kContact, "m", detail::closed(-100, 100), {},
   "Height model: mean ground height in World", FOOTFALL_PARAM_ACCESS(contact.height.mu_zg_m)},
  {"height.variance", ParamKind::kReal, ParamGroup::kContact, "m2", detail::lopen(0, 100), {},
   "Height model: ground height variance (roughness)", FOOTFALL_PARAM_ACCESS(contact.height.var_zg_m2)},
  {"force.mean", ParamKind::kReal, ParamGroup::kContact, "N", detail::closed(-1e5, 1e5), {},
   "Force model: mean vertical foot force at contact", FOOTFALL_PARAM_ACCESS(contact.force.mu_fc_N)},
  {"force.variance", ParamKind::kReal, ParamGroup::kContact, "N2", detail::lopen(0, 1e8), {},
   "Force model: variance of force.mean", FOOTFALL_PARAM_ACCESS(contact.force.var_fc_N2)},
  {"fusion.var_w", ParamKind::kReal, ParamGroup::kContact, "", detail::lopen(0, 1e6), {},
   "Kalman fusion: process noise variance Sigma_w (trust in the phase model)",
   FOOTFALL_PARAM_ACCESS(contact.fusion.var_w)},
  {"fusion.var_v1", ParamKind::kReal, ParamGroup::kContact, "", detail::lopen(0, 1e6), {},
   "Kalman fusion: height measurement noise variance Sigma_v1", FOOTFALL_PARAM_ACCESS(contact.fusion.var_v1)},
  {"fusion.var_v2", ParamKind::kReal, ParamGroup::kContact, "", detail::lopen(0, 1e6), {},
   "Kalman fusion: force measurement noise variance Sigma_v2", FOOTFALL_PARAM_ACCESS(contact.fusion.var_v2)},
  // ---- detection hysteresis (contact_model.hpp) ----
  {"hysteresis.on_level", ParamKind::kReal, ParamGroup::kHysteresis, "", detail::open(0, 1), {},
   "s_hat turns on when P(c) > on_level", FOOTFALL_PARAM_ACCESS(hysteresis.on_level)},
  {"hysteresis.off_level", ParamKind::kReal, ParamGroup::kHysteresis, "", detail::ropen(0, 1), {},
   "s_hat turns off when P(c) <= off_level (at most on_level)", FOOTFALL_PARAM_ACCESS(hysteresis.off_level)},
  // ---- event FSM (event_fsm.hpp) ----
  {"t_delay", ParamKind::kReal, ParamGroup::kFsm, "s", detail::closed(0, 10), {},
   "FSM: early contact held this long before stance (balance)", FOOTFALL_PARAM_ACCESS(fsm.t_delay_s)},
  {"search_timeout", ParamKind::kReal, ParamGroup::kFsm, "s", detail::lopen(0, 100), {},
   "FSM: late contact or contact lost becomes contact timeout after this long",
   FOOTFALL_PARAM_ACCESS(fsm.search_timeout_s)},
  {"hold_every_contact", ParamKind::kBoolean, ParamGroup::kFsm, "", detail::closed(0, 1), {},
   "FSM: every touchdown (also on time or late) is held t_delay before balance (the paper's rule)",
   FOOTFALL_PARAM_ACCESS(fsm.hold_every_contact)},
  {"start_in_stance", ParamKind::kBoolean, ParamGroup::kFsm, "", detail::closed(0, 1), {},
   "FSM and s_hat start in stance (robot standing)", FOOTFALL_PARAM_ACCESS(fsm.start_in_stance), false},
  {"log_capacity", ParamKind::kInteger, ParamGroup::kFsm, "", detail::closed(1, 1 << 20), {},
   "FSM transition ring-buffer capacity (part of the estimator's state)", FOOTFALL_PARAM_ACCESS(fsm.log_capacity)},
  // ---- joint-friction compensation (friction_compensation.hpp) ----
  {"friction_compensation.enabled", ParamKind::kBoolean, ParamGroup::kFriction, "", detail::closed(0, 1), {},
   "Subtract nominal joint friction (viscous + smoothed Coulomb) from the observers' torque input",
   FOOTFALL_PARAM_ACCESS(friction_compensation.enabled)},
  {"friction_compensation.damping", ParamKind::kReal, ParamGroup::kFriction, "N.m.s/rad", detail::closed(0, 1e6), {},
   "Friction compensation: viscous coefficient b", FOOTFALL_PARAM_ACCESS(friction_compensation.damping)},
  {"friction_compensation.dry", ParamKind::kReal, ParamGroup::kFriction, "N.m", detail::closed(0, 1e6), {},
   "Friction compensation: Coulomb torque f_c", FOOTFALL_PARAM_ACCESS(friction_compensation.dry)},
  {"friction_compensation.velocity", ParamKind::kReal, ParamGroup::kFriction, "rad/s", detail::lopen(0, 1e6), {},
   "Friction compensation: tanh smoothing velocity v", FOOTFALL_PARAM_ACCESS(friction_compensation.velocity)},
  {"friction_compensation.scale", ParamKind::kReal, ParamGroup::kFriction, "", detail::closed(0, 10), {},
   "Friction compensation: mismatch factor s on both terms", FOOTFALL_PARAM_ACCESS(friction_compensation.scale)},
};
// clang-format on
#undef FOOTFALL_PARAM_ACCESS

inline constexpr std::span<const ParamDef> estimator_parameters() { return kEstimatorParameters; }

// The row named `name`, or nullptr. constexpr: the FMU's variable rows are built from it.
constexpr const ParamDef* find_estimator_parameter(std::string_view name) {
  for (const ParamDef& p : kEstimatorParameters)
    if (p.name == name) return &p;
  return nullptr;
}

// The row by name; a name not in the table does not compile (constant evaluation throws).
consteval const ParamDef& estimator_parameter(std::string_view name) {
  const ParamDef* p = find_estimator_parameter(name);
  if (p == nullptr) throw "not an estimator parameter";
  return *p;
}

constexpr double default_value(const ParamDef& p) { return p.get(EstimatorParams{}); }

// The range alone: "(0, 100]", "> 0", "[1, 1048576]" (kReal, kInteger), "" otherwise.
std::string range_text(const ParamDef& p);
// "in (0, 100] m2" (kReal, kInteger), "true or false", "0 (continuous), 1 (discrete) or 2 (integral)".
std::string rule_text(const ParamDef& p);
// A value as written in a scenario file: the number (%.10g), true / false, or the choice name.
std::string value_text(const ParamDef& p, double v);

// Whether v is allowed for the row on its own (range, finiteness, whole number, choice index).
bool allowed(const ParamDef& p, double v);

// The first row whose value is not allowed, then the rules across rows, in table order; only
// rows of `group` when given. nullopt: everything valid.
struct ParameterProblem {
  const ParamDef* param;  // the row the message names
  double value;
  std::string rule;       // what the value must be: "in (0, 100] m2", "< 500 Hz (Nyquist)"
};
std::optional<ParameterProblem> find_problem(const EstimatorParams& params,
                                             std::optional<ParamGroup> group = std::nullopt);

}  // namespace footfall::estimator
