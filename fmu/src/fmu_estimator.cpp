#include "footfall/fmu/fmu_estimator.hpp"
#include "footfall/fmu/signals.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

#include "footfall/fmu/variables.hpp"
#include "leg_map_parameter.hpp"

namespace footfall::fmu {
namespace {

// p_contact, p_phase, p_height, p_force, f_hat, sigma_min, tau_d, p_hat_WB, v_hat_WB
constexpr int kOutF64 = 4 * 5 + 12 + 18 + 3 + 3;
constexpr int kOutI32 = 4 + 2;       // mode, status, transitions
constexpr int kOutBool = 4 * 6 + 1;  // s_hat, hold, balance, extend, regularized, valid, resynced
constexpr int kInF64 = 12 * 3 + 4 + 3 + 3 + 3 + 4 + 3;

}  // namespace

FmuEstimator::FmuEstimator(const std::string& fmu_path, const estimator::EstimatorParams& params,
                           double gravity, const std::string& urdf, LogHandler log)
    : FmuEstimator(std::make_shared<const Fmu>(fmu_path), params, gravity, urdf, std::move(log)) {}

FmuEstimator::FmuEstimator(std::shared_ptr<const Fmu> fmu, const estimator::EstimatorParams& params,
                           double gravity, const std::string& urdf, LogHandler log,
                           const std::string& instance_name)
    : fmu_(std::move(fmu)) {
  if (params.nu != 18) {
    throw FmuError("FmuEstimator: EstimatorParams.nu = " + std::to_string(params.nu) +
                   ", the FMU's model has nu = 18");
  }
  instance_ = std::make_unique<FmuInstance>(fmu_, instance_name, std::move(log));
  clock_.dt = params.observer.dt;
  resolve_vrs();
  set_parameters(params, gravity, urdf);
  out_.tau_d = Eigen::VectorXd::Zero(18);
  out_bool_values_ = std::make_unique<bool[]>(kOutBool);
}

FmuEstimator::~FmuEstimator() = default;

void FmuEstimator::set_rotor_model(model::RotorModel rotors) {
  if (clock_.initialized)
    throw FmuError("FmuEstimator: the rotor model is set before the first sample");
  FmuInstance& in = *instance_;
  const std::uint32_t vr = in.vr("rotor_model");
  const auto v = static_cast<std::int32_t>(rotors);
  in.check(in.set_int32(&vr, 1, &v, 1), "setting parameter rotor_model");
}

void FmuEstimator::use_robot(const std::string& urdf_file, const model::LegMapConfig& legs) {
  if (clock_.initialized) throw FmuError("FmuEstimator: the robot is set before the first sample");
  if (!urdf_file.empty()) {
    const std::string name = "footfall_robot.urdf";
    fmu_->copy_into_resources(urdf_file, name);
    set_parameter({Var::kUrdf, 0.0, name});
  }
  set_parameter({Var::kLegs, 0.0, detail::leg_map_parameter_text("FMU '" + fmu_->path() + "'", legs)});
  set_parameter({Var::kDefaultFootRadius, legs.default_foot_radius, {}});
  set_parameter({Var::kBalanceInertia, legs.balance_inertia ? 1.0 : 0.0, {}});
}

void FmuEstimator::add_vrs(std::vector<std::uint32_t>& vrs, const char* name, int n,
                           int cols) const {
  const ModelDescription& md = fmu_->description();
  if (md.fmi_version == 3) {
    const ModelVariable& v = md.variable(name);
    if (static_cast<int>(v.elements()) != n) {
      throw FmuError("FMU '" + fmu_->path() + "': variable '" + std::string(name) + "' has " +
                     std::to_string(v.elements()) + " elements, expected " + std::to_string(n));
    }
    vrs.push_back(v.vr);
    return;
  }
  if (n == 1) {
    vrs.push_back(md.variable(name).vr);
    return;
  }
  for (int i = 0; i < n; ++i) {
    const std::string elem = cols == 0 ? std::string(name) + "[" + std::to_string(i) + "]"
                                       : std::string(name) + "[" + std::to_string(i / cols) + "," +
                                             std::to_string(i % cols) + "]";
    vrs.push_back(md.variable(elem).vr);
  }
}

void FmuEstimator::resolve_vrs() {
  // Inputs, in the order send_inputs() fills them.
  add_vrs(in_f64_, "q_joint", 12);
  add_vrs(in_f64_, "qd_joint", 12);
  add_vrs(in_f64_, "tau_joint", 12);
  add_vrs(in_f64_, "quat_WB", 4);
  add_vrs(in_f64_, "w_B", 3);
  add_vrs(in_f64_, "p_WB", 3);
  add_vrs(in_f64_, "v_WB", 3);
  add_vrs(in_f64_, "phi", 4);
  add_vrs(in_f64_, "f_B", 3);
  add_vrs(in_bool_, "s_phi", 4);
  // Outputs, in the order read_outputs() reads them. Inputs and outputs are listed in the
  // variable table's order (value references ascending), so footfall's FMU copies each call's
  // values in one block.
  add_vrs(out_f64_, "p_contact", 4);
  add_vrs(out_f64_, "p_phase", 4);
  add_vrs(out_f64_, "p_height", 4);
  add_vrs(out_f64_, "p_force", 4);
  add_vrs(out_f64_, "f_hat_W", 12, 3);
  add_vrs(out_f64_, "sigma_min_J", 4);
  add_vrs(out_f64_, "tau_d", 18);
  add_vrs(out_f64_, "p_hat_WB", 3);
  add_vrs(out_f64_, "v_hat_WB", 3);
  add_vrs(out_i32_, "mode", 4);
  add_vrs(out_i32_, "estimator_status", 1);
  add_vrs(out_i32_, "fsm_transitions", 1);
  add_vrs(out_bool_, "s_hat", 4);
  add_vrs(out_bool_, "hold_foot", 4);
  add_vrs(out_bool_, "balance_available", 4);
  add_vrs(out_bool_, "extend_to_ground", 4);
  add_vrs(out_bool_, "force_regularized", 4);
  add_vrs(out_bool_, "force_valid", 4);
  add_vrs(out_bool_, "resynced", 1);
  in_f64_values_.resize(kInF64);
  out_f64_values_.resize(kOutF64);
  out_i32_values_.resize(kOutI32);
}

void FmuEstimator::set_parameters(const estimator::EstimatorParams& p, double gravity,
                                  const std::string& urdf) {
  for (const ParameterValue& pv : parameter_values(p, gravity, urdf)) set_parameter(pv);
  gravity_ = gravity;
}

void FmuEstimator::use_trunk_filter(const estimator::StateEstimatorParams& params,
                                    const Eigen::Vector3d& p_WB0) {
  if (clock_.initialized)
    throw FmuError("FmuEstimator: the trunk-state filter is chosen before the first sample");
  estimator::validate(params);
  KalmanSetup k{params, p_WB0};
  for (const ParameterValue& pv : parameter_values(estimator::EstimatorParams{}, gravity_, "",
                                                   model::RotorModel::kArmature, &k))
    if (static_cast<int>(pv.id) >= static_cast<int>(Var::kTrunkStateSource) &&
        static_cast<int>(pv.id) <= static_cast<int>(Var::kKalmanInitialFootStd))
      set_parameter(pv);
}

void FmuEstimator::set_parameter(const ParameterValue& pv) {
  FmuInstance& in = *instance_;
  {
    const VariableDef& v = var(pv.id);
    const std::uint32_t vr = in.vr(v.name);
    const std::string what = "setting parameter " + std::string(v.name);
    switch (v.type) {
      case VarType::kFloat64:
        in.check(in.set_float64(&vr, 1, &pv.number, 1), what);
        break;
      case VarType::kInt32: {
        const auto x = static_cast<std::int32_t>(pv.number);
        in.check(in.set_int32(&vr, 1, &x, 1), what);
        break;
      }
      case VarType::kBoolean: {
        const bool x = pv.number != 0.0;
        in.check(in.set_bool(&vr, 1, &x, 1), what);
        break;
      }
      case VarType::kString: {
        const char* x = pv.text.c_str();
        in.check(in.set_string(&vr, 1, &x, 1), what);
        break;
      }
    }
  }
}

void FmuEstimator::send_inputs(const SensorSample& sample) {
  // Every Float64 input of the sample goes into the buffer and is checked on the way, in one
  // branch-free pass: the bits u of |x| + 2^52 reach the sign bit exactly for inf and NaN (an
  // OR reduction). A non-finite sample is sent as all zeros (the FMU's estimator refuses the
  // zero quaternion).
  double* d = in_f64_values_.data();
  std::uint64_t acc = 0;
  const auto put = [&]<int N>(const double* src) {  // fixed size: inlined, no memmove call
    for (int i = 0; i < N; ++i) {
      std::uint64_t u;
      std::memcpy(&u, src + i, sizeof u);
      acc |= (u & 0x7fffffffffffffffull) + (1ull << 52);
      d[i] = src[i];
    }
    d += N;
  };
  put.operator()<12>(sample.q_joint.data());
  put.operator()<12>(sample.qd_joint.data());
  put.operator()<12>(sample.tau_joint.data());
  put.operator()<4>(sample.quat_WB.data());
  put.operator()<3>(sample.w_B.data());
  put.operator()<3>(sample.p_WB.data());
  put.operator()<3>(sample.v_WB.data());
  put.operator()<4>(sample.phi.data());
  put.operator()<3>(sample.f_B.data());
  if ((acc >> 63) != 0) std::fill(in_f64_values_.begin(), in_f64_values_.end(), 0.0);
  for (int i = 0; i < 4; ++i) in_bool_values_[i] = sample.s_phi[i];
  FmuInstance& in = *instance_;
  in.check(in.set_float64(in_f64_.data(), in_f64_.size(), in_f64_values_.data(), kInF64),
           "setting the Float64 inputs");
  in.check(in.set_bool(in_bool_.data(), in_bool_.size(), in_bool_values_.data(), 4),
           "setting s_phi");
}

void FmuEstimator::read_outputs() {
  FmuInstance& in = *instance_;
  in.check(in.get_float64(out_f64_.data(), out_f64_.size(), out_f64_values_.data(), kOutF64),
           "getting the Float64 outputs");
  in.check(in.get_int32(out_i32_.data(), out_i32_.size(), out_i32_values_.data(), kOutI32),
           "getting the Int32 outputs");
  in.check(in.get_bool(out_bool_.data(), out_bool_.size(), out_bool_values_.get(), kOutBool),
           "getting the Boolean outputs");
  const double* f = out_f64_values_.data();
  for (int i = 0; i < 4; ++i) {
    auto& leg = out_.legs[i];
    leg.p_contact = f[i];
    leg.p_phase = f[4 + i];
    leg.p_height = f[8 + i];
    leg.p_force = f[12 + i];
    leg.f_hat_W = Eigen::Vector3d(f[16 + 3 * i], f[17 + 3 * i], f[18 + 3 * i]);
    leg.sigma_min_J_m = f[28 + i];
    leg.mode = static_cast<estimator::LegMode>(out_i32_values_[i]);
    const bool* b = out_bool_values_.get();
    leg.s_hat = b[i];
    leg.hold_foot = b[4 + i];
    leg.balance_available = b[8 + i];
    leg.extend_to_ground = b[12 + i];
    leg.force_regularized = b[16 + i];
    leg.force_valid = b[20 + i];
  }
  out_.resynced = out_bool_values_[24];
  for (int k = 0; k < 18; ++k) out_.tau_d(k) = f[32 + k];
  trunk_.p_WB = Eigen::Vector3d(f[50], f[51], f[52]);
  trunk_.v_WB = Eigen::Vector3d(f[53], f[54], f[55]);
  out_.status = static_cast<estimator::UpdateStatus>(out_i32_values_[4]);
  out_.transitions = out_i32_values_[5];
}

// The standard's order per sample k (FMI co-simulation): set the inputs at t_k, read the
// outputs at t_k (the estimate of sample k: direct feedthrough), and commit with
// doStep(t_k, dt) -- which this importer issues at the start of the next update(), so the
// caller gets the estimate of sample k at tick k with no delay.
const estimator::EstimatorOutput& FmuEstimator::update(double t_s, const SensorSample& sample) {
  clock_.advance(*instance_, t_s, "FmuEstimator", [&] {
    send_inputs(sample);
    return true;
  });
  read_outputs();
  if (out_.status == estimator::UpdateStatus::kOk) {
    ++out_.accepted;
    if (out_.resynced) ++out_.resyncs;
    out_.time_s = clock_.time();
  } else {
    ++out_.rejected;
  }
  return out_;
}

FmuEstimator::Snapshot FmuEstimator::save() {
  Snapshot s;
  s.fmu_state = instance_->saved_state();
  s.t0 = clock_.t0;
  s.steps = clock_.steps;
  s.initialized = clock_.initialized;
  s.out = out_;
  s.trunk = trunk_;
  return s;
}

void FmuEstimator::restore(const Snapshot& s) {
  instance_->restore_saved_state(s.fmu_state);
  clock_.t0 = s.t0;
  clock_.steps = s.steps;
  clock_.initialized = s.initialized;
  out_ = s.out;
  trunk_ = s.trunk;
}

namespace {
struct FmuEstimatorState final : SensorEstimator::State {
  explicit FmuEstimatorState(FmuEstimator::Snapshot s) : snapshot(std::move(s)) {}
  FmuEstimator::Snapshot snapshot;
};
}  // namespace

std::shared_ptr<const SensorEstimator::State> FmuEstimator::save_state() {
  return std::make_shared<FmuEstimatorState>(save());
}

void FmuEstimator::restore_state(const State& state) {
  const auto* s = dynamic_cast<const FmuEstimatorState*>(&state);
  if (s == nullptr)
    throw std::invalid_argument("FMU '" + fmu_->path() +
                                "': the state to restore is not an estimator FMU's");
  restore(s->snapshot);
}

}  // namespace footfall::fmu
