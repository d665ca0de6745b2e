#include "plant_model.hpp"

#include <filesystem>
#include <stdexcept>

#include "footfall/model/terrain.hpp"
#include "robot_files.hpp"

namespace footfall::fmu {
namespace {

// The ranges of the FMU's own parameters (closed); the table's rows carry theirs.
struct Range {
  PlantVar id;
  double lo, hi;
};
constexpr Range kRanges[] = {
    {PlantVar::kInitialClearance, 0.0, 1.0},
    {PlantVar::kGroundHeight, -1e3, 1e3},
    {PlantVar::kGravity, 0.0, 100.0},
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

// A parameter's value as the table's double (Int32, Boolean or Float64 storage).
double parameter_value(const PlantValues& v, PlantVar id) {
  switch (plant_var(id).type) {
    case VarType::kInt32: return static_cast<double>(i32(v, id));
    case VarType::kBoolean: return flag(v, id) ? 1.0 : 0.0;
    default: return f64(v, id);
  }
}

// The table's settings (model/plant_parameters.hpp) from the FMU's parameters, checked by the
// table (a message names the FMU variable = the row); sensors' seed and gravity are the FMU's.
model::PlantParams plant_params_from(const PlantValues& v) {
  for (const Range& r : kRanges) {
    const double x = f64(v, r.id);
    if (!(x >= r.lo && x <= r.hi))
      throw std::invalid_argument("parameter " + std::string(plant_var(r.id).name) + " = " +
                                  fmt_double(x) + " is invalid: must be in [" +
                                  estimator::detail::format_number(r.lo) + ", " +
                                  estimator::detail::format_number(r.hi) + "]");
  }
  if (const int seed = i32(v, PlantVar::kSeed); seed < 0)
    throw std::invalid_argument("parameter seed = " + std::to_string(seed) +
                                " is invalid: must be >= 0");
  model::PlantParams p;
  const auto rows = model::plant_parameters();
  for (std::size_t i = 0; i < rows.size(); ++i) {
    // Checked before it is set: a setter may map a value it cannot hold (a choice's index).
    const double x = parameter_value(v, kPlantParamVars[i]);
    if (!estimator::allowed(rows[i], x))
      throw std::invalid_argument("parameter " + std::string(rows[i].name) + " = " +
                                  fmt_double(x) + " is invalid: must be " +
                                  estimator::rule_text(rows[i]));
    rows[i].set(p, x);
  }
  const model::PlantVectorDef& gear = model::kPlantVectorParameters[0];  // sensors.gear_ratio
  for (int i = 0; i < gear.size; ++i) gear.set(p, i, f64(v, PlantVar::kGearRatio, i));
  if (const auto problem = model::find_vector_problem(p))
    throw std::invalid_argument("parameter " + *problem);
  if (const auto problem = model::find_cross_problem(p))  // each row was checked above
    throw std::invalid_argument("parameter " + std::string(problem->param->name) + " = " +
                                fmt_double(problem->value) + " is invalid: must be " + problem->rule);
  p.sensors.seed = static_cast<std::uint64_t>(i32(v, PlantVar::kSeed));
  p.sensors.gravity = f64(v, PlantVar::kGravity);
  return p;
}

// The leg map of robot.legs (the grammar of --legs) with robot.default_foot_radius and
// robot.balance_inertia.
model::LegMapConfig leg_map_from(const PlantValues& v) {
  return leg_map_parameters(v.s[static_cast<std::size_t>(plant_slot(PlantVar::kLegs))],
                            f64(v, PlantVar::kDefaultFootRadius),
                            flag(v, PlantVar::kBalanceInertia));
}

// The ground: flat at ground_height, or the terrain file the parameter terrain names (then
// ground_height must stay 0: the ground is given in one place).
model::TerrainSpec terrain_from(const std::string& resource_dir, const PlantValues& v) {
  const std::string& name = v.s[static_cast<std::size_t>(plant_slot(PlantVar::kTerrain))];
  const double ground = f64(v, PlantVar::kGroundHeight);
  if (name.empty()) return model::TerrainSpec{model::FlatParams{ground}};
  if (ground != 0.0)
    throw std::invalid_argument("parameter ground_height = " + fmt_double(ground) +
                                " is invalid with a terrain file (terrain = '" + name +
                                "'): must be 0 (the file gives the ground)");
  return load_terrain_file(resource_dir, name);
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
  model::PlantParams p = plant_params_from(v);
  const model::RobotDescription robot =
      load_leg_robot(resource_dir_, v.s[static_cast<std::size_t>(plant_slot(PlantVar::kUrdf))],
                     leg_map_from(v));
  p.use_stated_encoder_counts(model::stated_encoder_counts(robot));  // the leg joints' gear ratios stay Cheetah 3's, as in the loop
  auto b = std::make_unique<Built>();
  b->parameters = v;
  b->keep_history = flag(v, PlantVar::kKeepStateHistory);
  b->terrain = model::make_terrain(terrain_from(resource_dir_, v));
  b->robot = std::make_unique<model::RobotModel>(robot, p.model_options(p.sensors.gravity),
                                                 b->terrain, p.contact);
  Eigen::VectorXd joints(12);
  for (int j = 0; j < 12; ++j) joints[j] = f64(v, PlantVar::kStandJoints, j);
  if (const auto bad =
          model::leg_joint_outside_limits(robot, joints.head<12>(), p.joint_limit_scale))
    throw std::invalid_argument("parameter stand_joints: " + *bad);
  // The lowest foot sphere `initial_clearance` above the ground: the robot's spheres (the URDF's
  // collision sphere, else robot.default_foot_radius), which the contact uses.
  const Eigen::VectorXd q0 =
      b->robot->standing_q(joints, *b->terrain, f64(v, PlantVar::kInitialClearance));
  model::SampledPlantOptions unit_options;  // snapshots: what the FMU state replays
  unit_options.snapshots = flag(v, PlantVar::kKeepStateHistory);
  unit_options.acceleration = flag(v, PlantVar::kAccelerometerDynamics);
  b->unit = std::make_unique<model::SampledPlant>(*b->robot, q0,
                                                  Eigen::VectorXd::Zero(b->robot->nu()),
                                                  p.integrator, p.sensors, unit_options);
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
  const model::IntegratorStats st = unit_->plant().counters();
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
