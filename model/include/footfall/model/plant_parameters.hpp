// The plant unit's parameter table: one row per setting of the plant (drives, foot contact,
// sensors, integrator) that a scenario file, `--set` and the plant FMU share; the single source
// of each setting's name, kind, unit, valid range, default and meaning.
//
// Conventions (rows, ranges and defaults: estimator/param_table.hpp)
// - `name` is the setting's one name: the scenario file's key path from the file's root
//   ("contact.stiffness" is contact: {stiffness: V}; "sensors.noise.torque" is sensors:
//   {noise: {torque: V}}), `--set contact.stiffness=V`, the plant FMU's variable (FMI
//   structured naming), the run JSON, and every message.
// - The struct is PlantParams below: the model's own structs (ContactParams, SensorParams,
//   IntegratorConfig) and the drive options of ModelOptions. The row sample_period is
//   SensorParams' dt (a scenario's dt: not a scenario row). SensorParams' seed, gravity and
//   gear_ratio are not rows: the loop sets the first two (the FMU has its own seed and
//   gravity), the gear ratios are per joint (a scenario file's sensors.gear_ratio; the FMU
//   uses SensorParams' Cheetah 3 ratios).
// - sensors.encoder_counts = 0 means "not given": the URDF's <footfall:encoder
//   counts_per_motor_rev>, else SensorParams' 4096 (robot_defaults.hpp in scenarios/, and the
//   plant FMU, resolve it).
// - The rule across rows, checked after the rows: sensors.velocity_cutoff_hz < 0.5 /
//   sample_period (Nyquist), or 0 (off). sample_period is not a scenario row (the scenario's
//   dt); it is the FMU's.
//
// Adding a plant setting: a member (in its model struct), one row here, and an FMU row
// (fmu/include/footfall/fmu/plant_variables.hpp: detail::plant_row(PlantVar, name, vr); a
// static_assert there refuses a row without one). The scenario reader, the FMU's
// configuration and its XML, the importer (fmu_plant.hpp), the run JSON and scenarios/README's
// table follow.
#pragma once

#include <array>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "footfall/estimator/param_table.hpp"
#include "footfall/model/contact.hpp"
#include "footfall/model/plant.hpp"
#include "footfall/model/sensors.hpp"

namespace footfall::model {

struct PlantParams {
  // Drives and joints (ModelOptions' fields of the same names).
  bool joint_friction = true;
  RotorModel rotors = RotorModel::kExact;  // kExact or kLumped (kArmature is estimator-only)
  bool actuator = true;
  double joint_limit_scale = 1.0;
  ContactParams contact;
  SensorParams sensors;
  // sensors.encoder_counts was given (> 0): it overrides the URDF's <footfall:encoder>.
  bool encoder_counts_given = false;
  IntegratorConfig integrator;

  // ModelOptions with these drive settings and `gravity` (the others at their defaults).
  ModelOptions model_options(double gravity) const;
  // The encoder rule, in one place: sensors.encoder_counts when given, else the robot's stated
  // counts (`stated` > 0: stated_encoder_counts() of robot_description.hpp), else
  // SensorParams' 4096. Call once the robot is known; a given value is kept.
  void use_stated_encoder_counts(int stated);
};

// The section of a scenario file a row is in (its name's first part).
enum class PlantGroup : int { kLoop, kRobot, kContact, kSensors, kIntegrator };

using PlantParamDef = estimator::ParamRow<PlantParams, PlantGroup>;
using PlantVectorDef = estimator::VectorParamRow<PlantParams, PlantGroup>;

namespace detail {
inline constexpr std::array<std::string_view, 2> kRotorChoices = {"exact", "lumped"};
inline constexpr std::array<std::string_view, 2> kRhsChoices = {"simbody", "eigen"};
}  // namespace detail

#define FOOTFALL_PLANT_ACCESS(member) FOOTFALL_PARAM_ACCESS_OF(PlantParams, member)

// clang-format off
inline constexpr PlantParamDef kPlantParameters[] = {
  {"sample_period", estimator::ParamKind::kReal, PlantGroup::kLoop, "s", estimator::detail::lopen(0, 1), {},
   "Plant sample period h (a scenario's is its dt; the FMU's is the only accepted step size)",
   FOOTFALL_PLANT_ACCESS(sensors.dt), false},
  // ---- robot: drives and joints (plant.hpp ModelOptions) ----
  {"robot.joint_friction", estimator::ParamKind::kBoolean, PlantGroup::kRobot, "", estimator::detail::closed(0, 1), {},
   "Joint damping and dry friction from the URDF dynamics elements in the plant (the estimator does not model them)",
   FOOTFALL_PLANT_ACCESS(joint_friction)},
  {"robot.rotors", estimator::ParamKind::kChoice, PlantGroup::kRobot, "", estimator::detail::closed(0, 1), detail::kRotorChoices,
   "Rotors of the URDF's transmissions in the plant: exact (spinning bodies) or lumped (welded, no spin)",
   [](const PlantParams& p) { return p.rotors == RotorModel::kLumped ? 1.0 : 0.0; },
   [](PlantParams& p, double v) { p.rotors = v != 0.0 ? RotorModel::kLumped : RotorModel::kExact; }},
  {"robot.actuator", estimator::ParamKind::kBoolean, PlantGroup::kRobot, "", estimator::detail::closed(0, 1), {},
   "MIT's actuator model (voltage and torque limits, back-EMF) on the joints with a footfall:motor element",
   FOOTFALL_PLANT_ACCESS(actuator)},
  {"robot.joint_limit_scale", estimator::ParamKind::kReal, PlantGroup::kRobot, "", estimator::detail::closed(0, 100), {},
   "Stiffness scale of the joint-limit spring past the URDF joint limits (0 = off)", FOOTFALL_PLANT_ACCESS(joint_limit_scale)},
  // ---- contact: the feet on the ground (contact.hpp) ----
  {"contact.stiffness", estimator::ParamKind::kReal, PlantGroup::kContact, "N/m", estimator::detail::lopen(0, 1e8), {},
   "Foot contact stiffness k (Hunt-Crossley)", FOOTFALL_PLANT_ACCESS(contact.stiffness)},
  {"contact.dissipation", estimator::ParamKind::kReal, PlantGroup::kContact, "s/m", estimator::detail::closed(0, 100), {},
   "Foot contact dissipation c (Hunt-Crossley)", FOOTFALL_PLANT_ACCESS(contact.dissipation)},
  {"contact.friction_coefficient", estimator::ParamKind::kReal, PlantGroup::kContact, "", estimator::detail::closed(0, 5), {},
   "Coulomb friction coefficient mu of the feet", FOOTFALL_PLANT_ACCESS(contact.friction_coefficient)},
  {"contact.slip_velocity", estimator::ParamKind::kReal, PlantGroup::kContact, "m/s", estimator::detail::lopen(0, 1), {},
   "Regularization velocity of the friction law", FOOTFALL_PLANT_ACCESS(contact.slip_velocity)},
  // ---- sensors (sensors.hpp) ----
  {"sensors.encoder_counts", estimator::ParamKind::kInteger, PlantGroup::kSensors, "", estimator::detail::closed(0, 1 << 30), {},
   "Encoder counts per motor revolution N (0: the URDF's footfall:encoder element, else 4096); one count of joint j is "
   "2 pi / (N x gear ratio j)",
   [](const PlantParams& p) {
     return p.encoder_counts_given ? static_cast<double>(p.sensors.encoder_counts_per_motor_rev) : 0.0;
   },
   [](PlantParams& p, double v) {
     p.encoder_counts_given = v != 0.0;
     p.sensors.encoder_counts_per_motor_rev =
         v != 0.0 ? static_cast<int>(v) : SensorParams{}.encoder_counts_per_motor_rev;
   }},
  {"sensors.velocity_cutoff_hz", estimator::ParamKind::kReal, PlantGroup::kSensors, "Hz", estimator::detail::ropen(0, estimator::detail::kInf), {},
   "Cutoff of the low-pass on the differenced joint rates (0 = off; below 0.5 / sample_period)",
   FOOTFALL_PLANT_ACCESS(sensors.velocity_cutoff_hz)},
  {"sensors.noise.torque", estimator::ParamKind::kReal, PlantGroup::kSensors, "N.m", estimator::detail::closed(0, 100), {},
   "Measured joint torques: white-noise std", FOOTFALL_PLANT_ACCESS(sensors.tau_noise_std)},
  {"sensors.noise.orientation", estimator::ParamKind::kReal, PlantGroup::kSensors, "rad", estimator::detail::closed(0, 1), {},
   "IMU attitude: white-noise std per trunk axis", FOOTFALL_PLANT_ACCESS(sensors.orientation_noise_std)},
  {"sensors.noise.gyro", estimator::ParamKind::kReal, PlantGroup::kSensors, "rad/s", estimator::detail::closed(0, 10), {},
   "Gyro: white-noise std per axis and sample", FOOTFALL_PLANT_ACCESS(sensors.gyro_noise_std)},
  {"sensors.noise.gyro_bias", estimator::ParamKind::kReal, PlantGroup::kSensors, "rad/s", estimator::detail::closed(0, 10), {},
   "Gyro: bias std per axis (drawn once per run)", FOOTFALL_PLANT_ACCESS(sensors.gyro_bias_std)},
  {"sensors.noise.position", estimator::ParamKind::kReal, PlantGroup::kSensors, "m", estimator::detail::closed(0, 1), {},
   "Trunk position sensor p_WB: white-noise std", FOOTFALL_PLANT_ACCESS(sensors.position_noise_std)},
  {"sensors.noise.velocity", estimator::ParamKind::kReal, PlantGroup::kSensors, "m/s", estimator::detail::closed(0, 10), {},
   "Trunk velocity sensor v_WB: white-noise std", FOOTFALL_PLANT_ACCESS(sensors.velocity_noise_std)},
  {"sensors.noise.accel", estimator::ParamKind::kReal, PlantGroup::kSensors, "m/s2", estimator::detail::closed(0, 100), {},
   "Accelerometer: white-noise std per axis and sample", FOOTFALL_PLANT_ACCESS(sensors.accel_noise_std)},
  {"sensors.noise.accel_bias", estimator::ParamKind::kReal, PlantGroup::kSensors, "m/s2", estimator::detail::closed(0, 100), {},
   "Accelerometer: bias std per axis (drawn once per run)", FOOTFALL_PLANT_ACCESS(sensors.accel_bias_std)},
  // ---- integrator: CVODE between samples (plant.hpp IntegratorConfig) ----
  {"integrator.rtol", estimator::ParamKind::kReal, PlantGroup::kIntegrator, "", estimator::detail::lopen(0, 0.1), {},
   "CVODE relative tolerance", FOOTFALL_PLANT_ACCESS(integrator.rtol)},
  {"integrator.atol_q", estimator::ParamKind::kReal, PlantGroup::kIntegrator, "", estimator::detail::lopen(0, 1), {},
   "CVODE absolute tolerance on q [rad or m]", FOOTFALL_PLANT_ACCESS(integrator.atol_q)},
  {"integrator.atol_u", estimator::ParamKind::kReal, PlantGroup::kIntegrator, "", estimator::detail::lopen(0, 10), {},
   "CVODE absolute tolerance on u [rad/s or m/s]", FOOTFALL_PLANT_ACCESS(integrator.atol_u)},
  {"integrator.max_steps", estimator::ParamKind::kInteger, PlantGroup::kIntegrator, "", estimator::detail::closed(1, 1e8), {},
   "CVODE steps per sample before the step fails (CV_TOO_MUCH_WORK): bounds the work of one sample",
   FOOTFALL_PLANT_ACCESS(integrator.max_steps)},
  {"integrator.max_step", estimator::ParamKind::kReal, PlantGroup::kIntegrator, "s", estimator::detail::closed(0, 1), {},
   "CVODE's largest internal step (0 = no limit)", FOOTFALL_PLANT_ACCESS(integrator.max_step)},
  {"integrator.project_quaternion", estimator::ParamKind::kBoolean, PlantGroup::kIntegrator, "", estimator::detail::closed(0, 1), {},
   "Keep the trunk's quaternion on the unit sphere", FOOTFALL_PLANT_ACCESS(integrator.project_quaternion)},
  {"integrator.restart_at_samples", estimator::ParamKind::kBoolean, PlantGroup::kIntegrator, "", estimator::detail::closed(0, 1), {},
   "Restart CVODE at every sample: slower; an FMU state is then one sample long",
   FOOTFALL_PLANT_ACCESS(integrator.restart_at_samples)},
  {"integrator.analytic_jacobian", estimator::ParamKind::kBoolean, PlantGroup::kIntegrator, "", estimator::detail::closed(0, 1), {},
   "Give CVODE the analytic Jacobian (else difference quotients of the right-hand side)",
   FOOTFALL_PLANT_ACCESS(integrator.analytic_jacobian)},
  {"integrator.lsetup_max_steps", estimator::ParamKind::kInteger, PlantGroup::kIntegrator, "", estimator::detail::closed(1, 1e6), {},
   "CVODE refactors its Newton matrix after at most this many steps (CVodeSetLSetupFrequency)",
   FOOTFALL_PLANT_ACCESS(integrator.lsetup_max_steps)},
  {"integrator.dgamma_lsetup", estimator::ParamKind::kReal, PlantGroup::kIntegrator, "", estimator::detail::lopen(0, 10), {},
   "... or when gamma changed by more than this fraction (CVodeSetDeltaGammaMaxLSetup)",
   FOOTFALL_PLANT_ACCESS(integrator.dgamma_lsetup)},
  {"integrator.jac_max_steps", estimator::ParamKind::kInteger, PlantGroup::kIntegrator, "", estimator::detail::closed(1, 1e6), {},
   "CVODE evaluates a new Jacobian after at most this many steps (CVodeSetJacEvalFrequency)",
   FOOTFALL_PLANT_ACCESS(integrator.jac_max_steps)},
  {"integrator.rhs", estimator::ParamKind::kChoice, PlantGroup::kIntegrator, "", estimator::detail::closed(0, 1), detail::kRhsChoices,
   "Right-hand side: simbody, or eigen (the same model's dynamics in Eigen: faster, equal to round-off)",
   [](const PlantParams& p) { return static_cast<double>(static_cast<int>(p.integrator.rhs)); },
   [](PlantParams& p, double v) { p.integrator.rhs = static_cast<IntegratorConfig::Rhs>(static_cast<int>(v)); }},
};
// clang-format on
#undef FOOTFALL_PLANT_ACCESS

inline constexpr std::span<const PlantParamDef> plant_parameters() { return kPlantParameters; }

// The rows of several numbers. sensors.gear_ratio is one ratio per joint role (abad, hip,
// knee), the same for every leg (SensorParams holds 12: element i of the row is joint role i
// of each leg; a PlantParams whose legs differ has no row value, uniform_gear_ratios()).
// clang-format off
inline constexpr PlantVectorDef kPlantVectorParameters[] = {
  {"sensors.gear_ratio", PlantGroup::kSensors, "", estimator::detail::lopen(0, 1000), kJointsPerLeg,
   "Encoder gear ratio N_j per joint role (abad, hip, knee), every leg: one count of joint j is 2 pi / (counts x N_j)",
   [](const PlantParams& p, int i) { return p.sensors.gear_ratio[static_cast<std::size_t>(i)]; },
   [](PlantParams& p, int i, double v) {
     for (int leg = 0; leg < kNumLegs; ++leg)
       p.sensors.gear_ratio[static_cast<std::size_t>(kJointsPerLeg) * static_cast<std::size_t>(leg) +
                            static_cast<std::size_t>(i)] = v;
   }},
};
// clang-format on
inline constexpr std::span<const PlantVectorDef> plant_vector_parameters() { return kPlantVectorParameters; }
// Every leg has the same gear ratio per joint role (what sensors.gear_ratio can say).
bool uniform_gear_ratios(const SensorParams& sensors);

// The row named `name` ("contact.stiffness"), or nullptr.
constexpr const PlantParamDef* find_plant_parameter(std::string_view name) {
  return estimator::find_row(plant_parameters(), name);
}

// The first row whose value is not allowed, then the rule across rows; nullopt: all valid.
using PlantParamProblem = estimator::ParamProblem<PlantParams, PlantGroup>;
std::optional<PlantParamProblem> find_problem(const PlantParams& params);
// The rule across rows alone (for a caller that has checked each row already).
std::optional<PlantParamProblem> find_cross_problem(const PlantParams& params);
// Throws std::invalid_argument("footfall::model: parameter <name> = <value> is invalid: must
// be <rule>") for find_problem's first problem, else for the first vector element outside its
// row's range ("sensors.gear_ratio[2] = 0").
void validate(const PlantParams& params);
// The first vector element outside its row's range, as "sensors.gear_ratio[2] = 0 is invalid:
// must be in (0, 1000]"; nullopt: all are inside.
std::optional<std::string> find_vector_problem(const PlantParams& params);

}  // namespace footfall::model
