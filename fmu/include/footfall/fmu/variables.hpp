// The estimator FMU's variable table: the single source of truth for both FMI versions.
//
// Every row is one FMI 3 variable (scalar or array); FMI 2 sees a row of n elements as n
// scalars "<name>[i]" with value references vr + i (fmi_table.hpp: the generic machinery,
// whose consistency check, run at compile time below, keeps the vr ranges disjoint).
//
// From this table come: the FMU's get/set accessors (Slave<EstimatorModel>, fmu/src/slave.hpp
// and estimator_model.hpp), the
// modelDescription.xml of both FMUs and the documentation (generated at build time by
// fmu/tools/generate_fmu_files.cpp from the same table), and the importer's name lookups in
// the tests (which read the XML back and compare it with this table).
//
// Leg order FR, FL, RR, RL; joints leg-major (FR abad, FR hip, FR knee, FL abad, ...), as in
// footfall/model/legs.hpp. u-order for tau_d: [w (3, World), v (3, World), 12 joint rates].
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "footfall/estimator/estimator.hpp"
#include "footfall/estimator/parameters.hpp"
#include "footfall/estimator/state_estimator.hpp"
#include "footfall/fmu/fmi_table.hpp"

namespace footfall::fmu {

// Row identifiers, in table order.
enum class Var : int {
  kTime,
  // inputs
  kQJoint, kQdJoint, kTauJoint, kQuatWB, kWB, kPWB, kVWB, kSPhi, kPhi, kFB,
  // outputs
  kPContact, kPPhase, kPHeight, kPForce, kSHat, kFHatW, kMode, kHoldFoot, kBalanceAvailable,
  kExtendToGround, kForceRegularized, kSigmaMinJ, kTauD, kStatus, kTransitions, kForceValid,
  kResynced, kPHatWB, kVHatWB,
  // parameters
  kObserverKind, kCutoffHz, kSamplePeriod, kSigmaThreshold, kDampingMax,
  kMuC0, kVarC0, kMuC1, kVarC1, kMuCbar0, kVarCbar0, kMuCbar1, kVarCbar1,
  kMuZg, kVarZg, kMuFc, kVarFc, kVarW, kVarV1, kVarV2, kOnLevel, kOffLevel,
  kTDelay, kSearchTimeout, kStartInStance, kLogCapacity, kGravity, kUrdf, kSigmaValid,
  kHoldEveryContact, kFrictionCompensation, kFrictionDamping, kFrictionDry, kFrictionVelocity,
  kFrictionScale, kRotorModel,
  kTrunkStateSource, kKalmanP0X, kKalmanP0Y, kKalmanP0Z, kKalmanAccelNoise, kKalmanPositionNoise, kKalmanFootStanceNoise,
  kKalmanFootSwingNoise, kKalmanAccelBias, kKalmanAccelBiasNoise, kKalmanInitialAccelBiasStd,
  kKalmanKinematicPositionStd, kKalmanKinematicVelocityStanceStd, kKalmanKinematicVelocitySwingStd,
  kKalmanUseFootHeight, kKalmanFootHeight, kKalmanFootHeightStanceStd, kKalmanFootHeightSwingStd,
  kKalmanInitialPositionStd, kKalmanInitialVelocityStd, kKalmanInitialFootStd,
  kLegs, kDefaultFootRadius, kBalanceInertia,
  kCount
};
inline constexpr int kNumVars = static_cast<int>(Var::kCount);

namespace detail {
inline constexpr estimator::EstimatorParams kDefaults{};

// A name in neither table does not compile (constant evaluation throws). Indexed loops, no
// pointers: GCC's -fsanitize=undefined turns a pointer's null check into a non-constant
// expression.
consteval VariableDef estimator_row(Var id, std::string_view name, std::uint32_t vr) {
  for (std::size_t i = 0; i < std::size(estimator::kEstimatorParameters); ++i)
    if (estimator::kEstimatorParameters[i].name == name)
      return parameter_row(id, estimator::kEstimatorParameters[i], vr);
  for (std::size_t i = 0; i < std::size(estimator::kStateEstimatorParameters); ++i)
    if (estimator::kStateEstimatorParameters[i].name == name)
      return parameter_row(id, estimator::kStateEstimatorParameters[i], vr);
  throw "not an estimator or state-estimator parameter";
}
inline constexpr estimator::StateEstimatorParams kSe{};
inline constexpr double kQuatStart[4] = {1.0, 0.0, 0.0, 0.0};
}  // namespace detail

inline constexpr double kDefaultGravity = 9.81;  // [m/s^2], as RigidBodyTerms' default
inline constexpr std::string_view kDefaultUrdf = "cheetah3.urdf";

// clang-format off
inline constexpr std::array<VariableDef, kNumVars> kVariables = {{
  {Var::kTime, "time", 0, Causality::kIndependent, Variability::kContinuous, VarType::kFloat64, {0, 0}, "s",
   "Simulation time: the current communication point (startTime, then t + h after doStep(t, h)); the "
   "estimator's sample time is startTime + k * sample_period at the k-th point"},
  // ---- inputs: the sample taken at the current communication point t ----
  {Var::kQJoint, "q_joint", 100, Causality::kInput, Variability::kContinuous, VarType::kFloat64, {12, 0}, "rad",
   "Joint angles (encoders), leg-major FR, FL, RR, RL x (abad, hip, knee)"},
  {Var::kQdJoint, "qd_joint", 120, Causality::kInput, Variability::kContinuous, VarType::kFloat64, {12, 0}, "rad/s",
   "Joint rates, same order as q_joint"},
  {Var::kTauJoint, "tau_joint", 140, Causality::kInput, Variability::kContinuous, VarType::kFloat64, {12, 0}, "N.m",
   "Joint torques that acted over the previous step (t - h, t] (commanded at t - h and held), same order as q_joint"},
  {Var::kQuatWB, "quat_WB", 160, Causality::kInput, Variability::kContinuous, VarType::kFloat64, {4, 0}, "",
   "Trunk orientation R_WB as a unit quaternion (w, x, y, z) (IMU attitude); normalized by the FMU",
   0.0, detail::kQuatStart},
  {Var::kWB, "w_B", 170, Causality::kInput, Variability::kContinuous, VarType::kFloat64, {3, 0}, "rad/s",
   "Trunk angular velocity in trunk (body) axes (gyro); the FMU rotates it to World for u"},
  {Var::kPWB, "p_WB", 180, Causality::kInput, Variability::kContinuous, VarType::kFloat64, {3, 0}, "m",
   "Trunk origin position in World"},
  {Var::kVWB, "v_WB", 190, Causality::kInput, Variability::kContinuous, VarType::kFloat64, {3, 0}, "m/s",
   "Trunk origin velocity in World"},
  {Var::kSPhi, "s_phi", 200, Causality::kInput, Variability::kDiscrete, VarType::kBoolean, {4, 0}, "",
   "Scheduled contact per leg (gait schedule): true = scheduled stance"},
  {Var::kPhi, "phi", 210, Causality::kInput, Variability::kContinuous, VarType::kFloat64, {4, 0}, "",
   "Subphase per leg in [0, 1] of its scheduled stance or swing"},
  {Var::kFB, "f_B", 220, Causality::kInput, Variability::kContinuous, VarType::kFloat64, {3, 0}, "m/s2",
   "Accelerometer: specific force R_WB^T (a_WB - g_W) in trunk axes (IMU); used by the internal Kalman "
   "filter only (trunk_state_source = 1)"},
  // ---- outputs: the estimate for the sample at the current communication point t (direct
  //      feedthrough: computed from the inputs at t when first read after they were set) ----
  {Var::kPContact, "p_contact", 300, Causality::kOutput, Variability::kDiscrete, VarType::kFloat64, {4, 0}, "",
   "Fused contact probability P(c) per leg, in [0, 1]"},
  {Var::kPPhase, "p_phase", 310, Causality::kOutput, Variability::kDiscrete, VarType::kFloat64, {4, 0}, "",
   "Phase-model contact probability P(c | s_phi, phi) per leg"},
  {Var::kPHeight, "p_height", 320, Causality::kOutput, Variability::kDiscrete, VarType::kFloat64, {4, 0}, "",
   "Height-model contact probability P(c | p_z) per leg"},
  {Var::kPForce, "p_force", 330, Causality::kOutput, Variability::kDiscrete, VarType::kFloat64, {4, 0}, "",
   "Force-model contact probability P(c | f_z) per leg"},
  {Var::kSHat, "s_hat", 340, Causality::kOutput, Variability::kDiscrete, VarType::kBoolean, {4, 0}, "",
   "Detected contact per leg (hysteresis on P(c))"},
  {Var::kFHatW, "f_hat_W", 350, Causality::kOutput, Variability::kDiscrete, VarType::kFloat64, {4, 3}, "N",
   "Estimated force on each foot, World (x, y, z), per leg"},
  {Var::kMode, "mode", 370, Causality::kOutput, Variability::kDiscrete, VarType::kInt32, {4, 0}, "",
   "Event-FSM mode per leg: 0 swing, 1 stance, 2 early contact, 3 late contact, 4 contact lost, 5 contact timeout, "
   "6 touchdown (held for t_delay; only with fsm_hold_every_contact)"},
  {Var::kHoldFoot, "hold_foot", 380, Causality::kOutput, Variability::kDiscrete, VarType::kBoolean, {4, 0}, "",
   "Per leg: hold the current foot position"},
  {Var::kBalanceAvailable, "balance_available", 390, Causality::kOutput, Variability::kDiscrete, VarType::kBoolean, {4, 0}, "",
   "Per leg: the balance controller may use this leg"},
  {Var::kExtendToGround, "extend_to_ground", 400, Causality::kOutput, Variability::kDiscrete, VarType::kBoolean, {4, 0}, "",
   "Per leg: keep extending the foot toward the ground"},
  {Var::kForceRegularized, "force_regularized", 410, Causality::kOutput, Variability::kDiscrete, VarType::kBoolean, {4, 0}, "",
   "Per leg: near-singular leg Jacobian, damped force solve"},
  {Var::kSigmaMinJ, "sigma_min_J", 420, Causality::kOutput, Variability::kDiscrete, VarType::kFloat64, {4, 0}, "m",
   "Per leg: smallest singular value of the leg's foot Jacobian"},
  {Var::kTauD, "tau_d", 430, Causality::kOutput, Variability::kDiscrete, VarType::kFloat64, {18, 0}, "",
   "Generalized disturbance estimate (u order: trunk moment World [N.m], trunk force World [N], 12 joints [N.m])"},
  {Var::kStatus, "estimator_status", 460, Causality::kOutput, Variability::kDiscrete, VarType::kInt32, {0, 0}, "",
   "Status of the last estimator update: 0 ok, 1 rejected (non-finite), 2 rejected (time)"},
  {Var::kTransitions, "fsm_transitions", 461, Causality::kOutput, Variability::kDiscrete, VarType::kInt32, {0, 0}, "",
   "FSM transitions made by the last accepted sample"},
  {Var::kForceValid, "force_valid", 470, Causality::kOutput, Variability::kDiscrete, VarType::kBoolean, {4, 0}, "",
   "Per leg: sigma_min_J >= force_sigma_valid and the force is finite; false: the force model is dropped from P(c)"},
  {Var::kResynced, "resynced", 480, Causality::kOutput, Variability::kDiscrete, VarType::kBoolean, {0, 0}, "",
   "The last accepted sample came after a gap (refused samples): the observer bridged it"},
  {Var::kPHatWB, "p_hat_WB", 490, Causality::kOutput, Variability::kDiscrete, VarType::kFloat64, {3, 0}, "m",
   "Trunk origin position in World the estimator used: the input p_WB (trunk_state_source = 0) or the "
   "internal Kalman filter's estimate (1)"},
  {Var::kVHatWB, "v_hat_WB", 493, Causality::kOutput, Variability::kDiscrete, VarType::kFloat64, {3, 0}, "m/s",
   "Trunk origin velocity in World the estimator used: the input v_WB (trunk_state_source = 0) or the "
   "internal Kalman filter's estimate (1)"},
  // ---- parameters (fixed: settable after instantiation and in initialization mode) ----
  detail::estimator_row(Var::kObserverKind, "observer", 500),
  detail::estimator_row(Var::kCutoffHz, "cutoff_hz", 501),
  detail::estimator_row(Var::kSamplePeriod, "sample_period", 502),
  detail::estimator_row(Var::kSigmaThreshold, "force_map.sigma_threshold", 503),
  detail::estimator_row(Var::kDampingMax, "force_map.damping_max", 504),
  detail::estimator_row(Var::kMuC0, "phase.mu_c0", 505),
  detail::estimator_row(Var::kVarC0, "phase.var_c0", 506),
  detail::estimator_row(Var::kMuC1, "phase.mu_c1", 507),
  detail::estimator_row(Var::kVarC1, "phase.var_c1", 508),
  detail::estimator_row(Var::kMuCbar0, "phase.mu_cbar0", 509),
  detail::estimator_row(Var::kVarCbar0, "phase.var_cbar0", 510),
  detail::estimator_row(Var::kMuCbar1, "phase.mu_cbar1", 511),
  detail::estimator_row(Var::kVarCbar1, "phase.var_cbar1", 512),
  detail::estimator_row(Var::kMuZg, "height.mean", 513),
  detail::estimator_row(Var::kVarZg, "height.variance", 514),
  detail::estimator_row(Var::kMuFc, "force.mean", 515),
  detail::estimator_row(Var::kVarFc, "force.variance", 516),
  detail::estimator_row(Var::kVarW, "fusion.var_w", 517),
  detail::estimator_row(Var::kVarV1, "fusion.var_v1", 518),
  detail::estimator_row(Var::kVarV2, "fusion.var_v2", 519),
  detail::estimator_row(Var::kOnLevel, "hysteresis.on_level", 520),
  detail::estimator_row(Var::kOffLevel, "hysteresis.off_level", 521),
  detail::estimator_row(Var::kTDelay, "t_delay", 522),
  detail::estimator_row(Var::kSearchTimeout, "search_timeout", 523),
  detail::estimator_row(Var::kStartInStance, "start_in_stance", 524),
  detail::estimator_row(Var::kLogCapacity, "log_capacity", 525),
  {Var::kGravity, "gravity", 526, Causality::kParameter, Variability::kFixed, VarType::kFloat64, {0, 0}, "m/s2",
   "Gravity magnitude of the estimator's model (along -z World)", kDefaultGravity},
  {Var::kUrdf, "urdf", 527, Causality::kParameter, Variability::kFixed, VarType::kString, {0, 0}, "",
   "Robot model: URDF file name relative to the FMU's resources/ folder", 0.0, nullptr, kDefaultUrdf},
  detail::estimator_row(Var::kSigmaValid, "force_map.sigma_valid", 528),
  detail::estimator_row(Var::kHoldEveryContact, "hold_every_contact", 529),
  detail::estimator_row(Var::kFrictionCompensation, "friction_compensation.enabled", 530),
  detail::estimator_row(Var::kFrictionDamping, "friction_compensation.damping", 531),
  detail::estimator_row(Var::kFrictionDry, "friction_compensation.dry", 532),
  detail::estimator_row(Var::kFrictionVelocity, "friction_compensation.velocity", 533),
  detail::estimator_row(Var::kFrictionScale, "friction_compensation.scale", 534),
  {Var::kRotorModel, "rotor_model", 535, Causality::kParameter, Variability::kFixed, VarType::kInt32, {0, 0}, "",
   "Estimator's rotor model from the URDF drives: 0 exact (spinning bodies), 1 armature, 2 lumped (no spin)", 1.0},
  // ---- the trunk-state source and its Kalman filter (estimator/state_estimator.hpp) ----
  {Var::kTrunkStateSource, "trunk_state_source", 536, Causality::kParameter, Variability::kFixed, VarType::kInt32, {0, 0}, "",
   "Trunk position and velocity: 0 the inputs p_WB, v_WB; 1 the internal Kalman filter (IMU quat_WB, w_B, f_B + leg "
   "kinematics, each leg trusted by the previous sample's p_contact; p_WB, v_WB inputs then ignored)", 0.0},
  {Var::kKalmanP0X, "state_estimator.p0_x", 537, Causality::kParameter, Variability::kFixed, VarType::kFloat64, {0, 0}, "m",
   "Kalman filter: initial trunk position in World, x (the odometry origin; the robot starts at rest)"},
  {Var::kKalmanP0Y, "state_estimator.p0_y", 538, Causality::kParameter, Variability::kFixed, VarType::kFloat64, {0, 0}, "m",
   "Kalman filter: initial trunk position in World, y"},
  {Var::kKalmanP0Z, "state_estimator.p0_z", 539, Causality::kParameter, Variability::kFixed, VarType::kFloat64, {0, 0}, "m",
   "Kalman filter: initial trunk position in World, z"},
  detail::estimator_row(Var::kKalmanAccelNoise, "state_estimator.accel_noise", 540),
  detail::estimator_row(Var::kKalmanPositionNoise, "state_estimator.position_noise", 541),
  detail::estimator_row(Var::kKalmanFootStanceNoise, "state_estimator.foot_stance_noise", 542),
  detail::estimator_row(Var::kKalmanFootSwingNoise, "state_estimator.foot_swing_noise", 543),
  detail::estimator_row(Var::kKalmanAccelBias, "state_estimator.accel_bias_states", 544),
  detail::estimator_row(Var::kKalmanAccelBiasNoise, "state_estimator.accel_bias_noise", 545),
  detail::estimator_row(Var::kKalmanInitialAccelBiasStd, "state_estimator.initial_accel_bias_std", 546),
  detail::estimator_row(Var::kKalmanKinematicPositionStd, "state_estimator.kinematic_position_std", 547),
  detail::estimator_row(Var::kKalmanKinematicVelocityStanceStd, "state_estimator.kinematic_velocity_stance_std", 548),
  detail::estimator_row(Var::kKalmanKinematicVelocitySwingStd, "state_estimator.kinematic_velocity_swing_std", 549),
  detail::estimator_row(Var::kKalmanUseFootHeight, "state_estimator.foot_height_rows", 550),
  detail::estimator_row(Var::kKalmanFootHeight, "state_estimator.foot_height", 551),
  detail::estimator_row(Var::kKalmanFootHeightStanceStd, "state_estimator.foot_height_stance_std", 552),
  detail::estimator_row(Var::kKalmanFootHeightSwingStd, "state_estimator.foot_height_swing_std", 553),
  detail::estimator_row(Var::kKalmanInitialPositionStd, "state_estimator.initial_position_std", 554),
  detail::estimator_row(Var::kKalmanInitialVelocityStd, "state_estimator.initial_velocity_std", 555),
  detail::estimator_row(Var::kKalmanInitialFootStd, "state_estimator.initial_foot_std", 556),
  // ---- the robot's leg map (as the plant FMU's) ----
  detail::leg_map_row(Var::kLegs, 557),
  detail::default_foot_radius_row(Var::kDefaultFootRadius, 558),
  detail::balance_inertia_row(Var::kBalanceInertia, 559),
}};
// clang-format on

// ---- derived layout (compile time), bound to this table ----
using EstimatorTable = Table<kVariables>;
using EstimatorValues = Values<kVariables>;
inline constexpr const auto& kLayout = EstimatorTable::layout;
inline constexpr const auto& kVrIndex = EstimatorTable::vr_index;

constexpr const VariableDef& var(Var id) { return kVariables[static_cast<int>(id)]; }
constexpr int type_count(VarType t) { return EstimatorTable::type_count(t); }
constexpr int slot(Var id) { return EstimatorTable::slot(id); }

// Each parameter table row's FMU variable, in the table's order (Var::kCount: none).
template <std::size_t N, class Rows>
constexpr std::array<Var, N> variables_of(const Rows& rows) {
  std::array<Var, N> ids{};
  for (std::size_t i = 0; i < N; ++i) {
    ids[i] = Var::kCount;
    for (const VariableDef& row : kVariables)
      if (row.name == rows[i].name) ids[i] = row.id;
  }
  return ids;
}
inline constexpr auto kEstimatorParamVars =
    variables_of<std::size(estimator::kEstimatorParameters)>(estimator::kEstimatorParameters);
inline constexpr auto kStateParamVars = variables_of<std::size(estimator::kStateEstimatorParameters)>(
    estimator::kStateEstimatorParameters);
template <std::size_t N>
constexpr bool all_found(const std::array<Var, N>& ids) {
  for (Var id : ids)
    if (id == Var::kCount) return false;
  return true;
}
static_assert(all_found(kEstimatorParamVars) && all_found(kStateParamVars),
              "a parameter of estimator/parameters.hpp has no FMU variable");

static_assert(EstimatorTable::consistent(),
              "variable table: rows out of order or vr ranges overlap");
static_assert(var(Var::kTauD).elements() == 18);
static_assert(type_count(VarType::kString) == 2);  // urdf, robot.legs
static_assert(var(Var::kKalmanInitialFootStd).vr == 556);

// Deterministic fingerprint of the table (FMI 2 guid / FMI 3 instantiationToken), "{...}".
std::string instantiation_token();
// The estimator FMU's texts for the generator (fmu/tools/generate_fmu_files.cpp).
const ModelInfo& estimator_model_info();

}  // namespace footfall::fmu
