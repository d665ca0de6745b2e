// The plant FMU's variable table (fmi_table.hpp conventions): the quadruped plant
// (model::SampledPlant: the Simbody multibody robot integrated by CVODE, foot contact on flat
// ground, the sensors) as an FMI 2.0 / 3.0 co-simulation unit.
//
// Inputs: the joint torque commands, held over (t, t + h] by doStep(t, h). Outputs at the
// communication point t = startTime + k h: what the robot's sensors read at sample k (encoders,
// measured torque, IMU, the trunk position / velocity "sensors" = truth + noise) and, in rows
// named true_*, the ground truth at that sample (for validation and metrics: a controller or
// estimator must not use them). No output depends on the inputs at the same point (no direct
// feedthrough): the torques set at t first act on the sample at t + h.
//
// Leg order FR, FL, RR, RL; joints leg-major (FR abad, FR hip, FR knee, FL abad, ...), as in
// footfall/model/legs.hpp. Frames: W World (z up), B the trunk; quaternions (w, x, y, z).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "footfall/fmu/fmi_table.hpp"
#include "footfall/model/contact.hpp"
#include "footfall/model/plant.hpp"
#include "footfall/model/plant_parameters.hpp"
#include "footfall/model/sensors.hpp"

namespace footfall::fmu {

enum class PlantVar : int {
  kTime,
  kTauJoint,  // input
  // sensor outputs
  kQJoint, kQdJoint, kQdValid, kTauMeasured, kQuatWB, kWB, kFB, kPWB, kVWB,
  // ground-truth outputs
  kTrueQuatWB, kTruePWB, kTrueVWB, kTrueWWB, kTrueQJoint, kTrueQdJoint, kTrueFW, kTrueContact,
  kTruePWF, kTrueNormalForce, kTruePenetration,
  // the integrator's counters
  kIntegratorStats,
  // parameters
  kSamplePeriod, kUrdf, kSeed, kStandJoints, kInitialClearance, kGroundHeight, kGravity,
  kContactStiffness, kContactDissipation, kFrictionCoefficient, kSlipVelocity,
  kJointFriction, kRotors, kActuator, kJointLimitScale,
  kEncoderCounts, kVelocityCutoff, kTorqueNoise, kOrientationNoise, kGyroNoise, kGyroBias,
  kPositionNoise, kVelocityNoise, kAccelNoise, kAccelBias, kAccelerometerDynamics,
  kRtol, kAtolQ, kAtolU, kRhs, kRestartAtSamples, kMaxSteps, kMaxStep, kProjectQuaternion,
  kAnalyticJacobian, kLsetupMaxSteps, kDgammaLsetup, kJacMaxSteps,
  kKeepStateHistory, kTerrain, kLegs, kDefaultFootRadius, kGearRatio, kBalanceInertia,
  kCount
};
inline constexpr int kNumPlantVars = static_cast<int>(PlantVar::kCount);

namespace plant_detail {
inline constexpr double kStand[12] = {0, -0.8, 1.6, 0, -0.8, 1.6, 0, -0.8, 1.6, 0, -0.8, 1.6};

// The FMU variable of a row of the plant's table (model/plant_parameters.hpp): name, type,
// unit, description and start are the table's. A name not in the table does not compile.
consteval VariableDef plant_row(PlantVar id, std::string_view name, std::uint32_t vr) {
  for (std::size_t i = 0; i < std::size(model::kPlantParameters); ++i)
    if (model::kPlantParameters[i].name == name)
      return detail::parameter_row(id, model::kPlantParameters[i], vr);
  throw "not a plant parameter (model/plant_parameters.hpp)";
}

// The same for a vector row: a Float64 vector of the row's size, starts the row's defaults.
inline constexpr auto kGearRatioStarts = [] {
  std::array<double, model::kJointsPerLeg> s{};
  for (int i = 0; i < model::kJointsPerLeg; ++i)
    s[static_cast<std::size_t>(i)] = model::kPlantVectorParameters[0].get(model::PlantParams{}, i);
  return s;
}();
consteval VariableDef plant_vector_row(PlantVar id, std::string_view name, std::uint32_t vr,
                                       const double* starts) {
  for (std::size_t i = 0; i < std::size(model::kPlantVectorParameters); ++i) {
    const model::PlantVectorDef& p = model::kPlantVectorParameters[i];
    if (p.name == name)
      return {id, p.name, vr, Causality::kParameter, Variability::kFixed, VarType::kFloat64,
              {p.size, 0}, p.unit, p.doc, 0.0, starts};
  }
  throw "not a plant vector parameter (model/plant_parameters.hpp)";
}
}  // namespace plant_detail

// clang-format off
inline constexpr std::array<VariableDef, kNumPlantVars> kPlantVariables = {{
  {PlantVar::kTime, "time", 0, Causality::kIndependent, Variability::kContinuous, VarType::kFloat64, {0, 0}, "s",
   "Simulation time: the current communication point startTime + k * sample_period (sample k)"},
  // ---- input ----
  {PlantVar::kTauJoint, "tau_joint", 100, Causality::kInput, Variability::kContinuous, VarType::kFloat64, {12, 0}, "N.m",
   "Joint torque commands, held over (t, t + h] by doStep(t, h) (clipped by the actuator model when it is on); "
   "leg-major FR, FL, RR, RL x (abad, hip, knee)"},
  // ---- outputs: the sensors at sample k ----
  {PlantVar::kQJoint, "q_joint", 200, Causality::kOutput, Variability::kDiscrete, VarType::kFloat64, {12, 0}, "rad",
   "Joint encoders: the true angle rounded to the nearest count, same order as tau_joint"},
  {PlantVar::kQdJoint, "qd_joint", 220, Causality::kOutput, Variability::kDiscrete, VarType::kFloat64, {12, 0}, "rad/s",
   "Joint rates: backward difference of successive encoder angles / sample_period (optional low-pass); 0 at the first sample"},
  {PlantVar::kQdValid, "qd_valid", 240, Causality::kOutput, Variability::kDiscrete, VarType::kBoolean, {0, 0}, "",
   "qd_joint is a difference (false at the first sample)"},
  {PlantVar::kTauMeasured, "tau_measured", 250, Causality::kOutput, Variability::kDiscrete, VarType::kFloat64, {12, 0}, "N.m",
   "Measured joint torques: the commands held over (t - h, t] plus white noise (sensors.noise.torque)"},
  {PlantVar::kQuatWB, "quat_WB", 270, Causality::kOutput, Variability::kDiscrete, VarType::kFloat64, {4, 0}, "",
   "IMU attitude R_WB (w, x, y, z): the true one times a small random rotation (sensors.noise.orientation)"},
  {PlantVar::kWB, "w_B", 280, Causality::kOutput, Variability::kDiscrete, VarType::kFloat64, {3, 0}, "rad/s",
   "Gyro, trunk axes: R_WB^T w_WB + bias (sensors.noise.gyro_bias, drawn once) + white noise (sensors.noise.gyro)"},
  {PlantVar::kFB, "f_B", 290, Causality::kOutput, Variability::kDiscrete, VarType::kFloat64, {3, 0}, "m/s2",
   "Accelerometer, trunk axes: R_WB^T (a_WB - g_W) + bias (sensors.noise.accel_bias) + white noise (sensors.noise.accel)"},
  {PlantVar::kPWB, "p_WB", 300, Causality::kOutput, Variability::kDiscrete, VarType::kFloat64, {3, 0}, "m",
   "Trunk origin position in World: truth + white noise (sensors.noise.position), a state-estimator stand-in"},
  {PlantVar::kVWB, "v_WB", 310, Causality::kOutput, Variability::kDiscrete, VarType::kFloat64, {3, 0}, "m/s",
   "Trunk origin velocity in World: truth + white noise (sensors.noise.velocity), a state-estimator stand-in"},
  // ---- outputs: ground truth at sample k (validation only) ----
  {PlantVar::kTrueQuatWB, "true_quat_WB", 400, Causality::kOutput, Variability::kDiscrete, VarType::kFloat64, {4, 0}, "",
   "Ground truth: trunk orientation R_WB (w, x, y, z)"},
  {PlantVar::kTruePWB, "true_p_WB", 410, Causality::kOutput, Variability::kDiscrete, VarType::kFloat64, {3, 0}, "m",
   "Ground truth: trunk origin position in World"},
  {PlantVar::kTrueVWB, "true_v_WB", 420, Causality::kOutput, Variability::kDiscrete, VarType::kFloat64, {3, 0}, "m/s",
   "Ground truth: trunk origin velocity in World"},
  {PlantVar::kTrueWWB, "true_w_WB", 430, Causality::kOutput, Variability::kDiscrete, VarType::kFloat64, {3, 0}, "rad/s",
   "Ground truth: trunk angular velocity in World"},
  {PlantVar::kTrueQJoint, "true_q_joint", 440, Causality::kOutput, Variability::kDiscrete, VarType::kFloat64, {12, 0}, "rad",
   "Ground truth: joint angles"},
  {PlantVar::kTrueQdJoint, "true_qd_joint", 460, Causality::kOutput, Variability::kDiscrete, VarType::kFloat64, {12, 0}, "rad/s",
   "Ground truth: joint rates"},
  {PlantVar::kTrueFW, "true_f_W", 480, Causality::kOutput, Variability::kDiscrete, VarType::kFloat64, {4, 3}, "N",
   "Ground truth: contact force on each foot, World (x, y, z), per leg (the force plate)"},
  {PlantVar::kTrueContact, "true_contact", 500, Causality::kOutput, Variability::kDiscrete, VarType::kBoolean, {4, 0}, "",
   "Ground truth: the foot's normal contact force is > 0, per leg"},
  {PlantVar::kTruePWF, "true_p_WF", 510, Causality::kOutput, Variability::kDiscrete, VarType::kFloat64, {4, 3}, "m",
   "Ground truth: foot point (sphere centre) positions in World, per leg"},
  {PlantVar::kTrueNormalForce, "true_normal_force", 530, Causality::kOutput, Variability::kDiscrete, VarType::kFloat64, {4, 0}, "N",
   "Ground truth: the normal contact force f_n >= 0 on each foot (Hunt-Crossley, contact.hpp), per leg"},
  {PlantVar::kTruePenetration, "true_penetration", 540, Causality::kOutput, Variability::kDiscrete, VarType::kFloat64, {4, 0}, "m",
   "Ground truth: the foot sphere's penetration d >= 0 into the ground (> 0: overlapping), per leg"},
  // ---- outputs: the integrator's counters since the start ----
  {PlantVar::kIntegratorStats, "integrator_stats", 550, Causality::kOutput, Variability::kDiscrete, VarType::kFloat64, {5, 0}, "",
   "CVODE's counters since the start (model::IntegratorStats): steps, right-hand-side evaluations, "
   "Jacobian evaluations, error-test failures, nonlinear-solver failures (integers, exact as doubles)"},
  // ---- parameters (fixed: settable after instantiation and in initialization mode) ----
  plant_detail::plant_row(PlantVar::kSamplePeriod, "sample_period", 600),
  {PlantVar::kUrdf, "urdf", 601, Causality::kParameter, Variability::kFixed, VarType::kString, {0, 0}, "",
   "The robot: a URDF file name relative to the FMU's resources folder (a quadruped with 12 leg joints, legs.hpp)",
   0.0, nullptr, "cheetah3.urdf"},
  {PlantVar::kSeed, "seed", 602, Causality::kParameter, Variability::kFixed, VarType::kInt32, {0, 0}, "",
   "Seed of the sensors' random streams (>= 0)", 1.0},
  {PlantVar::kStandJoints, "stand_joints", 610, Causality::kParameter, Variability::kFixed, VarType::kFloat64, {12, 0}, "rad",
   "Initial joint angles (the trunk level and at rest), same order as tau_joint", 0.0, plant_detail::kStand},
  {PlantVar::kInitialClearance, "initial_clearance", 630, Causality::kParameter, Variability::kFixed, VarType::kFloat64, {0, 0}, "m",
   "Initial height of the lowest foot sphere above the ground", 0.001},
  {PlantVar::kGroundHeight, "ground_height", 631, Causality::kParameter, Variability::kFixed, VarType::kFloat64, {0, 0}, "m",
   "Height of the flat ground in World", 0.0},
  {PlantVar::kGravity, "gravity", 632, Causality::kParameter, Variability::kFixed, VarType::kFloat64, {0, 0}, "m/s2",
   "Gravitational acceleration along -z of World", 9.81},
  plant_detail::plant_row(PlantVar::kContactStiffness, "contact.stiffness", 640),
  plant_detail::plant_row(PlantVar::kContactDissipation, "contact.dissipation", 641),
  plant_detail::plant_row(PlantVar::kFrictionCoefficient, "contact.friction_coefficient", 642),
  plant_detail::plant_row(PlantVar::kSlipVelocity, "contact.slip_velocity", 643),
  plant_detail::plant_row(PlantVar::kJointFriction, "robot.joint_friction", 650),
  plant_detail::plant_row(PlantVar::kRotors, "robot.rotors", 651),
  plant_detail::plant_row(PlantVar::kActuator, "robot.actuator", 652),
  plant_detail::plant_row(PlantVar::kJointLimitScale, "robot.joint_limit_scale", 653),
  plant_detail::plant_row(PlantVar::kEncoderCounts, "sensors.encoder_counts", 660),
  plant_detail::plant_row(PlantVar::kVelocityCutoff, "sensors.velocity_cutoff_hz", 661),
  plant_detail::plant_row(PlantVar::kTorqueNoise, "sensors.noise.torque", 662),
  plant_detail::plant_row(PlantVar::kOrientationNoise, "sensors.noise.orientation", 663),
  plant_detail::plant_row(PlantVar::kGyroNoise, "sensors.noise.gyro", 664),
  plant_detail::plant_row(PlantVar::kGyroBias, "sensors.noise.gyro_bias", 665),
  plant_detail::plant_row(PlantVar::kPositionNoise, "sensors.noise.position", 666),
  plant_detail::plant_row(PlantVar::kVelocityNoise, "sensors.noise.velocity", 667),
  plant_detail::plant_row(PlantVar::kAccelNoise, "sensors.noise.accel", 668),
  plant_detail::plant_row(PlantVar::kAccelBias, "sensors.noise.accel_bias", 669),
  {PlantVar::kAccelerometerDynamics, "accelerometer_dynamics", 670, Causality::kParameter, Variability::kFixed, VarType::kBoolean, {0, 0}, "",
   "The accelerometer's a_WB from the dynamics (one right-hand-side evaluation per sample); false: a_WB = 0, "
   "f_B reads only gravity, bias and noise (for runs that do not use it)", 1.0},
  plant_detail::plant_row(PlantVar::kRtol, "integrator.rtol", 680),
  plant_detail::plant_row(PlantVar::kAtolQ, "integrator.atol_q", 681),
  plant_detail::plant_row(PlantVar::kAtolU, "integrator.atol_u", 682),
  plant_detail::plant_row(PlantVar::kRhs, "integrator.rhs", 683),
  plant_detail::plant_row(PlantVar::kRestartAtSamples, "integrator.restart_at_samples", 684),
  plant_detail::plant_row(PlantVar::kMaxSteps, "integrator.max_steps", 685),
  plant_detail::plant_row(PlantVar::kMaxStep, "integrator.max_step", 686),
  plant_detail::plant_row(PlantVar::kProjectQuaternion, "integrator.project_quaternion", 687),
  plant_detail::plant_row(PlantVar::kAnalyticJacobian, "integrator.analytic_jacobian", 688),
  plant_detail::plant_row(PlantVar::kLsetupMaxSteps, "integrator.lsetup_max_steps", 689),
  plant_detail::plant_row(PlantVar::kDgammaLsetup, "integrator.dgamma_lsetup", 690),
  plant_detail::plant_row(PlantVar::kJacMaxSteps, "integrator.jac_max_steps", 691),
  {PlantVar::kKeepStateHistory, "keep_state_history", 692, Causality::kParameter, Variability::kFixed, VarType::kBoolean, {0, 0}, "",
   "Keep the torque history that FMU states replay (14 doubles per sample); false: no history, "
   "and getFMUState is refused once initialized", 1.0},
  {PlantVar::kTerrain, "terrain", 693, Causality::kParameter, Variability::kFixed, VarType::kString, {0, 0}, "",
   "The ground: \"\" = flat at ground_height; else a terrain file (model/terrain_text.hpp: flat, step, slope, "
   "rough, boxes, composite) relative to the FMU's resources folder, with ground_height 0",
   0.0, nullptr, ""},
  detail::leg_map_row(PlantVar::kLegs, 694),
  detail::default_foot_radius_row(PlantVar::kDefaultFootRadius, 695),
  plant_detail::plant_vector_row(PlantVar::kGearRatio, "sensors.gear_ratio", 696,
                                 plant_detail::kGearRatioStarts.data()),
  detail::balance_inertia_row(PlantVar::kBalanceInertia, 708),
}};
// clang-format on

// Each row of the plant's table, its FMU variable (PlantVar::kCount: none).
inline constexpr auto kPlantParamVars = [] {
  std::array<PlantVar, std::size(model::kPlantParameters)> ids{};
  for (std::size_t i = 0; i < ids.size(); ++i) {
    ids[i] = PlantVar::kCount;
    for (const VariableDef& row : kPlantVariables)
      if (row.name == model::kPlantParameters[i].name) ids[i] = row.id;
  }
  return ids;
}();
static_assert([] {
  for (PlantVar id : kPlantParamVars)
    if (id == PlantVar::kCount) return false;
  return true;
}(), "a row of model/plant_parameters.hpp has no plant FMU variable");
static_assert(std::size(model::kPlantVectorParameters) == 1 &&
                  model::kPlantVectorParameters[0].name == "sensors.gear_ratio",
              "a vector row of model/plant_parameters.hpp has no plant FMU variable");

using PlantTable = Table<kPlantVariables>;
using PlantValues = Values<kPlantVariables>;
static_assert(PlantTable::consistent(), "plant table: rows out of order or vr ranges overlap");
constexpr const VariableDef& plant_var(PlantVar id) { return PlantTable::var(id); }
constexpr int plant_slot(PlantVar id) { return PlantTable::slot(id); }

std::string plant_instantiation_token();
// What the generator writes around the table (fmu/tools/generate_fmu_files.cpp).
const ModelInfo& plant_model_info();

}  // namespace footfall::fmu
