// The controller's parameter table: one row per setting of ControllerParams that a scenario
// file and `--set` give (under `controller:`), the single source of its key, kind, unit,
// scenario range, default and meaning; the scenario reader, `footfall parameters`,
// scenarios/README.md's table (checked by a test) and the run JSON's parameters.controller
// follow it.
//
// Conventions (rows, ranges and defaults: estimator/param_table.hpp)
// - `name` is the key below `controller:` ("swing.kp" is controller: {swing: {kp: [x, y, z]}}).
// - The 3-vectors (gains per World axis, the balance inertia and COM) are VectorParamRow
//   rows: a sequence of 3 numbers, each in the range.
// - The ranges are the scenario file's (sane bounds for a legged robot's controller); the
//   structs' validate() keeps its own, wider, rules (e.g. > 0) for C++ callers, and runs on
//   the assembled configuration.
// - Not rows: controller.mode (the scenario's run mode, with `modes:`), the gait (`gait:`),
//   the foothold centres p_BH and effort limits (derived from the robot, robot_defaults.hpp),
//   and the collision-retry settings of SwingParams, which no scenario sets. For a URDF other
//   than the embedded Cheetah 3 the balance mass, inertia and COM are derived from the robot
//   before the file's keys are read (a key given overrides them); the table's defaults are
//   Cheetah 3's.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "footfall/control/locomotion.hpp"
#include "footfall/estimator/param_table.hpp"

namespace footfall::control {

// The section below `controller:` a row is in.
enum class ControllerGroup : int { kTargets, kStance, kSwing, kEvent, kBalance };

using ControllerParamDef = estimator::ParamRow<ControllerParams, ControllerGroup>;
using ControllerVectorDef = estimator::VectorParamRow<ControllerParams, ControllerGroup>;

#define FOOTFALL_CONTROL_ACCESS(member) FOOTFALL_PARAM_ACCESS_OF(ControllerParams, member)
#define FOOTFALL_CONTROL_VECTOR(member) FOOTFALL_VECTOR_ACCESS_OF(ControllerParams, member)

// clang-format off
inline constexpr ControllerParamDef kControllerParameters[] = {
  {"max_accel", estimator::ParamKind::kReal, ControllerGroup::kTargets, "m/s2", estimator::detail::lopen(0, 100), {},
   "Acceleration limit from the commanded velocity to the trunk targets", FOOTFALL_CONTROL_ACCESS(max_accel)},
  {"max_yaw_accel", estimator::ParamKind::kReal, ControllerGroup::kTargets, "rad/s2", estimator::detail::lopen(0, 100), {},
   "Yaw-rate acceleration limit of the trunk targets", FOOTFALL_CONTROL_ACCESS(max_yaw_accel)},
  {"unload_fraction", estimator::ParamKind::kReal, ControllerGroup::kStance, "", estimator::detail::closed(0, 0.5), {},
   "Stance unloading: over this last fraction of a scheduled stance the leg's normal-force bound ramps to "
   "balance.fz_min (0 = off)", FOOTFALL_CONTROL_ACCESS(unload_fraction)},
  {"stance_fz_min", estimator::ParamKind::kReal, ControllerGroup::kStance, "N", estimator::detail::closed(0, 1e4), {},
   "Minimum normal force of a balance leg outside its unloading ramp", FOOTFALL_CONTROL_ACCESS(stance_fz_min)},
  {"swing.apex_height", estimator::ParamKind::kReal, ControllerGroup::kSwing, "m", estimator::detail::closed(0, 0.4), {},
   "Swing apex above the higher of lift-off and foothold", FOOTFALL_CONTROL_ACCESS(swing.apex_height)},
  {"swing.touchdown_depth", estimator::ParamKind::kReal, ControllerGroup::kSwing, "m", estimator::detail::closed(0, 0.1), {},
   "The swing's end target this far below the ground (MIT's swing aims a few mm below)",
   FOOTFALL_CONTROL_ACCESS(swing.touchdown_depth)},
  {"swing.ff_mass", estimator::ParamKind::kReal, ControllerGroup::kSwing, "kg", estimator::detail::closed(0, 20), {},
   "Swing feed-forward: the foot's apparent mass times the trajectory's acceleration", FOOTFALL_CONTROL_ACCESS(swing.ff_mass)},
  {"swing.foothold_kv", estimator::ParamKind::kReal, ControllerGroup::kSwing, "s", estimator::detail::closed(0, 1), {},
   "Foothold velocity-error gain k_v", FOOTFALL_CONTROL_ACCESS(swing.foothold.k_v)},
  {"swing.max_reach", estimator::ParamKind::kReal, ControllerGroup::kSwing, "m", estimator::detail::lopen(0, 1), {},
   "Foothold: largest horizontal distance from the hip", FOOTFALL_CONTROL_ACCESS(swing.foothold.max_reach)},
  {"event.extend_speed", estimator::ParamKind::kReal, ControllerGroup::kEvent, "m/s", estimator::detail::lopen(0, 10), {},
   "Event mode, late contact: the leg's descent speed searching for the ground", FOOTFALL_CONTROL_ACCESS(event.extend_speed)},
  {"event.max_extend", estimator::ParamKind::kReal, ControllerGroup::kEvent, "m", estimator::detail::lopen(0, 1), {},
   "Event mode, late contact: deepest search target below the anchor", FOOTFALL_CONTROL_ACCESS(event.max_extend)},
  {"event.hold_press", estimator::ParamKind::kReal, ControllerGroup::kEvent, "N", estimator::detail::closed(0, 1e4), {},
   "Event mode: a held foot on a detected contact is pressed down with this force", FOOTFALL_CONTROL_ACCESS(event.hold_press)},
  {"balance.mu", estimator::ParamKind::kReal, ControllerGroup::kBalance, "", estimator::detail::lopen(0, 5), {},
   "Balance QP: friction coefficient of the force pyramid", FOOTFALL_CONTROL_ACCESS(balance.mu)},
  {"balance.fz_min", estimator::ParamKind::kReal, ControllerGroup::kBalance, "N", estimator::detail::closed(0, 1e4), {},
   "Balance QP: normal-force lower bound of a stance leg", FOOTFALL_CONTROL_ACCESS(balance.fz_min)},
  {"balance.fz_max", estimator::ParamKind::kReal, ControllerGroup::kBalance, "N", estimator::detail::lopen(0, 1e5), {},
   "Balance QP: normal-force upper bound of a stance leg", FOOTFALL_CONTROL_ACCESS(balance.fz_max)},
  {"balance.max_position_error", estimator::ParamKind::kReal, ControllerGroup::kBalance, "m", estimator::detail::lopen(0, 10), {},
   "Balance: clip of the trunk position error", FOOTFALL_CONTROL_ACCESS(balance.max_position_error)},
  {"balance.mass", estimator::ParamKind::kReal, ControllerGroup::kBalance, "kg", estimator::detail::lopen(0, 1e4), {},
   "Balance model: whole-robot mass (derived from another URDF)", FOOTFALL_CONTROL_ACCESS(balance.mass)},
};

inline constexpr ControllerVectorDef kControllerVectorParameters[] = {
  {"stance_damping", ControllerGroup::kStance, "N.s/m", estimator::detail::closed(0, 1e4), 3,
   "Foot damping of a stance leg per World axis", FOOTFALL_CONTROL_VECTOR(stance_damping)},
  {"swing.kp", ControllerGroup::kSwing, "N/m", estimator::detail::closed(0, 1e5), 3,
   "Swing impedance stiffness per World axis", FOOTFALL_CONTROL_VECTOR(swing.gains.kp)},
  {"swing.kd", ControllerGroup::kSwing, "N.s/m", estimator::detail::closed(0, 1e4), 3,
   "Swing impedance damping per World axis", FOOTFALL_CONTROL_VECTOR(swing.gains.kd)},
  {"event.hold_kp", ControllerGroup::kEvent, "N/m", estimator::detail::closed(0, 1e5), 3,
   "Event mode: stiffness of a held foot to its held point", FOOTFALL_CONTROL_VECTOR(event.hold_gains.kp)},
  {"event.hold_kd", ControllerGroup::kEvent, "N.s/m", estimator::detail::closed(0, 1e4), 3,
   "Event mode: damping of a held foot", FOOTFALL_CONTROL_VECTOR(event.hold_gains.kd)},
  {"balance.kp_p", ControllerGroup::kBalance, "1/s2", estimator::detail::closed(0, 1e5), 3,
   "Balance: trunk position gain per axis", FOOTFALL_CONTROL_VECTOR(balance.kp_p)},
  {"balance.kd_p", ControllerGroup::kBalance, "1/s", estimator::detail::closed(0, 1e4), 3,
   "Balance: trunk velocity gain per axis", FOOTFALL_CONTROL_VECTOR(balance.kd_p)},
  {"balance.kp_R", ControllerGroup::kBalance, "1/s2", estimator::detail::closed(0, 1e5), 3,
   "Balance: trunk orientation gain per axis", FOOTFALL_CONTROL_VECTOR(balance.kp_R)},
  {"balance.kd_w", ControllerGroup::kBalance, "1/s", estimator::detail::closed(0, 1e4), 3,
   "Balance: trunk angular-velocity gain per axis", FOOTFALL_CONTROL_VECTOR(balance.kd_w)},
  {"balance.inertia", ControllerGroup::kBalance, "kg.m2", estimator::detail::lopen(0, 1e4), 3,
   "Balance model: whole-robot principal inertia about the COM, trunk axes (derived from another URDF)",
   FOOTFALL_CONTROL_VECTOR(balance.inertia_B)},
  {"balance.p_BCom", ControllerGroup::kBalance, "m", estimator::detail::closed(-10, 10), 3,
   "Balance model: COM in the trunk frame (derived from another URDF)", FOOTFALL_CONTROL_VECTOR(balance.p_BCom)},
};
// clang-format on
#undef FOOTFALL_CONTROL_ACCESS
#undef FOOTFALL_CONTROL_VECTOR

inline constexpr std::span<const ControllerParamDef> controller_parameters() { return kControllerParameters; }
inline constexpr std::span<const ControllerVectorDef> controller_vector_parameters() {
  return kControllerVectorParameters;
}

// The first scalar row outside its scenario range, else the first vector element outside its
// row's: "parameter swing.kp[2] = -1 is outside its range: must be in [0, 100000] N/m".
// nullopt: every row in range.
std::optional<std::string> find_problem(const ControllerParams& params);

}  // namespace footfall::control
