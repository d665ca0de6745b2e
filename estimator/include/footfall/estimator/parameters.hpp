// The estimator's parameter tables: one row per setting of EstimatorParams (and a second
// table for the trunk-state Kalman filter, StateEstimatorParams, below), the single source of
// each setting's name, kind, unit, valid range, default and meaning.
//
// Conventions
// - `name` is the parameter's one name everywhere: the key under `estimator:` in a scenario
//   file (a dot is a nested map: "height.variance" is estimator: {height: {variance: V}}), the
//   command line's `--set estimator.<name>=V`, the estimator FMU's variable (FMI structured
//   naming), tune's search space, the JSON, and every message of validate().
// - Rows, ranges, kinds, units and defaults follow param_table.hpp.
// - Rules that couple two parameters are not rows; validate() checks them after the rows:
//     cutoff_hz < 0.5 / sample_period (continuous, discrete: Nyquist), or
//     cutoff_hz < 1 / (2 pi sample_period) (integral: the Euler pole 1 - lambda dt > 0);
//     hysteresis.off_level <= hysteresis.on_level.
// - `scenario`: false for the rows the loop sets itself (sample_period = the scenario's dt,
//   start_in_stance: the loop starts standing, state_estimator.foot_height: the robot's foot
//   radius); they are FMU parameters only.
// - The defaults are the structs' (P{}): default_value(row) reads them through the row, so a
//   default written in a struct cannot disagree with the table.
//
// Adding a parameter: a member in its struct, one row here, and an FMU row
// (fmu/include/footfall/fmu/variables.hpp: detail::estimator_row(Var, name, vr); a
// static_assert there refuses a row without one). The scenario reader, the FMU's
// params_from and its XML, the importer, tune's bounds check, the run JSON and
// scenarios/README's table follow (a test checks the README against `footfall parameters`).
#pragma once

#include <array>
#include <optional>
#include <span>
#include <string_view>

#include "footfall/estimator/estimator.hpp"
#include "footfall/estimator/param_table.hpp"
#include "footfall/estimator/state_estimator.hpp"

namespace footfall::estimator {

// Which sub-struct a row lives in (the sub-structs' own validate() checks their rows).
enum class ParamGroup : int { kObserver, kForceMap, kContact, kHysteresis, kFsm, kFriction, kStateEstimator };

using ParamDef = ParamRow<EstimatorParams, ParamGroup>;
using StateParamDef = ParamRow<StateEstimatorParams, ParamGroup>;

namespace detail {
inline constexpr std::array<std::string_view, 3> kObserverChoices = {"continuous", "discrete",
                                                                     "integral"};
}  // namespace detail

#define FOOTFALL_PARAM_ACCESS(member) FOOTFALL_PARAM_ACCESS_OF(EstimatorParams, member)
#define FOOTFALL_STATE_ACCESS(member) FOOTFALL_PARAM_ACCESS_OF(StateEstimatorParams, member)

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

// The trunk-state Kalman filter's table (state_estimator.hpp). A scenario file writes these
// under `sensors:` ("state_estimator.accel_noise" is sensors: {state_estimator: {accel_noise:
// V}}); the estimator FMU's variable has the name as it is. dt and gravity are not rows: they
// are the estimator's sample_period and the model's gravity. Units with a square root of time
// are in the doc ("" as an FMI unit).
inline constexpr StateParamDef kStateEstimatorParameters[] = {
  {"state_estimator.accel_noise", ParamKind::kReal, ParamGroup::kStateEstimator, "m/s2", detail::closed(0, 1e3), {},
   "Kalman filter: white trunk acceleration, per-sample std (process noise)", FOOTFALL_STATE_ACCESS(accel_noise_std)},
  {"state_estimator.position_noise", ParamKind::kReal, ParamGroup::kStateEstimator, "", detail::closed(0, 1e3), {},
   "Kalman filter: extra trunk position random walk [m/sqrt(s)]", FOOTFALL_STATE_ACCESS(position_noise_std)},
  {"state_estimator.foot_stance_noise", ParamKind::kReal, ParamGroup::kStateEstimator, "", detail::lopen(0, 1e3), {},
   "Kalman filter: foot random walk in stance [m/sqrt(s)]", FOOTFALL_STATE_ACCESS(foot_stance_noise_std)},
  {"state_estimator.foot_swing_noise", ParamKind::kReal, ParamGroup::kStateEstimator, "", detail::lopen(0, 1e3), {},
   "Kalman filter: foot random walk in swing [m/sqrt(s)]", FOOTFALL_STATE_ACCESS(foot_swing_noise_std)},
  {"state_estimator.accel_bias_states", ParamKind::kBoolean, ParamGroup::kStateEstimator, "", detail::closed(0, 1), {},
   "Kalman filter: estimate the accelerometer bias (3 extra states; false: the 18-state filter)",
   FOOTFALL_STATE_ACCESS(estimate_accel_bias)},
  {"state_estimator.accel_bias_noise", ParamKind::kReal, ParamGroup::kStateEstimator, "", detail::closed(0, 1e3), {},
   "Kalman filter: accelerometer bias random walk [m/s2/sqrt(s)]", FOOTFALL_STATE_ACCESS(accel_bias_noise_std)},
  {"state_estimator.initial_accel_bias_std", ParamKind::kReal, ParamGroup::kStateEstimator, "m/s2", detail::lopen(0, 1e3), {},
   "Kalman filter: initial accelerometer bias std", FOOTFALL_STATE_ACCESS(initial_accel_bias_std)},
  {"state_estimator.kinematic_position_std", ParamKind::kReal, ParamGroup::kStateEstimator, "m", detail::lopen(0, 1), {},
   "Kalman filter: leg-kinematics foot position noise", FOOTFALL_STATE_ACCESS(kinematic_position_std)},
  {"state_estimator.kinematic_velocity_stance_std", ParamKind::kReal, ParamGroup::kStateEstimator, "m/s", detail::lopen(0, 1e4), {},
   "Kalman filter: leg-kinematics velocity noise of a leg in contact", FOOTFALL_STATE_ACCESS(kinematic_velocity_stance_std)},
  {"state_estimator.kinematic_velocity_swing_std", ParamKind::kReal, ParamGroup::kStateEstimator, "m/s", detail::lopen(0, 1e4), {},
   "Kalman filter: leg-kinematics velocity noise of a leg in swing", FOOTFALL_STATE_ACCESS(kinematic_velocity_swing_std)},
  {"state_estimator.foot_height_rows", ParamKind::kBoolean, ParamGroup::kStateEstimator, "", detail::closed(0, 1), {},
   "Kalman filter: stance-foot height rows (flat ground at World z = 0)", FOOTFALL_STATE_ACCESS(use_foot_height)},
  {"state_estimator.foot_height", ParamKind::kReal, ParamGroup::kStateEstimator, "m", detail::closed(-100, 100), {},
   "Kalman filter: height of a stance foot's contact point above World z = 0 (flat ground; each leg's foot point is its foot radius higher)",
   FOOTFALL_STATE_ACCESS(foot_height), false},
  {"state_estimator.foot_height_stance_std", ParamKind::kReal, ParamGroup::kStateEstimator, "m", detail::lopen(0, 1e4), {},
   "Kalman filter: foot-height noise in stance", FOOTFALL_STATE_ACCESS(foot_height_stance_std)},
  {"state_estimator.foot_height_swing_std", ParamKind::kReal, ParamGroup::kStateEstimator, "m", detail::lopen(0, 1e4), {},
   "Kalman filter: foot-height noise in swing", FOOTFALL_STATE_ACCESS(foot_height_swing_std)},
  {"state_estimator.initial_position_std", ParamKind::kReal, ParamGroup::kStateEstimator, "m", detail::lopen(0, 1e3), {},
   "Kalman filter: initial trunk position std", FOOTFALL_STATE_ACCESS(initial_position_std)},
  {"state_estimator.initial_velocity_std", ParamKind::kReal, ParamGroup::kStateEstimator, "m/s", detail::lopen(0, 1e3), {},
   "Kalman filter: initial trunk velocity std", FOOTFALL_STATE_ACCESS(initial_velocity_std)},
  {"state_estimator.initial_foot_std", ParamKind::kReal, ParamGroup::kStateEstimator, "m", detail::lopen(0, 1e3), {},
   "Kalman filter: initial foot position std", FOOTFALL_STATE_ACCESS(initial_foot_std)},
};
// clang-format on
#undef FOOTFALL_PARAM_ACCESS
#undef FOOTFALL_STATE_ACCESS

inline constexpr std::span<const ParamDef> estimator_parameters() { return kEstimatorParameters; }
inline constexpr std::span<const StateParamDef> state_estimator_parameters() {
  return kStateEstimatorParameters;
}

// The row named `name`, or nullptr. constexpr: the FMU's variable rows are built from it.
constexpr const ParamDef* find_estimator_parameter(std::string_view name) {
  return find_row(estimator_parameters(), name);
}
constexpr const StateParamDef* find_state_estimator_parameter(std::string_view name) {
  return find_row(state_estimator_parameters(), name);
}

// The first row (of `group` when given) whose value is not allowed, then the rules across rows,
// in table order. nullopt: everything valid.
using ParameterProblem = ParamProblem<EstimatorParams, ParamGroup>;
std::optional<ParameterProblem> find_problem(const EstimatorParams& params,
                                             std::optional<ParamGroup> group = std::nullopt);
// The Kalman filter's rows (dt and gravity are checked by validate(StateEstimatorParams)).
std::optional<ParamProblem<StateEstimatorParams, ParamGroup>> find_problem(const StateEstimatorParams& params);

}  // namespace footfall::estimator
