#include "loop_probe.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "attitude.hpp"
#include "text_format.hpp"

namespace footfall::scenarios::detail {

namespace fm = footfall::model;
namespace fe = footfall::estimator;
namespace fc = footfall::control;

namespace {

// The trace sample's per-leg fields.
void fill_leg(const fm::FootContact& contact, const Eigen::Vector3d& p_WF_true,
              const fc::LegPhase& gait, double p_z, const fe::LegEstimate& le,
              const fe::ObserverBank& bank, int leg, fc::LegAction action, double threshold,
              LegSample& ls) {
  ls.s = contact.normal_force > threshold;
  ls.f_true_W = contact.f_W;
  ls.p_z_true = p_WF_true.z();
  ls.s_phi = gait.s_phi;
  ls.subphase = gait.subphase;
  ls.p_z = p_z;
  ls.p_phase = le.p_phase;
  ls.p_height = le.p_height;
  ls.p_force = le.p_force;
  ls.p_contact = le.p_contact;
  ls.s_hat = le.s_hat;
  ls.mode = le.mode;
  ls.f_hat_W = le.f_hat_W;
  for (int o = 0; o < fe::kNumObserverKinds; ++o)
    ls.f_obs_W[o] = bank.foot_force(static_cast<fe::ObserverKind>(o), leg).f_W;
  ls.action = action;
  ls.force_valid = le.force_valid;
}

}  // namespace

LoopProbe::LoopProbe(const SimulationConfig& cfg, const fm::RobotDescription& robot,
                     const fm::Terrain& terrain, double z0, bool fmu_controller, long long n,
                     SimulationResult& res)
    : Unit("probe", cfg.dt, /*probe=*/true),
      cfg_(cfg),
      robot_(robot),
      terrain_(terrain),
      z0_(z0),
      fmu_controller_(fmu_controller),
      n_(n),
      settle_samples_(static_cast<int>(
          std::ceil(5.0 / (fe::cutoff_hz_to_lambda(cfg.estimator.observer.cutoff_hz) * cfg.dt)))),
      res_(res),
      leg_joints_(fm::kNumJoints) {
  last_contact_.fill(0);
  prev_s_phi_.fill(true);  // the robot starts standing
  add_input("truth", &truth_, {"PlantSample"}, true);
  add_input("measured", &measured_, {"MeasuredSample"}, true);
  add_input("held", &held_, {"MeasuredSample"}, true);
  add_input("faulted", &faulted_, {"bool", 1}, true);
  add_input("gait", &gait_, {"GaitState"}, true);
  add_input("estimate", &estimate_, {"EstimatorOutput"}, true);
  add_input("sensed", &sensed_, {"SensorSample"}, true);
  add_input("terms", &terms_, {"DynamicsTerms*"}, true);
  add_input("bank", &bank_, {"ObserverBank"}, true);
  add_input("controller", &controller_, {"ControllerOutput"}, true);
  add_input("fmu_tau", &fmu_tau_, {"VectorXd", fm::kNumJoints, "N m"}, true);
  add_input("clipped", &clipped_, {"int", 1}, true);
}

TickResult LoopProbe::output(long long k) {
  const double t = static_cast<double>(k) * cfg_.dt;
  const fm::PlantSample& ps = *truth_;
  const fe::EstimatorOutput& est = *estimate_;
  if (est.status != fe::UpdateStatus::kOk) ++res_.estimator_rejected;
  if (est.status == fe::UpdateStatus::kOk && est.resynced) ++res_.estimator_resyncs;
  const Eigen::Vector3d p_WB = ps.truth.p_WB;
  const double ground = terrain_.height(p_WB.x(), p_WB.y());
  Sample sample;
  sample.t = t;
  sample.p_WB = p_WB;
  sample.rpy = roll_pitch_yaw(ps.truth.quat_WB);
  sample.v_WB = ps.truth.v_WB;
  sample.p_WB_est = measured_->p_WB;
  sample.v_WB_est = measured_->v_WB;
  sample.ground_z = ground;
  sample.sensor_fault = *faulted_;
  sample.estimator_status = est.status;
  const fe::DynamicsTerms& terms = **terms_;
  for (int leg = 0; leg < kNumLegs; ++leg)
    fill_leg(ps.contacts[leg], ps.p_WF[leg], gait_->legs[leg], terms.p_WF[leg].z(), est.legs[leg],
             *bank_, leg, controller_->action[leg], cfg_.contact_force_threshold, sample.legs[leg]);
  record(k, t, sample);
  accumulate(t, sample, p_WB, ground);
  leg_joints_ = ps.truth.q;  // = joint_angles(q)'s legs (Plant::true_sample)
  count_limit_hits(robot_, leg_joints_, t, limit_hits_);
  const double fall_rad = cfg_.fall_angle_deg * std::numbers::pi / 180;
  const double height = p_WB.z() - ground;
  const double deg = 180 / std::numbers::pi;
  if (height < cfg_.fall_height) {
    res_.locomotion.fall_reason = fmt("the trunk is %.4f m above the ground, below the fall height %.4f m",
                                      height, cfg_.fall_height);
  } else if (std::abs(sample.rpy.x()) > fall_rad || std::abs(sample.rpy.y()) > fall_rad) {
    res_.locomotion.fall_reason =
        fmt("roll %.1f deg, pitch %.1f deg: beyond the fall angle %.3g deg", deg * sample.rpy.x(),
            deg * sample.rpy.y(), cfg_.fall_angle_deg);
  }
  if (!res_.locomotion.fall_reason.empty()) {
    res_.locomotion.fell = true;
    return TickResult::kStop;
  }
  // The controller FMU's clipped joints count for the torques the plant gets (not after the
  // last sample).
  if (fmu_controller_ && k < n_ && t >= cfg_.settle)
    res_.locomotion.max_clipped_joints = std::max(res_.locomotion.max_clipped_joints, *clipped_);
  return TickResult::kContinue;
}

void LoopProbe::record(long long k, double t, const Sample& sample) {
  const bool after_settle = t >= cfg_.settle;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const LegSample& ls = sample.legs[leg];
    const double normal_force = truth_->contacts[leg].normal_force;
    if (after_settle) {
      s_true_[leg].push_back(ls.s);
      s_hat_seq_[leg].push_back(ls.s_hat);
      s_phi_seq_[leg].push_back(ls.s_phi);
      swing_mask_[leg].push_back(!ls.s_phi && !ls.s);
      settled_mask_[leg].push_back(!ls.s_phi && !ls.s && k - last_contact_[leg] >= settle_samples_);
      stance_mask_[leg].push_back(ls.s_phi && ls.s);
      f_true_[leg].push_back(ls.f_true_W);
      for (int o = 0; o < fe::kNumObserverKinds; ++o) f_obs_[leg][o].push_back(ls.f_obs_W[o]);
      res_.locomotion.peak_normal_force = std::max(res_.locomotion.peak_normal_force, normal_force);
      if (prev_s_phi_[leg] && !ls.s_phi) {
        ++res_.locomotion.scheduled_liftoffs;
        res_.locomotion.max_liftoff_force =
            std::max(res_.locomotion.max_liftoff_force, normal_force);
      }
    }
    prev_s_phi_[leg] = ls.s_phi;
    if (ls.s) last_contact_[leg] = k;
  }
  if (cfg_.record_trace) res_.trace.push_back(sample);
  if (cfg_.record_trace && fmu_controller_)
    res_.controller_trace.push_back({held_->q, held_->qd, *fmu_tau_});
  if (cfg_.record_estimator_inputs) {
    res_.estimator_inputs.push_back(*sensed_);
    std::array<bool, kNumLegs> s_now{};
    for (int leg = 0; leg < kNumLegs; ++leg) s_now[leg] = sample.legs[leg].s;
    res_.true_contact.push_back(s_now);
  }
}

void LoopProbe::accumulate(double t, const Sample& sample, const Eigen::Vector3d& p_WB,
                           double ground) {
  LocomotionMetrics& loc = res_.locomotion;
  loc.t_end = t;
  loc.collisions = controller_->collisions;
  if (t < cfg_.settle) return;
  if (t_settle_ < 0) {
    t_settle_ = t;
    x_settle_ = p_WB.x();
  }
  loc.max_height_dev = std::max(loc.max_height_dev, std::abs(p_WB.z() - ground - z0_));
  loc.max_roll_deg = std::max(loc.max_roll_deg, std::abs(sample.rpy.x()) * 180 / std::numbers::pi);
  loc.max_pitch_deg =
      std::max(loc.max_pitch_deg, std::abs(sample.rpy.y()) * 180 / std::numbers::pi);
  if (t > t_settle_) loc.mean_vx = (p_WB.x() - x_settle_) / (t - t_settle_);
  loc.qp_fallbacks += controller_->qp_fallback ? 1 : 0;
  loc.max_clipped_joints = std::max(loc.max_clipped_joints, controller_->clipped_joints);
  const Eigen::Vector3d e_p = measured_->p_WB - p_WB, e_v = measured_->v_WB - sample.v_WB;
  if (e_p.allFinite() && e_v.allFinite()) {
    se_p2_ += e_p.cwiseAbs2();
    se_v2_ += e_v.cwiseAbs2();
    res_.trunk_state.position_max_norm = std::max(res_.trunk_state.position_max_norm, e_p.norm());
    ++res_.trunk_state.samples;
  }
}

void LoopProbe::finish() {
  SimulationResult& res = res_;
  std::vector<DetectionMetrics> parts;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    DetectionOptions opt = cfg_.detection;
    opt.dt = cfg_.dt;
    res.detection_per_leg[leg] =
        detection_metrics(s_true_[leg], s_hat_seq_[leg], s_phi_seq_[leg], opt);
    parts.push_back(res.detection_per_leg[leg]);
  }
  res.detection = combine(parts);
  // One bounce definition (metrics.hpp): a true lift-off within bounce_gap_s of a true touchdown.
  res.locomotion.touchdown_bounces = res.detection.bounces;
  for (int o = 0; o < fe::kNumObserverKinds; ++o) {  // the legs pooled
    const auto pooled = [&](const std::array<std::vector<bool>, kNumLegs>& mask) {
      std::vector<ForceErrorSeries> series;
      series.reserve(kNumLegs);
      for (int leg = 0; leg < kNumLegs; ++leg)
        series.push_back({f_obs_[leg][o], f_true_[leg], mask[leg]});
      return pooled_rms_force_error(series);
    };
    res.force.swing[o] = pooled(swing_mask_);
    res.force.swing_settled[o] = pooled(settled_mask_);
    res.force.stance[o] = pooled(stance_mask_);
  }
  TrunkStateErrors& ts = res.trunk_state;
  const double m = ts.samples > 0 ? ts.samples : std::numeric_limits<double>::quiet_NaN();
  ts.position_rms = (se_p2_ / m).cwiseSqrt();
  ts.velocity_rms = (se_v2_ / m).cwiseSqrt();
  ts.position_rms_norm = std::sqrt(se_p2_.sum() / m);
  ts.velocity_rms_norm = std::sqrt(se_v2_.sum() / m);
}

// The sequences, the running metrics and the result so far (the trace recorded up to k): a
// copy, O(k), as the run's record is.
std::unique_ptr<UnitState> LoopProbe::save() {
  return copy_of(s_true_, s_hat_seq_, s_phi_seq_, swing_mask_, settled_mask_, stance_mask_,
                 last_contact_, prev_s_phi_, f_obs_, f_true_, x_settle_, t_settle_, se_p2_, se_v2_,
                 limit_hits_, leg_joints_, res_);
}

void LoopProbe::restore(const UnitState& state) {
  copy_back(state, s_true_, s_hat_seq_, s_phi_seq_, swing_mask_, settled_mask_, stance_mask_,
            last_contact_, prev_s_phi_, f_obs_, f_true_, x_settle_, t_settle_, se_p2_, se_v2_,
            limit_hits_, leg_joints_, res_);
}

}  // namespace footfall::scenarios::detail
