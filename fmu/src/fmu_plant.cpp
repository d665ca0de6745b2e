#include "footfall/fmu/fmu_plant.hpp"

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <span>
#include <stdexcept>
#include <string>

#include "footfall/fmu/plant_variables.hpp"
#include "leg_map_parameter.hpp"
#include "footfall/model/terrain_text.hpp"

namespace footfall::fmu {
namespace {

// The outputs read after every step, in the order read_sample() unpacks them.
constexpr PlantVar kOutF64[] = {PlantVar::kQJoint,
                                PlantVar::kQdJoint,
                                PlantVar::kTauMeasured,
                                PlantVar::kQuatWB,
                                PlantVar::kWB,
                                PlantVar::kFB,
                                PlantVar::kPWB,
                                PlantVar::kVWB,
                                PlantVar::kTrueQuatWB,
                                PlantVar::kTruePWB,
                                PlantVar::kTrueVWB,
                                PlantVar::kTrueWWB,
                                PlantVar::kTrueQJoint,
                                PlantVar::kTrueQdJoint,
                                PlantVar::kTrueFW,
                                PlantVar::kTruePWF,
                                PlantVar::kTrueNormalForce,
                                PlantVar::kTruePenetration,
                                PlantVar::kIntegratorStats};

std::string fmu_name(const Fmu& fmu) { return "plant FMU '" + fmu.path() + "'"; }

const ModelVariable& find_variable(const Fmu& fmu, const VariableDef& def,
                                   const std::string& name) {
  const ModelVariable* v = fmu.description().find(name);
  if (v == nullptr)
    throw FmuError(fmu_name(fmu) + ": no variable '" + name + "' (an " +
                   std::string(causality_name(def.causality)) +
                   " of footfall's plant FMU, plant_variables.hpp): not that FMU, or an older one");
  if (v->causality != causality_name(def.causality))
    throw FmuError(fmu_name(fmu) + ": variable '" + name + "' is an " + v->causality +
                   ", footfall's plant FMU has an " + std::string(causality_name(def.causality)));
  return *v;
}

// The value references of one row: FMI 3 the row's (its size checked), FMI 2 its scalars'.
void add_vrs(const Fmu& fmu, PlantVar id, std::vector<std::uint32_t>& vrs) {
  const VariableDef& def = plant_var(id);
  const int n = def.elements();
  if (fmu.fmi_version() == 3) {
    const ModelVariable& v = find_variable(fmu, def, std::string(def.name));
    if (static_cast<int>(v.elements()) != n)
      throw FmuError(fmu_name(fmu) + ": variable '" + std::string(def.name) + "' has " +
                     std::to_string(v.elements()) + " elements, footfall's plant FMU has " +
                     std::to_string(n));
    vrs.push_back(v.vr);
    return;
  }
  for (int e = 0; e < n; ++e) vrs.push_back(find_variable(fmu, def, scalar_name(def, e)).vr);
}

// What the FMU's parameters cannot say.
void check_fixed_settings(const FmuPlantSettings& s) {
  if (!model::uniform_gear_ratios(s.params.sensors))
    throw std::invalid_argument(
        "plant FMU: SensorParams.gear_ratio: the legs' gear ratios differ, and the FMU's "
        "sensors.gear_ratio is one per joint role (abad, hip, knee) for every leg: run it with "
        "the in-process plant");
  if (s.params.rotors == model::RotorModel::kArmature)
    throw std::invalid_argument(
        "plant FMU: robot.rotors armature is an estimator-only model (the plant's are exact or "
        "lumped)");
  if (s.params.sensors.seed > 0x7fffffffu)
    throw std::invalid_argument("plant FMU: SensorParams.seed = " +
                                std::to_string(s.params.sensors.seed) +
                                " does not fit the FMU's Int32 parameter seed (0 .. 2^31 - 1)");
}

}  // namespace

FmuPlant::FmuPlant(const std::string& fmu_path, const FmuPlantSettings& settings)
    : h_(settings.params.sensors.dt) {
  check_fixed_settings(settings);
  fmu_ = std::make_shared<const Fmu>(fmu_path);
  resolve_vrs();
  instance_ = std::make_unique<FmuInstance>(fmu_, "plant");
  set_parameters(settings);
  FmuInstance& in = *instance_;
  in.check(in.enter_initialization(0.0), "enterInitializationMode");
  in.check(in.exit_initialization(), "exitInitializationMode (the plant's parameters)");
  read_sample(0);
}

FmuPlant::~FmuPlant() = default;

int FmuPlant::fmi_version() const { return fmu_->fmi_version(); }
const std::string& FmuPlant::path() const { return fmu_->path(); }

void FmuPlant::resolve_vrs() {
  add_vrs(*fmu_, PlantVar::kTauJoint, tau_vrs_);
  std::size_t n = 0;
  for (const PlantVar id : kOutF64) {
    add_vrs(*fmu_, id, out_f64_vrs_);
    n += static_cast<std::size_t>(plant_var(id).elements());
  }
  add_vrs(*fmu_, PlantVar::kQdValid, qd_valid_vr_);
  out_f64_.assign(n, 0.0);
  tau_values_.assign(12, 0.0);
}

void FmuPlant::set_parameters(const FmuPlantSettings& s) {
  FmuInstance& in = *instance_;
  int set = 0;                         // every parameter row of the table, counted below
  const auto what = [](PlantVar id) {  // check() names the FMU
    return "setting parameter " + std::string(plant_var(id).name);
  };
  const auto f64 = [&](PlantVar id, std::span<const double> x) {
    std::vector<std::uint32_t> vrs;
    add_vrs(*fmu_, id, vrs);
    in.check(in.set_float64(vrs.data(), vrs.size(), x.data(), x.size()), what(id));
    ++set;
  };
  const auto real = [&](PlantVar id, double x) { f64(id, std::span<const double>(&x, 1)); };
  const auto i32 = [&](PlantVar id, std::int32_t x) {
    std::vector<std::uint32_t> vrs;
    add_vrs(*fmu_, id, vrs);
    in.check(in.set_int32(vrs.data(), 1, &x, 1), what(id));
    ++set;
  };
  const auto boolean = [&](PlantVar id, bool x) {
    std::vector<std::uint32_t> vrs;
    add_vrs(*fmu_, id, vrs);
    in.check(in.set_bool(vrs.data(), 1, &x, 1), what(id));
    ++set;
  };
  const auto string = [&](PlantVar id, const std::string& x) {
    std::vector<std::uint32_t> vrs;
    add_vrs(*fmu_, id, vrs);
    const char* c = x.c_str();
    in.check(in.set_string(vrs.data(), 1, &c, 1), what(id));
    ++set;
  };

  // The table's rows, each by its FMU variable's type (the FMU checks the values against the
  // table at exitInitializationMode; a value no Int32 holds is refused here).
  const auto rows = model::plant_parameters();
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const PlantVar id = kPlantParamVars[i];
    const double x = rows[i].get(s.params);
    switch (plant_var(id).type) {
      case VarType::kInt32:
        if (!(x >= INT32_MIN && x <= INT32_MAX))
          throw std::invalid_argument("plant FMU: " + std::string(rows[i].name) + " = " +
                                      estimator::detail::format_number(x) +
                                      " does not fit the FMU's Int32 parameter");
        i32(id, static_cast<std::int32_t>(x));
        break;
      case VarType::kBoolean: boolean(id, x != 0.0); break;
      default: real(id, x); break;
    }
  }
  std::string urdf = "cheetah3.urdf";  // the FMU's own copy (fmu/CMakeLists.txt)
  if (!s.urdf_file.empty()) {          // into the unzipped resources/ folder
    urdf = "footfall_robot.urdf";
    fmu_->copy_into_resources(s.urdf_file, urdf);
  }
  string(PlantVar::kUrdf, urdf);
  string(PlantVar::kLegs, detail::leg_map_parameter_text(fmu_name(*fmu_), s.legs));
  real(PlantVar::kDefaultFootRadius, s.legs.default_foot_radius);
  boolean(PlantVar::kBalanceInertia, s.legs.balance_inertia);
  std::array<double, model::kJointsPerLeg> gear{};
  for (int i = 0; i < model::kJointsPerLeg; ++i)
    gear[static_cast<std::size_t>(i)] = model::kPlantVectorParameters[0].get(s.params, i);
  f64(PlantVar::kGearRatio, gear);
  i32(PlantVar::kSeed, static_cast<std::int32_t>(s.params.sensors.seed));
  f64(PlantVar::kStandJoints, s.stand_joints);
  real(PlantVar::kInitialClearance, s.initial_clearance);
  std::string terrain;  // "": flat at ground_height
  double ground_height = 0.0;
  if (const auto* flat = std::get_if<model::FlatParams>(&s.terrain.params)) {
    ground_height = flat->height;
  } else {
    terrain = "footfall_terrain.txt";
    const std::filesystem::path file = std::filesystem::path(fmu_->resources_dir()) / terrain;
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out << model::terrain_text(s.terrain);
    out.close();
    if (!out)
      throw FmuError(fmu_name(*fmu_) + ": cannot write the terrain file '" + file.string() +
                     "' into its resources folder");
  }
  real(PlantVar::kGroundHeight, ground_height);
  string(PlantVar::kTerrain, terrain);
  real(PlantVar::kGravity, s.params.sensors.gravity);
  boolean(PlantVar::kAccelerometerDynamics, s.accelerometer_dynamics);
  boolean(PlantVar::kKeepStateHistory, s.keep_state_history);
  int parameters = 0;
  for (const VariableDef& row : kPlantVariables)
    parameters += row.causality == Causality::kParameter ? 1 : 0;
  if (set != parameters)
    throw std::logic_error("FmuPlant sets " + std::to_string(set) + " of the plant table's " +
                           std::to_string(parameters) + " parameters");
}

// The per-sample path: no allocation (the check() messages are literals; FmuInstance::check
// names the FMU itself).
void FmuPlant::step(const Eigen::VectorXd& tau) {
  if (tau.size() != 12)
    throw std::invalid_argument("plant FMU: " + std::to_string(tau.size()) +
                                " joint torques, the FMU takes the 12 leg joints' (tau_joint)");
  for (int j = 0; j < 12; ++j) {
    if (!std::isfinite(tau[j]))
      throw std::invalid_argument("plant FMU: joint torque " + std::to_string(j) +
                                  " is not finite");
    tau_values_[static_cast<std::size_t>(j)] = tau[j];
  }
  FmuInstance& in = *instance_;
  in.check(in.set_float64(tau_vrs_.data(), tau_vrs_.size(), tau_values_.data(), 12),
           "setting tau_joint");
  const long long k = sample_.k;
  in.check(in.do_step(static_cast<double>(k) * h_, h_), "doStep");
  sample_.truth.tau_cmd = Eigen::Map<const model::SensorJointVector>(tau_values_.data());
  read_sample(k + 1);
}

FmuPlant::Snapshot FmuPlant::save() {
  Snapshot s;
  s.fmu_state = instance_->saved_state();
  s.sample = sample_;
  s.stats = stats_;
  s.tau = tau_values_;
  return s;
}

void FmuPlant::restore(const Snapshot& s) {
  if (s.tau.size() != tau_values_.size())
    throw std::invalid_argument("plant FMU: the snapshot holds " + std::to_string(s.tau.size()) +
                                " torques, the FMU takes " + std::to_string(tau_values_.size()));
  instance_->restore_saved_state(s.fmu_state);
  sample_ = s.sample;
  stats_ = s.stats;
  tau_values_ = s.tau;
}

void FmuPlant::read_sample(long long k) {
  FmuInstance& in = *instance_;
  in.check(
      in.get_float64(out_f64_vrs_.data(), out_f64_vrs_.size(), out_f64_.data(), out_f64_.size()),
      "reading the outputs");
  bool qd_valid = false;
  in.check(in.get_bool(qd_valid_vr_.data(), 1, &qd_valid, 1), "reading qd_valid");
  const double* p = out_f64_.data();
  const auto take = [&p](auto& v) {  // a fixed-size Eigen vector
    for (Eigen::Index i = 0; i < v.size(); ++i) v[i] = *p++;
  };
  const auto quat = [&p](Eigen::Quaterniond& q) {
    q = Eigen::Quaterniond(p[0], p[1], p[2], p[3]);
    p += 4;
  };
  model::PlantSample& s = sample_;
  s.k = k;
  const double t = static_cast<double>(k) * h_;  // SampledPlant's grid
  model::MeasuredSample& m = s.measured;
  m.t = t;
  take(m.q);
  take(m.qd);
  m.qd_valid = qd_valid;
  take(m.tau);
  quat(m.quat_WB);
  take(m.w_B);
  take(m.f_B);
  take(m.p_WB);
  take(m.v_WB);
  model::TrueSample& tr = s.truth;
  tr.t = t;
  quat(tr.quat_WB);
  take(tr.p_WB);
  take(tr.v_WB);
  take(tr.w_WB);
  take(tr.q);
  take(tr.qd);
  for (model::FootContact& c : s.contacts) take(c.f_W);
  for (Eigen::Vector3d& p_WF : s.p_WF) take(p_WF);
  for (model::FootContact& c : s.contacts) c.normal_force = *p++;
  for (model::FootContact& c : s.contacts) {
    c.penetration = *p++;
    c.in_contact = c.penetration > 0.0;
  }
  stats_.steps = static_cast<long>(p[0]);
  stats_.rhs_evals = static_cast<long>(p[1]);
  stats_.jac_evals = static_cast<long>(p[2]);
  stats_.error_test_fails = static_cast<long>(p[3]);
  stats_.nonlinear_fails = static_cast<long>(p[4]);
}

}  // namespace footfall::fmu
