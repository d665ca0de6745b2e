#include "plant_model.hpp"

#include <filesystem>
#include <stdexcept>

#include "footfall/model/terrain.hpp"
#include "robot_files.hpp"

namespace footfall::fmu {
namespace {

// The parameters' ranges (closed unless noted), checked before anything is built so that a
// message names the FMU's parameter (the model structs' own checks name their C++ fields).
struct Range {
  PlantVar id;
  double lo, hi;
  bool lo_open;  // lo excluded
};
constexpr Range kRanges[] = {
    {PlantVar::kSamplePeriod, 0.0, 1.0, true},
    {PlantVar::kInitialClearance, 0.0, 1.0, false},
    {PlantVar::kGroundHeight, -1e3, 1e3, false},
    {PlantVar::kGravity, 0.0, 100.0, false},
    {PlantVar::kContactStiffness, 0.0, 1e9, true},
    {PlantVar::kContactDissipation, 0.0, 1e3, false},
    {PlantVar::kFrictionCoefficient, 0.0, 10.0, false},
    {PlantVar::kSlipVelocity, 0.0, 10.0, true},
    {PlantVar::kFootRadius, 0.0, 1.0, true},
    {PlantVar::kJointLimitScale, 0.0, 1e6, false},
    {PlantVar::kVelocityCutoff, 0.0, 1e6, false},
    {PlantVar::kTorqueNoise, 0.0, 1e3, false},
    {PlantVar::kOrientationNoise, 0.0, 1.0, false},
    {PlantVar::kGyroNoise, 0.0, 1e2, false},
    {PlantVar::kGyroBias, 0.0, 1e2, false},
    {PlantVar::kPositionNoise, 0.0, 10.0, false},
    {PlantVar::kVelocityNoise, 0.0, 10.0, false},
    {PlantVar::kAccelNoise, 0.0, 1e3, false},
    {PlantVar::kAccelBias, 0.0, 1e3, false},
    {PlantVar::kRtol, 0.0, 1.0, true},
    {PlantVar::kAtolQ, 0.0, 1.0, true},
    {PlantVar::kAtolU, 0.0, 10.0, true},
    // IntegratorConfig::validate's rules (max_step >= 0, dgamma_lsetup > 0), bounded above.
    {PlantVar::kMaxStep, 0.0, 1e3, false},
    {PlantVar::kDgammaLsetup, 0.0, 1e3, true},
};

constexpr const char* kNoHistory =
    "the plant keeps no state history (parameter keep_state_history = false), so it has no FMU "
    "state to save or restore once initialized: set keep_state_history = true for FMU states";

// The storage index of a row's element.
std::size_t at(PlantVar id, int element = 0) {
  return static_cast<std::size_t>(plant_slot(id)) + static_cast<std::size_t>(element);
}

double f64(const PlantValues& v, PlantVar id, int element = 0) { return v.f64[at(id, element)]; }
std::int32_t i32(const PlantValues& v, PlantVar id) {
  return v.i32[static_cast<std::size_t>(plant_slot(id))];
}
bool flag(const PlantValues& v, PlantVar id) {
  return v.b[static_cast<std::size_t>(plant_slot(id))];
}

void check_ranges(const PlantValues& v) {
  for (const Range& r : kRanges) {
    const double x = f64(v, r.id);
    if (x < r.lo || x > r.hi || (r.lo_open && x == r.lo))
      throw std::invalid_argument("parameter " + std::string(plant_var(r.id).name) + " = " +
                                  fmt_double(x) + " must be in " + (r.lo_open ? "(" : "[") +
                                  fmt_double(r.lo) + ", " + fmt_double(r.hi) + "]");
  }
  const auto int_in = [&v](PlantVar id, int lo, int hi) {
    const int x = i32(v, id);
    if (x < lo || x > hi)
      throw std::invalid_argument("parameter " + std::string(plant_var(id).name) + " = " +
                                  std::to_string(x) + " must be in [" + std::to_string(lo) + ", " +
                                  std::to_string(hi) + "]");
  };
  int_in(PlantVar::kSeed, 0, 0x7fffffff);
  const int counts = i32(v, PlantVar::kEncoderCounts);
  if (counts < 0 || counts > (1 << 30))
    throw std::invalid_argument("parameter encoder_counts = " + std::to_string(counts) +
                                " must be 0 (the URDF's <footfall:encoder>, else 4096) or in [1, " +
                                std::to_string(1 << 30) + "]");
  int_in(PlantVar::kRhs, 0, 1);
  int_in(PlantVar::kMaxSteps, 1, 0x7fffffff);  // IntegratorConfig::validate: > 0
  int_in(PlantVar::kLsetupMaxSteps, 1, 0x7fffffff);
  int_in(PlantVar::kJacMaxSteps, 1, 0x7fffffff);
  const int rotors = i32(v, PlantVar::kRotors);
  if (rotors != 0 && rotors != 2)
    throw std::invalid_argument("parameter rotors = " + std::to_string(rotors) +
                                " must be 0 (exact) or 2 (lumped)");
}

model::ContactParams contact_from(const PlantValues& v) {
  model::ContactParams c;
  c.stiffness = f64(v, PlantVar::kContactStiffness);
  c.dissipation = f64(v, PlantVar::kContactDissipation);
  c.friction_coefficient = f64(v, PlantVar::kFrictionCoefficient);
  c.slip_velocity = f64(v, PlantVar::kSlipVelocity);
  c.foot_radius = f64(v, PlantVar::kFootRadius);
  return c;
}

model::ModelOptions options_from(const PlantValues& v) {
  model::ModelOptions o;
  o.gravity = f64(v, PlantVar::kGravity);
  o.joint_friction = flag(v, PlantVar::kJointFriction);
  o.rotors =
      i32(v, PlantVar::kRotors) == 2 ? model::RotorModel::kLumped : model::RotorModel::kExact;
  o.actuator = flag(v, PlantVar::kActuator);
  o.joint_limit_scale = f64(v, PlantVar::kJointLimitScale);
  return o;
}

// The encoders' counts per motor revolution: the parameter, or with 0 the URDF's stated
// resolution, else SensorParams' default (the rule of footfall's loop: robot_defaults.cpp).
int encoder_counts_from(const PlantValues& v, const model::RobotDescription& robot) {
  const int given = i32(v, PlantVar::kEncoderCounts);
  if (given > 0) return given;
  const int stated = model::stated_encoder_counts(robot);
  return stated > 0 ? stated : model::SensorParams{}.encoder_counts_per_motor_rev;
}

// The sensors; the leg joints' gear ratios stay SensorParams' (Cheetah 3's), as in the loop.
model::SensorParams sensors_from(const PlantValues& v, const model::RobotDescription& robot) {
  model::SensorParams s;
  s.dt = f64(v, PlantVar::kSamplePeriod);
  s.seed = static_cast<std::uint64_t>(i32(v, PlantVar::kSeed));
  s.gravity = f64(v, PlantVar::kGravity);
  s.encoder_counts_per_motor_rev = encoder_counts_from(v, robot);
  s.velocity_cutoff_hz = f64(v, PlantVar::kVelocityCutoff);
  s.tau_noise_std = f64(v, PlantVar::kTorqueNoise);
  s.orientation_noise_std = f64(v, PlantVar::kOrientationNoise);
  s.gyro_noise_std = f64(v, PlantVar::kGyroNoise);
  s.gyro_bias_std = f64(v, PlantVar::kGyroBias);
  s.position_noise_std = f64(v, PlantVar::kPositionNoise);
  s.velocity_noise_std = f64(v, PlantVar::kVelocityNoise);
  s.accel_noise_std = f64(v, PlantVar::kAccelNoise);
  s.accel_bias_std = f64(v, PlantVar::kAccelBias);
  return s;
}

model::IntegratorConfig integrator_from(const PlantValues& v) {
  model::IntegratorConfig c;
  c.rtol = f64(v, PlantVar::kRtol);
  c.atol_q = f64(v, PlantVar::kAtolQ);
  c.atol_u = f64(v, PlantVar::kAtolU);
  c.rhs = i32(v, PlantVar::kRhs) == 1 ? model::IntegratorConfig::Rhs::kEigen
                                      : model::IntegratorConfig::Rhs::kSimbody;
  c.restart_at_samples = flag(v, PlantVar::kRestartAtSamples);
  c.max_steps = i32(v, PlantVar::kMaxSteps);
  c.max_step = f64(v, PlantVar::kMaxStep);
  c.project_quaternion = flag(v, PlantVar::kProjectQuaternion);
  c.analytic_jacobian = flag(v, PlantVar::kAnalyticJacobian);
  c.lsetup_max_steps = i32(v, PlantVar::kLsetupMaxSteps);
  c.dgamma_lsetup = f64(v, PlantVar::kDgammaLsetup);
  c.jac_max_steps = i32(v, PlantVar::kJacMaxSteps);
  return c;
}

// The publishing helpers: row <- values.
template <class V>
void put(PlantValues& v, PlantVar id, const V& x) {
  double* dst = v.f64.data() + plant_slot(id);
  for (Eigen::Index i = 0; i < x.size(); ++i) dst[i] = x[i];
}
void put_quat(PlantValues& v, PlantVar id, const Eigen::Quaterniond& q) {
  double* dst = v.f64.data() + plant_slot(id);
  dst[0] = q.w(), dst[1] = q.x(), dst[2] = q.y(), dst[3] = q.z();
}

}  // namespace

struct PlantModel::Built {
  PlantValues parameters;    // the values it was built for (parameters compared only)
  bool keep_history = true;  // parameter keep_state_history
  std::shared_ptr<const model::Terrain> terrain;
  std::unique_ptr<model::RobotModel> robot;
  std::unique_ptr<model::SampledPlant> unit;
};

PlantModel::PlantModel(const std::string& resource_dir) : resource_dir_(resource_dir) {}
PlantModel::~PlantModel() = default;

std::unique_ptr<PlantModel::Built> PlantModel::build(const Values& v) const {
  check_ranges(v);
  const model::RobotDescription robot =
      load_leg_robot(resource_dir_, v.s[static_cast<std::size_t>(plant_slot(PlantVar::kUrdf))]);
  auto b = std::make_unique<Built>();
  b->parameters = v;
  b->keep_history = flag(v, PlantVar::kKeepStateHistory);
  model::TerrainSpec spec;
  spec.params = model::FlatParams{f64(v, PlantVar::kGroundHeight)};
  b->terrain = model::make_terrain(spec);
  const model::ContactParams contact = contact_from(v);
  b->robot = std::make_unique<model::RobotModel>(robot, options_from(v), b->terrain, contact);
  Eigen::VectorXd joints(12);
  for (int j = 0; j < 12; ++j) joints[j] = f64(v, PlantVar::kStandJoints, j);
  const Eigen::VectorXd q0 = b->robot->standing_q(joints, *b->terrain, contact.foot_radius,
                                                  f64(v, PlantVar::kInitialClearance));
  model::SampledPlantOptions unit_options;  // snapshots: what the FMU state replays
  unit_options.snapshots = flag(v, PlantVar::kKeepStateHistory);
  unit_options.acceleration = flag(v, PlantVar::kAccelerometerDynamics);
  b->unit = std::make_unique<model::SampledPlant>(
      *b->robot, q0, Eigen::VectorXd::Zero(b->robot->nu()), integrator_from(v),
      sensors_from(v, robot), unit_options);
  return b;
}

void PlantModel::configure(const Values& v) {
  built_ = build(v);
  unit_ = built_->unit.get();
}

void PlantModel::unconfigure() {
  built_.reset();
  unit_ = nullptr;
}

Status PlantModel::compute(double /*t*/, Values& v) {
  const model::PlantSample& s = unit_->sample();
  const model::MeasuredSample& m = s.measured;
  put(v, PlantVar::kQJoint, m.q);
  put(v, PlantVar::kQdJoint, m.qd);
  v.b[static_cast<std::size_t>(plant_slot(PlantVar::kQdValid))] = m.qd_valid;
  put(v, PlantVar::kTauMeasured, m.tau);
  put_quat(v, PlantVar::kQuatWB, m.quat_WB);
  put(v, PlantVar::kWB, m.w_B);
  put(v, PlantVar::kFB, m.f_B);
  put(v, PlantVar::kPWB, m.p_WB);
  put(v, PlantVar::kVWB, m.v_WB);
  const model::TrueSample& t = s.truth;
  put_quat(v, PlantVar::kTrueQuatWB, t.quat_WB);
  put(v, PlantVar::kTruePWB, t.p_WB);
  put(v, PlantVar::kTrueVWB, t.v_WB);
  put(v, PlantVar::kTrueWWB, t.w_WB);
  put(v, PlantVar::kTrueQJoint, t.q);
  put(v, PlantVar::kTrueQdJoint, t.qd);
  for (int leg = 0; leg < model::kNumLegs; ++leg) {
    const auto l = static_cast<std::size_t>(leg);
    for (int i = 0; i < 3; ++i) {
      v.f64[at(PlantVar::kTrueFW, 3 * leg + i)] = s.contacts[l].f_W[i];
      v.f64[at(PlantVar::kTruePWF, 3 * leg + i)] = s.p_WF[l][i];
    }
    v.b[at(PlantVar::kTrueContact, leg)] = s.contacts[l].normal_force > 0.0;
    v.f64[at(PlantVar::kTrueNormalForce, leg)] = s.contacts[l].normal_force;
    v.f64[at(PlantVar::kTruePenetration, leg)] = s.contacts[l].penetration;
  }
  const model::IntegratorStats st = unit_->plant().stats();
  double* stats = v.f64.data() + plant_slot(PlantVar::kIntegratorStats);
  stats[0] = static_cast<double>(st.steps);
  stats[1] = static_cast<double>(st.rhs_evals);
  stats[2] = static_cast<double>(st.jac_evals);
  stats[3] = static_cast<double>(st.error_test_fails);
  stats[4] = static_cast<double>(st.nonlinear_fails);
  return Status::kOk;
}

Status PlantModel::enter_step_mode(const SlaveBase& /*log*/, std::string_view /*fn*/,
                                   Status computed) const {
  return computed;
}

Status PlantModel::step(const SlaveBase& log, std::string_view fn, double /*t*/, double /*h*/,
                        Values& v) {
  const Eigen::Map<const Eigen::VectorXd> tau(v.f64.data() + plant_slot(PlantVar::kTauJoint), 12);
  try {
    unit_->step(tau);
  } catch (const model::IntegrationError& e) {
    return log.error(fn, std::string("the plant's integration failed: ") + e.what());
  } catch (const std::exception& e) {
    return log.error(fn, std::string("the plant refused the step: ") + e.what());
  }
  return Status::kOk;
}

std::size_t PlantModel::history_size() const {
  return unit_ != nullptr ? unit_->plant().snapshot_history_size() : 0;
}

void PlantModel::save(std::vector<std::uint8_t>& blob) const {
  if (unit_ != nullptr && !built_->keep_history) throw std::invalid_argument(kNoHistory);
  blob.push_back(unit_ != nullptr ? 1 : 0);
  if (unit_ == nullptr) return;
  const std::vector<std::uint8_t> bytes = unit_->save();
  blob.insert(blob.end(), bytes.begin(), bytes.end());
}

void PlantModel::check_state(const Values& v, std::span<const std::uint8_t> blob) const {
  if (blob.empty() || blob[0] > 1) throw std::invalid_argument("FMU state: malformed plant part");
  if (blob[0] == 0 && blob.size() != 1)
    throw std::invalid_argument("FMU state: trailing bytes after an unconfigured plant");
  if (blob[0] == 1 && !flag(v, PlantVar::kKeepStateHistory))  // no state of this FMU
    throw std::invalid_argument(kNoHistory);
}

bool PlantModel::same_parameters(const Values& v) const {
  if (!built_) return false;
  const PlantValues& p = built_->parameters;
  for (const VariableDef& row : kPlantVariables) {
    if (row.causality != Causality::kParameter) continue;
    for (int e = 0; e < row.elements(); ++e) {
      const std::size_t k = at(row.id, e);
      const bool same = row.type == VarType::kFloat64   ? p.f64[k] == v.f64[k]
                        : row.type == VarType::kInt32   ? p.i32[k] == v.i32[k]
                        : row.type == VarType::kBoolean ? p.b[k] == v.b[k]
                                                        : p.s[k] == v.s[k];
      if (!same) return false;
    }
  }
  return true;
}

void PlantModel::restore(const Values& v, std::span<const std::uint8_t> blob) {
  check_state(v, blob);
  if (blob[0] == 0) {
    unconfigure();
    return;
  }
  const std::span<const std::uint8_t> bytes = blob.subspan(1);
  if (same_parameters(v)) {  // the unit's restore leaves it unchanged if it throws
    unit_->restore(bytes.data(), bytes.size());
    return;
  }
  std::unique_ptr<Built> b = build(v);  // for the saved parameters
  b->unit->restore(bytes.data(), bytes.size());
  built_ = std::move(b);
  unit_ = built_->unit.get();
}

}  // namespace footfall::fmu
