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
#include <string>
#include <string_view>

#include "footfall/fmu/fmi_table.hpp"
#include "footfall/model/contact.hpp"
#include "footfall/model/plant.hpp"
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
  kContactStiffness, kContactDissipation, kFrictionCoefficient, kSlipVelocity, kFootRadius,
  kJointFriction, kRotors, kActuator, kJointLimitScale,
  kEncoderCounts, kVelocityCutoff, kTorqueNoise, kOrientationNoise, kGyroNoise, kGyroBias,
  kPositionNoise, kVelocityNoise, kAccelNoise, kAccelBias, kAccelerometerDynamics,
  kRtol, kAtolQ, kAtolU, kRhs, kRestartAtSamples, kMaxSteps, kMaxStep, kProjectQuaternion,
  kAnalyticJacobian, kLsetupMaxSteps, kDgammaLsetup, kJacMaxSteps,
  kKeepStateHistory,
  kCount
};
inline constexpr int kNumPlantVars = static_cast<int>(PlantVar::kCount);

namespace plant_detail {
inline constexpr model::ContactParams kContact{};
inline constexpr model::IntegratorConfig kIntegrator{};
inline constexpr double kStand[12] = {0, -0.8, 1.6, 0, -0.8, 1.6, 0, -0.8, 1.6, 0, -0.8, 1.6};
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
   "Measured joint torques: the commands held over (t - h, t] plus white noise (torque_noise)"},
  {PlantVar::kQuatWB, "quat_WB", 270, Causality::kOutput, Variability::kDiscrete, VarType::kFloat64, {4, 0}, "",
   "IMU attitude R_WB (w, x, y, z): the true one times a small random rotation (orientation_noise)"},
  {PlantVar::kWB, "w_B", 280, Causality::kOutput, Variability::kDiscrete, VarType::kFloat64, {3, 0}, "rad/s",
   "Gyro, trunk axes: R_WB^T w_WB + bias (gyro_bias, drawn once) + white noise (gyro_noise)"},
  {PlantVar::kFB, "f_B", 290, Causality::kOutput, Variability::kDiscrete, VarType::kFloat64, {3, 0}, "m/s2",
   "Accelerometer, trunk axes: R_WB^T (a_WB - g_W) + bias (accel_bias) + white noise (accel_noise)"},
  {PlantVar::kPWB, "p_WB", 300, Causality::kOutput, Variability::kDiscrete, VarType::kFloat64, {3, 0}, "m",
   "Trunk origin position in World: truth + white noise (position_noise), a state-estimator stand-in"},
  {PlantVar::kVWB, "v_WB", 310, Causality::kOutput, Variability::kDiscrete, VarType::kFloat64, {3, 0}, "m/s",
   "Trunk origin velocity in World: truth + white noise (velocity_noise), a state-estimator stand-in"},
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
  {PlantVar::kSamplePeriod, "sample_period", 600, Causality::kParameter, Variability::kFixed, VarType::kFloat64, {0, 0}, "s",
   "Sample period h = the only accepted communication step size", 1e-3},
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
  {PlantVar::kContactStiffness, "contact_stiffness", 640, Causality::kParameter, Variability::kFixed, VarType::kFloat64, {0, 0}, "N/m",
   "Foot contact stiffness k (Hunt-Crossley, contact.hpp)", plant_detail::kContact.stiffness},
  {PlantVar::kContactDissipation, "contact_dissipation", 641, Causality::kParameter, Variability::kFixed, VarType::kFloat64, {0, 0}, "s/m",
   "Foot contact dissipation c (Hunt-Crossley)", plant_detail::kContact.dissipation},
  {PlantVar::kFrictionCoefficient, "friction_coefficient", 642, Causality::kParameter, Variability::kFixed, VarType::kFloat64, {0, 0}, "",
   "Coulomb friction coefficient mu of the feet", plant_detail::kContact.friction_coefficient},
  {PlantVar::kSlipVelocity, "slip_velocity", 643, Causality::kParameter, Variability::kFixed, VarType::kFloat64, {0, 0}, "m/s",
   "Regularization velocity of the friction law", plant_detail::kContact.slip_velocity},
  {PlantVar::kFootRadius, "foot_radius", 644, Causality::kParameter, Variability::kFixed, VarType::kFloat64, {0, 0}, "m",
   "Radius of the foot spheres", plant_detail::kContact.foot_radius},
  {PlantVar::kJointFriction, "joint_friction", 650, Causality::kParameter, Variability::kFixed, VarType::kBoolean, {0, 0}, "",
   "Joint damping and dry friction from the URDF <dynamics>", 1.0},
  {PlantVar::kRotors, "rotors", 651, Causality::kParameter, Variability::kFixed, VarType::kInt32, {0, 0}, "",
   "Rotors of the URDF's transmissions: 0 exact (spinning bodies), 2 lumped (welded, no spin)", 0.0},
  {PlantVar::kActuator, "actuator", 652, Causality::kParameter, Variability::kFixed, VarType::kBoolean, {0, 0}, "",
   "MIT's actuator model (voltage and torque limits, back-EMF) on the joints with a motor", 1.0},
  {PlantVar::kJointLimitScale, "joint_limit_scale", 653, Causality::kParameter, Variability::kFixed, VarType::kFloat64, {0, 0}, "",
   "Stiffness scale of the joint-limit spring (0 = off)", 1.0},
  {PlantVar::kEncoderCounts, "encoder_counts", 660, Causality::kParameter, Variability::kFixed, VarType::kInt32, {0, 0}, "",
   "Encoder counts per motor revolution N: 0 = the URDF's (its transmissions' <footfall:encoder "
   "counts_per_motor_rev>), 4096 if it states none; 1 .. 2^30 = N, whatever the URDF states. One count of "
   "joint j is 2 pi / (N x gear ratio j), the gear ratios Cheetah 3's (abad 7.667, hip 7.667, knee 8.846) "
   "for every URDF, as in footfall's in-process sensors (model::SensorParams)", 0.0},
  {PlantVar::kVelocityCutoff, "velocity_cutoff", 661, Causality::kParameter, Variability::kFixed, VarType::kFloat64, {0, 0}, "Hz",
   "Cutoff of the low-pass on the differenced joint rates (0 = off)", 0.0},
  {PlantVar::kTorqueNoise, "torque_noise", 662, Causality::kParameter, Variability::kFixed, VarType::kFloat64, {0, 0}, "N.m",
   "Standard deviation of the measured torques' white noise", 0.5},
  {PlantVar::kOrientationNoise, "orientation_noise", 663, Causality::kParameter, Variability::kFixed, VarType::kFloat64, {0, 0}, "rad",
   "Standard deviation of the IMU attitude's white noise, per trunk axis", 1e-3},
  {PlantVar::kGyroNoise, "gyro_noise", 664, Causality::kParameter, Variability::kFixed, VarType::kFloat64, {0, 0}, "rad/s",
   "Standard deviation of the gyro's white noise per sample", 1e-2},
  {PlantVar::kGyroBias, "gyro_bias", 665, Causality::kParameter, Variability::kFixed, VarType::kFloat64, {0, 0}, "rad/s",
   "Standard deviation of the gyro bias (drawn once per run)", 5e-3},
  {PlantVar::kPositionNoise, "position_noise", 666, Causality::kParameter, Variability::kFixed, VarType::kFloat64, {0, 0}, "m",
   "Standard deviation of p_WB's white noise", 5e-3},
  {PlantVar::kVelocityNoise, "velocity_noise", 667, Causality::kParameter, Variability::kFixed, VarType::kFloat64, {0, 0}, "m/s",
   "Standard deviation of v_WB's white noise", 2e-2},
  {PlantVar::kAccelNoise, "accel_noise", 668, Causality::kParameter, Variability::kFixed, VarType::kFloat64, {0, 0}, "m/s2",
   "Standard deviation of the accelerometer's white noise per sample", 5e-2},
  {PlantVar::kAccelBias, "accel_bias", 669, Causality::kParameter, Variability::kFixed, VarType::kFloat64, {0, 0}, "m/s2",
   "Standard deviation of the accelerometer bias (drawn once per run)", 2e-2},
  {PlantVar::kAccelerometerDynamics, "accelerometer_dynamics", 670, Causality::kParameter, Variability::kFixed, VarType::kBoolean, {0, 0}, "",
   "The accelerometer's a_WB from the dynamics (one right-hand-side evaluation per sample); false: a_WB = 0, "
   "f_B reads only gravity, bias and noise (for runs that do not use it)", 1.0},
  {PlantVar::kRtol, "integrator_rtol", 680, Causality::kParameter, Variability::kFixed, VarType::kFloat64, {0, 0}, "",
   "CVODE relative tolerance", plant_detail::kIntegrator.rtol},
  {PlantVar::kAtolQ, "integrator_atol_q", 681, Causality::kParameter, Variability::kFixed, VarType::kFloat64, {0, 0}, "",
   "CVODE absolute tolerance on q [rad or m]", plant_detail::kIntegrator.atol_q},
  {PlantVar::kAtolU, "integrator_atol_u", 682, Causality::kParameter, Variability::kFixed, VarType::kFloat64, {0, 0}, "",
   "CVODE absolute tolerance on u [rad/s or m/s]", plant_detail::kIntegrator.atol_u},
  {PlantVar::kRhs, "integrator_rhs", 683, Causality::kParameter, Variability::kFixed, VarType::kInt32, {0, 0}, "",
   "Right-hand side: 0 Simbody, 1 the same model's dynamics in Eigen (faster, equal to round-off)", 0.0},
  {PlantVar::kRestartAtSamples, "integrator_restart_at_samples", 684, Causality::kParameter, Variability::kFixed, VarType::kBoolean, {0, 0}, "",
   "Restart CVODE at every sample: slower, but an FMU state is then one sample long (else it holds the torque "
   "history since the start, replayed on restore)", 0.0},
  {PlantVar::kMaxSteps, "integrator_max_steps", 685, Causality::kParameter, Variability::kFixed, VarType::kInt32, {0, 0}, "",
   "CVODE steps per sample before doStep fails (CV_TOO_MUCH_WORK, >= 1): bounds the work of one doStep",
   static_cast<double>(plant_detail::kIntegrator.max_steps)},
  {PlantVar::kMaxStep, "integrator_max_step", 686, Causality::kParameter, Variability::kFixed, VarType::kFloat64, {0, 0}, "s",
   "CVODE's largest internal step (0 = no limit)", plant_detail::kIntegrator.max_step},
  {PlantVar::kProjectQuaternion, "integrator_project_quaternion", 687, Causality::kParameter, Variability::kFixed, VarType::kBoolean, {0, 0}, "",
   "Keep the trunk's quaternion on the unit sphere", plant_detail::kIntegrator.project_quaternion ? 1.0 : 0.0},
  {PlantVar::kAnalyticJacobian, "integrator_analytic_jacobian", 688, Causality::kParameter, Variability::kFixed, VarType::kBoolean, {0, 0}, "",
   "Give CVODE the analytic Jacobian (else difference quotients of the right-hand side)",
   plant_detail::kIntegrator.analytic_jacobian ? 1.0 : 0.0},
  {PlantVar::kLsetupMaxSteps, "integrator_lsetup_max_steps", 689, Causality::kParameter, Variability::kFixed, VarType::kInt32, {0, 0}, "",
   "CVODE refactors its Newton matrix after at most this many steps (>= 1, CVodeSetLSetupFrequency)",
   static_cast<double>(plant_detail::kIntegrator.lsetup_max_steps)},
  {PlantVar::kDgammaLsetup, "integrator_dgamma_lsetup", 690, Causality::kParameter, Variability::kFixed, VarType::kFloat64, {0, 0}, "",
   "... or when gamma changed by more than this fraction (> 0, CVodeSetDeltaGammaMaxLSetup)",
   plant_detail::kIntegrator.dgamma_lsetup},
  {PlantVar::kJacMaxSteps, "integrator_jac_max_steps", 691, Causality::kParameter, Variability::kFixed, VarType::kInt32, {0, 0}, "",
   "CVODE evaluates a new Jacobian after at most this many steps (>= 1, CVodeSetJacEvalFrequency)",
   static_cast<double>(plant_detail::kIntegrator.jac_max_steps)},
  {PlantVar::kKeepStateHistory, "keep_state_history", 692, Causality::kParameter, Variability::kFixed, VarType::kBoolean, {0, 0}, "",
   "Keep the torque history that FMU states replay (14 doubles per sample); false: no history, "
   "and getFMUState is refused once initialized", 1.0},
}};
// clang-format on

using PlantTable = Table<kPlantVariables>;
using PlantValues = Values<kPlantVariables>;
static_assert(PlantTable::consistent(), "plant table: rows out of order or vr ranges overlap");
constexpr const VariableDef& plant_var(PlantVar id) { return PlantTable::var(id); }
constexpr int plant_slot(PlantVar id) { return PlantTable::slot(id); }

std::string plant_instantiation_token();
// What the generator writes around the table (fmu/tools/generate_fmu_files.cpp).
const ModelInfo& plant_model_info();

}  // namespace footfall::fmu
