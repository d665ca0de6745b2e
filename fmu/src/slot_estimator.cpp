#include "footfall/fmu/slot_estimator.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>

namespace footfall::fmu {
namespace {

namespace fe = footfall::estimator;

// clang-format off
constexpr std::array<SlotPort, 10> kInputs = {{
  {"q_joint", SlotType::kFloat64, 12, 0, false, false, "joint angles [rad]"},
  {"qd_joint", SlotType::kFloat64, 12, 0, false, false, "joint rates [rad/s]"},
  {"tau_joint", SlotType::kFloat64, 12, 0, false, false, "joint torques over (t - h, t] [N m]"},
  {"quat_WB", SlotType::kFloat64, 4, 0, false, false, "trunk attitude R_WB (w, x, y, z)"},
  {"w_B", SlotType::kFloat64, 3, 0, false, false, "trunk angular rate, trunk axes [rad/s]"},
  {"p_WB", SlotType::kFloat64, 3, 0, false, false, "trunk position, World [m]"},
  {"v_WB", SlotType::kFloat64, 3, 0, false, false, "trunk velocity, World [m/s]"},
  {"f_B", SlotType::kFloat64, 3, 0, false, false, "accelerometer, trunk axes [m/s^2]"},
  {"phi", SlotType::kFloat64, 4, 0, false, false, "scheduled subphase per leg"},
  {"s_phi", SlotType::kBoolean, 4, 0, false, false, "scheduled contact per leg"},
}};
constexpr std::array<SlotPort, static_cast<int>(SlotOutput::kCount)> kOutputs = {{
  {"s_hat", SlotType::kBoolean, 4, 0, true, true, "contact estimate per leg"},
  {"p_contact", SlotType::kFloat64, 4, 0, false, false, "contact probability per leg"},
  {"p_phase", SlotType::kFloat64, 4, 0, false, false, "phase-model probability per leg"},
  {"p_height", SlotType::kFloat64, 4, 0, false, false, "height-model probability per leg"},
  {"p_force", SlotType::kFloat64, 4, 0, false, false, "force-model probability per leg"},
  {"f_hat_W", SlotType::kFloat64, 4, 3, false, false, "foot force per leg, World [N]"},
  {"mode", SlotType::kInt32, 4, 0, false, false, "event-FSM mode per leg"},
  {"force_valid", SlotType::kBoolean, 4, 0, false, false, "force usable per leg"},
  {"estimator_status", SlotType::kInt32, 1, 0, false, false, "status of the sample"},
}};
// clang-format on

const SlotSpec kSpec{"estimator", kInputs, kOutputs, "FR, FL, RR, RL"};

}  // namespace

std::span<const SlotPort> slot_inputs() { return kInputs; }
std::span<const SlotPort> slot_outputs() { return kOutputs; }
const SlotSpec& estimator_slot() { return kSpec; }

SlotConnection connect_slot(const ModelDescription& md,
                            const std::vector<SlotParameter>& parameters) {
  return connect_slot(md, kSpec, parameters);
}

// ------------------------------------------------------------------------------- SlotEstimator

SlotEstimator::SlotEstimator(const std::string& fmu_path, double step_size_s,
                             const std::vector<SlotParameter>& parameters, LogHandler log,
                             const SlotPortMap& ports)
    : SlotEstimator(std::make_shared<const Fmu>(fmu_path), step_size_s, parameters,
                    std::move(log), "estimator", ports) {}

SlotEstimator::SlotEstimator(std::shared_ptr<const Fmu> fmu, double step_size_s,
                             const std::vector<SlotParameter>& parameters, LogHandler log,
                             const std::string& instance_name, const SlotPortMap& ports) {
  if (!(step_size_s > 0.0) || !std::isfinite(step_size_s))
    throw FmuError("SlotEstimator: the step size must be > 0 s, got " +
                   std::to_string(step_size_s));
  clock_.dt = step_size_s;
  slot_ = std::make_unique<SlotInstance>(std::move(fmu), kSpec, parameters, std::move(log),
                                         instance_name, ports);
  const auto has = [&](SlotOutput o) { return slot_->present(static_cast<std::size_t>(o)); };
  available_.p_contact = has(SlotOutput::kPContact);
  available_.p_phase = has(SlotOutput::kPPhase);
  available_.p_height = has(SlotOutput::kPHeight);
  available_.p_force = has(SlotOutput::kPForce);
  available_.f_hat_W = has(SlotOutput::kFHatW);
  available_.mode = has(SlotOutput::kMode);
  available_.force_valid = has(SlotOutput::kForceValid);
  available_.status = has(SlotOutput::kStatus);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  out_.tau_d = Eigen::VectorXd::Constant(18, nan);  // the slot reads no disturbance estimate
  for (fe::LegEstimate& leg : out_.legs) {
    leg.p_contact = leg.p_phase = leg.p_height = leg.p_force = nan;
    leg.sigma_min_J_m = nan;
    leg.f_hat_W.setConstant(nan);
    leg.mode = fe::LegMode::kStance;
    leg.force_valid = false;
  }
}

SlotEstimator::~SlotEstimator() = default;

void SlotEstimator::use_trunk_filter(const estimator::StateEstimatorParams& /*params*/,
                                     const Eigen::Vector3d& /*p_WB0*/) {
  throw std::logic_error(
      "SlotEstimator: an FMU in the estimator slot has no trunk-state filter switch (the loop's "
      "trunk state is its p_WB, v_WB input)");
}

bool SlotEstimator::send_inputs(const SensorSample& s) {
  trunk_.p_WB = s.p_WB;
  trunk_.v_WB = s.v_WB;
  double* d = slot_->f64_sample().data();
  const auto put = [&d](const auto& v) {
    for (Eigen::Index i = 0; i < v.size(); ++i) *d++ = v[i];
  };
  put(s.q_joint);
  put(s.qd_joint);
  put(s.tau_joint);
  put(s.quat_WB);
  put(s.w_B);
  put(s.p_WB);
  put(s.v_WB);
  put(s.f_B);
  for (const double x : s.phi) *d++ = x;
  std::vector<char>& b = slot_->bool_sample();
  for (std::size_t leg = 0; leg < s.s_phi.size(); ++leg) b[leg] = s.s_phi[leg] ? 1 : 0;
  return slot_->send();
}

void SlotEstimator::read_outputs() {
  SlotInstance& in = *slot_;
  for (std::size_t o = 0; o < kOutputs.size(); ++o) {
    if (!in.present(o)) continue;
    in.read(o);
    const auto flag = [&](std::size_t i) { return in.flag(i, o); };
    for (std::size_t leg = 0; leg < fe::kNumLegs && kOutputs[o].rows == 4; ++leg) {
      fe::LegEstimate& le = out_.legs[leg];
      switch (static_cast<SlotOutput>(o)) {
        case SlotOutput::kSHat:
          le.s_hat = flag(leg);
          break;
        case SlotOutput::kPContact:
          le.p_contact = in.f64(leg);
          break;
        case SlotOutput::kPPhase:
          le.p_phase = in.f64(leg);
          break;
        case SlotOutput::kPHeight:
          le.p_height = in.f64(leg);
          break;
        case SlotOutput::kPForce:
          le.p_force = in.f64(leg);
          break;
        case SlotOutput::kFHatW:
          le.f_hat_W = Eigen::Vector3d(in.f64(3 * leg), in.f64(3 * leg + 1), in.f64(3 * leg + 2));
          break;
        case SlotOutput::kMode:
          le.mode = static_cast<fe::LegMode>(in.i32(leg));
          break;
        case SlotOutput::kForceValid:
          le.force_valid = flag(leg);
          break;
        case SlotOutput::kStatus:
        case SlotOutput::kCount:
          break;
      }
    }
    if (static_cast<SlotOutput>(o) == SlotOutput::kStatus)
      out_.status = static_cast<fe::UpdateStatus>(in.i32(0));
  }
}

const estimator::EstimatorOutput& SlotEstimator::update(double t_s, const SensorSample& sample) {
  const bool sent =
      clock_.advance(slot_->instance(), t_s, "SlotEstimator", [&] { return send_inputs(sample); });
  out_.status = fe::UpdateStatus::kOk;
  read_outputs();
  if (!sent) out_.status = fe::UpdateStatus::kRejectedNonFinite;
  if (out_.status == fe::UpdateStatus::kOk) {
    ++out_.accepted;
    out_.time_s = clock_.time();
  } else {
    ++out_.rejected;
  }
  return out_;
}

namespace {
struct SlotEstimatorState final : SensorEstimator::State {
  std::vector<std::uint8_t> fmu_state;
  SampleClock clock;
  estimator::EstimatorOutput out;
  TrunkState trunk;
};
}  // namespace

std::shared_ptr<const SensorEstimator::State> SlotEstimator::save_state() {
  auto s = std::make_shared<SlotEstimatorState>();
  s->fmu_state = slot_->saved_state("the estimator slot");
  s->clock = clock_;
  s->out = out_;
  s->trunk = trunk_;
  return s;
}

void SlotEstimator::restore_state(const State& state) {
  const auto* s = dynamic_cast<const SlotEstimatorState*>(&state);
  if (s == nullptr)
    throw std::invalid_argument("FMU '" + slot_->fmu().path() +
                                "': the state to restore is not an estimator slot's");
  slot_->restore_saved_state(s->fmu_state);
  clock_ = s->clock;
  out_ = s->out;
  trunk_ = s->trunk;
}

}  // namespace footfall::fmu
