#include "estimator_model.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "footfall/fmu/trunk_state_filter.hpp"
#include "robot_files.hpp"

namespace footfall::fmu {

model::RotorModel rotor_model_from(const EstimatorValues& v) {
  const int m = v.i32[slot(Var::kRotorModel)];
  if (m < 0 || m > 2) {
    throw std::invalid_argument("parameter rotor_model = " + std::to_string(m) +
                                " must be 0 (exact), 1 (armature) or 2 (lumped)");
  }
  return static_cast<model::RotorModel>(m);
}

namespace {

// A parameter variable's value as a double (Float64, Int32 or Boolean storage).
double parameter_value(const EstimatorValues& v, Var id) {
  switch (var(id).type) {
    case VarType::kInt32: return static_cast<double>(v.i32[slot(id)]);
    case VarType::kBoolean: return v.b[slot(id)] ? 1.0 : 0.0;
    default: return v.f64[slot(id)];
  }
}

}  // namespace

// Every row of the estimator's parameter table from its variable; validate() then names the
// variable of a bad value (the row's name is the variable's).
estimator::EstimatorParams params_from(const EstimatorValues& v) {
  estimator::EstimatorParams p;
  p.nu = 18;
  const auto rows = estimator::estimator_parameters();
  for (std::size_t i = 0; i < rows.size(); ++i)
    rows[i].set(p, parameter_value(v, kEstimatorParamVars[i]));
  rotor_model_from(v);  // validates
  return p;
}

std::optional<estimator::StateEstimatorParams> kalman_from(const EstimatorValues& v) {
  const auto& f64 = v.f64;
  const auto& i32 = v.i32;
  const int source = i32[slot(Var::kTrunkStateSource)];
  if (source != 0 && source != 1) {
    throw std::invalid_argument(
        "parameter trunk_state_source = " + std::to_string(source) +
        " must be 0 (the inputs p_WB, v_WB) or 1 (the internal Kalman filter)");
  }
  if (source == 0) return std::nullopt;
  const auto f = [&f64](Var id) { return f64[slot(id)]; };
  estimator::StateEstimatorParams se;
  se.dt = f(Var::kSamplePeriod);
  se.gravity = f(Var::kGravity);
  const auto rows = estimator::state_estimator_parameters();
  for (std::size_t i = 0; i < rows.size(); ++i) rows[i].set(se, parameter_value(v, kStateParamVars[i]));
  try {
    estimator::validate(se);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("Kalman filter parameters (trunk_state_source = 1): ") +
                                e.what());
  }
  return se;
}

namespace {

// Fills every field of `s` that the FMU has an input for (it has no extra joints).
void sample_from_inputs(const EstimatorValues& v, SensorSample& s) {
  const auto& f64 = v.f64;
  // Fixed-size copies (inlined; no memmove call per row on the per-tick path).
  const auto row = [&f64]<int N>(Var id, Eigen::Matrix<double, N, 1>& dst) {
    dst = Eigen::Map<const Eigen::Matrix<double, N, 1>>(f64.data() + slot(id));
  };
  row(Var::kQuatWB, s.quat_WB);
  row(Var::kWB, s.w_B);
  row(Var::kPWB, s.p_WB);
  row(Var::kVWB, s.v_WB);
  row(Var::kFB, s.f_B);
  row(Var::kQJoint, s.q_joint);
  row(Var::kQdJoint, s.qd_joint);
  row(Var::kTauJoint, s.tau_joint);
  for (int i = 0; i < 4; ++i) s.phi[i] = f64[slot(Var::kPhi) + i];
  for (int i = 0; i < 4; ++i) s.s_phi[i] = v.b[slot(Var::kSPhi) + i];
}

void publish(const estimator::EstimatorOutput& out, const TrunkState& trunk, EstimatorValues& v) {
  for (int i = 0; i < estimator::kNumLegs; ++i) {
    const auto& leg = out.legs[i];
    v.f64[slot(Var::kPContact) + i] = leg.p_contact;
    v.f64[slot(Var::kPPhase) + i] = leg.p_phase;
    v.f64[slot(Var::kPHeight) + i] = leg.p_height;
    v.f64[slot(Var::kPForce) + i] = leg.p_force;
    v.f64[slot(Var::kSigmaMinJ) + i] = leg.sigma_min_J_m;
    for (int a = 0; a < 3; ++a) v.f64[slot(Var::kFHatW) + 3 * i + a] = leg.f_hat_W(a);
    v.i32[slot(Var::kMode) + i] = static_cast<std::int32_t>(leg.mode);
    v.b[slot(Var::kSHat) + i] = leg.s_hat;
    v.b[slot(Var::kHoldFoot) + i] = leg.hold_foot;
    v.b[slot(Var::kBalanceAvailable) + i] = leg.balance_available;
    v.b[slot(Var::kExtendToGround) + i] = leg.extend_to_ground;
    v.b[slot(Var::kForceRegularized) + i] = leg.force_regularized;
    v.b[slot(Var::kForceValid) + i] = leg.force_valid;
  }
  v.b[slot(Var::kResynced)] = out.resynced;
  for (int a = 0; a < 3; ++a) {
    v.f64[slot(Var::kPHatWB) + a] = trunk.p_WB(a);
    v.f64[slot(Var::kVHatWB) + a] = trunk.v_WB(a);
  }
  if (out.tau_d.size() == 18) {
    std::copy_n(out.tau_d.data(), 18, v.f64.begin() + slot(Var::kTauD));
  }
  v.i32[slot(Var::kStatus)] = static_cast<std::int32_t>(out.status);
  v.i32[slot(Var::kTransitions)] = out.transitions;
}

}  // namespace

EstimatorModel::EstimatorModel(const std::string& resource_dir) : resource_dir_(resource_dir) {}
EstimatorModel::~EstimatorModel() = default;

std::unique_ptr<InProcessEstimator> EstimatorModel::build(const Values& v) {
  const std::string& urdf = v.s[slot(Var::kUrdf)];
  const double radius = v.f64[slot(Var::kDefaultFootRadius)];
  const model::LegMapConfig legs =
      leg_map_parameters(v.s[slot(Var::kLegs)], radius, v.b[slot(Var::kBalanceInertia)]);
  if (!robot_ || urdf_loaded_ != urdf || legs_loaded_ != legs) {
    robot_ = load_leg_robot(resource_dir_, urdf, legs);
    urdf_loaded_ = urdf;
    legs_loaded_ = legs;
  }
  const double gravity = v.f64[slot(Var::kGravity)];
  if (!(gravity >= 0.0 && gravity <= 100.0)) {
    throw std::invalid_argument("parameter gravity = " + fmt_double(gravity) +
                                " must be in [0, 100] m/s2");
  }
  const estimator::EstimatorParams params = params_from(v);
  const model::RotorModel rotors = rotor_model_from(v);
  auto pipeline =
      rotors == model::RotorModel::kLumped
          ? std::make_unique<InProcessEstimator>(
                model::approximate_rotors(*robot_, model::RotorModel::kLumped), params, gravity)
          : std::make_unique<InProcessEstimator>(*robot_, params, gravity, rotors);
  if (const auto se = kalman_from(v)) {
    pipeline->use_trunk_filter(
        *se, Eigen::Vector3d(v.f64[slot(Var::kKalmanP0X)], v.f64[slot(Var::kKalmanP0Y)],
                             v.f64[slot(Var::kKalmanP0Z)]));
  }
  return pipeline;
}

void EstimatorModel::configure(const Values& v) {
  pipeline_.reset();
  pipeline_ = build(v);
}

Status EstimatorModel::compute(double t, Values& v) {
  pipeline_->save_checkpoint(checkpoint_);
  sample_from_inputs(v, sample_);
  const auto& out = pipeline_->update(t, sample_);
  publish(out, pipeline_->trunk_state(), v);
  computed_t_ = t;
  computed_status_ = out.status == estimator::UpdateStatus::kOk ? Status::kOk : Status::kWarning;
  return computed_status_;
}

void EstimatorModel::uncompute() { pipeline_->rollback(checkpoint_); }

Status EstimatorModel::enter_step_mode(const SlaveBase& log, std::string_view fn,
                                       Status computed) const {
  if (computed == Status::kWarning) {
    log.log(Status::kWarning, LogCategory::kStatusWarning,
            std::string(fn) + ": the estimator refused the initial sample (" +
                std::string(estimator::update_status_name(pipeline_->output().status)) + ")");
  }
  return computed;
}

Status EstimatorModel::step(const SlaveBase& log, std::string_view fn, double /*t*/, double /*h*/,
                            Values& /*v*/) const {
  const auto& out = pipeline_->output();
  if (computed_status_ == Status::kWarning) {
    log.log(Status::kWarning, LogCategory::kStatusWarning,
            std::string(fn) +
                ": the estimator refused the sample at t = " + fmt_double(computed_t_) + " s (" +
                std::string(estimator::update_status_name(out.status)) +
                "; e.g. a quaternion of norm outside [0.5, 2]); the outputs keep their last "
                "values");
  } else {
    log_transitions(log, out.transitions);
  }
  return computed_status_;
}

void EstimatorModel::log_transitions(const SlaveBase& log, int count) const {
  if (count <= 0 || !log.log_enabled(LogCategory::kEvents) || !pipeline_) return;
  const auto& log_ring = pipeline_->estimator().transitions();
  const int n = std::min(count, log_ring.size());
  for (int k = log_ring.size() - n; k < log_ring.size(); ++k) {
    const auto& tr = log_ring[k];
    log.log(Status::kOk, LogCategory::kEvents,
            "t = " + fmt_double(tr.time_s) + " s: leg " + std::to_string(tr.leg) + " " +
                std::string(estimator::leg_mode_name(tr.from)) + " -> " +
                std::string(estimator::leg_mode_name(tr.to)));
  }
}

void EstimatorModel::save(std::vector<std::uint8_t>& blob) const {
  slave_detail::Writer w;
  w.put<std::uint8_t>(pipeline_ ? 1 : 0);
  if (pipeline_) {
    const std::vector<double> est = pipeline_->estimator().serialize();
    w.put<std::uint64_t>(est.size());
    w.put_bytes(est.data(), sizeof(double) * est.size());
    const std::vector<double> kf = pipeline_->serialize_trunk_filter();
    w.put<std::uint64_t>(kf.size());
    w.put_bytes(kf.data(), sizeof(double) * kf.size());
  }
  blob.insert(blob.end(), w.out.begin(), w.out.end());
}

EstimatorModel::Blob EstimatorModel::parse_blob(std::span<const std::uint8_t> blob) {
  slave_detail::Reader r{blob.data(), blob.size()};
  const std::size_t size = blob.size();
  Blob b;
  b.has_pipeline = r.get<std::uint8_t>() != 0;
  if (b.has_pipeline) {
    const auto n = r.get<std::uint64_t>();
    if (n > (size - r.pos) / sizeof(double)) throw std::invalid_argument("FMU state is truncated");
    b.est.resize(n);
    r.get_bytes(b.est.data(), sizeof(double) * n);
    const auto nk = r.get<std::uint64_t>();
    if (nk > (size - r.pos) / sizeof(double)) throw std::invalid_argument("FMU state is truncated");
    b.kalman.resize(nk);
    r.get_bytes(b.kalman.data(), sizeof(double) * nk);
  }
  if (r.pos != size) throw std::invalid_argument("FMU state has trailing bytes");
  return b;
}

// The estimator's part, against an estimator built for the saved parameters.
void EstimatorModel::check_state(const Values& v, std::span<const std::uint8_t> blob) const {
  const Blob b = parse_blob(blob);
  if (!b.has_pipeline) return;
  estimator::Estimator trial(params_from(v));
  trial.deserialize(b.est);
  const auto se = kalman_from(v);
  if (!se && !b.kalman.empty())
    throw std::invalid_argument("FMU state has a Kalman filter state but trunk_state_source = 0");
  if (se) {  // the filter's state, then the four leg trusts in [0, 1]
    if (b.kalman.size() < estimator::kNumLegs)
      throw std::invalid_argument("FMU state lacks the Kalman filter's state");
    const std::size_t n = b.kalman.size() - estimator::kNumLegs;
    estimator::StateEstimator kf(*se);
    kf.deserialize(std::span<const double>(b.kalman).first(n));
    for (std::size_t i = n; i < b.kalman.size(); ++i)
      if (!(b.kalman[i] >= 0.0 && b.kalman[i] <= 1.0))
        throw std::invalid_argument("FMU state has a leg trust outside [0, 1]");
  }
}

void EstimatorModel::restore(const Values& v, std::span<const std::uint8_t> blob) {
  const Blob b = parse_blob(blob);
  std::unique_ptr<InProcessEstimator> pipeline;
  if (b.has_pipeline) {  // built for the saved parameters; this model is unchanged on a throw
    pipeline = build(v);
    pipeline->estimator().deserialize(b.est);
    pipeline->deserialize_trunk_filter(b.kalman);
  }
  pipeline_ = std::move(pipeline);
}

}  // namespace footfall::fmu
