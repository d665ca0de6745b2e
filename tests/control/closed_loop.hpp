// Closed-loop harness for the control tests: plant (model/) -> true trunk state, joint q/qd and
// the estimator's dynamics terms -> LocomotionController -> torques. In event mode each leg's
// s_hat is the plant's true contact (normal force above a threshold) fed to the real
// estimator::EventFsm, so the controller's event logic is exercised without the estimator
// chain (the lead's scenarios/ master loop replaces this with sensors + estimator).
#pragma once

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "footfall/control/locomotion.hpp"
#include "footfall/estimator/event_fsm.hpp"
#include "footfall/model/plant.hpp"
#include "footfall/model/terrain.hpp"

namespace footfall::control::testing {

struct ClosedLoopConfig {
  ControllerParams controller;
  Command command;
  model::TerrainSpec terrain;
  double duration_s = 3.0;
  double dt_s = 1e-3;
  double settle_s = 1.0;        // metrics ignore the first settle_s
  double contact_threshold_n = 20.0;  // s_hat = normal force above this (event mode)
  estimator::FsmParams fsm;
  bool joint_friction = true;
  std::string trace_path;  // CSV per tick when set (debugging)
};

struct ClosedLoopResult {
  bool fell = false;
  double t_end_s = 0;
  double z_nominal = 0;          // trunk origin height at t = 0 [m]
  double max_height_dev = 0;     // max |z - z_ref| after settle [m]; z_ref = z_nominal + ground
  double max_roll_deg = 0, max_pitch_deg = 0;  // after settle
  double mean_vx = 0;            // over the metric window [m/s]
  double distance_x = 0;         // trunk travel [m]
  double peak_normal_force = 0;  // over all feet after settle [N]
  int touchdown_bounces = 0;     // contact lost again within 50 ms of a touchdown
  int qp_fallbacks = 0;
  int max_clipped = 0;
  int collisions = 0;            // event mode: collision reflexes started
  double peak_force_t_s = -1;    // time of peak_normal_force [s]
  // Controller timing after settle (plant contact = in_contact):
  double max_liftoff_force = 0;  // largest true normal force on a foot at the tick its
                                 // scheduled stance ends (s_phi 1 -> 0) [N]
  int scheduled_liftoffs = 0;
  int touchdowns_matched = 0;        // scheduled touchdowns with a true one within 0.1 s
  double mean_touchdown_offset_s = 0;     // mean (true - scheduled touchdown) [s]
  double max_abs_touchdown_offset_s = 0;  // [s]
  double wall_s = 0;
};

inline ClosedLoopResult run_closed_loop(const ClosedLoopConfig& cfg) {
  namespace fm = footfall::model;
  const auto wall0 = std::chrono::steady_clock::now();
  fm::ModelOptions options;
  options.joint_friction = cfg.joint_friction;
  auto terrain = fm::make_terrain(cfg.terrain);
  const fm::RobotModel model(fm::load_quadruped(fm::embedded_cheetah3_urdf()), options, terrain);

  Eigen::VectorXd joints(12);
  for (int leg = 0; leg < 4; ++leg) joints.segment<3>(3 * leg) = Eigen::Vector3d(0, -0.8, 1.6);
  Eigen::VectorXd q0 = model.make_q(Eigen::Quaterniond::Identity(), Eigen::Vector3d::Zero(), joints);
  double lowest = 1e9;
  for (int leg = 0; leg < 4; ++leg) {
    const Eigen::Vector3d p = model.foot_position(q0, leg);
    lowest = std::min(lowest, p.z() - 0.02 - terrain->height(p.x(), p.y()));
  }
  q0[6] -= lowest - 0.001;  // 1 mm above the ground
  const Eigen::VectorXd u0 = Eigen::VectorXd::Zero(model.nu());
  fm::Plant plant(model, q0, u0);
  fm::EstimatorTermsEvaluator terms_eval(model);
  estimator::DynamicsTerms terms;
  LocomotionController ctl(cfg.controller);
  estimator::FsmParams fsm_params = cfg.fsm;
  fsm_params.start_in_stance = true;
  estimator::EventFsm fsm(fsm_params);

  ClosedLoopResult res;
  res.z_nominal = q0[6];
  ControllerInput in;
  in.command = cfg.command;
  Eigen::VectorXd tau = Eigen::VectorXd::Zero(12);
  const int n = static_cast<int>(std::llround(cfg.duration_s / cfg.dt_s));
  std::array<bool, 4> prev_contact{true, true, true, true};
  std::array<bool, 4> prev_s_phi{true, true, true, true};
  std::array<std::vector<int>, 4> sched_td, true_td;  // tick indices after settle
  std::array<double, 4> t_touchdown{-1, -1, -1, -1};
  double x_start = 0;
  bool window_started = false;
  double t_window = 0;
  std::FILE* trace = cfg.trace_path.empty() ? nullptr : std::fopen(cfg.trace_path.c_str(), "w");
  if (trace) {
    std::fprintf(trace, "t,x,y,z,roll,pitch,yaw,vx,vy,vz,nbal,qp,refl,climb");
    for (int i = 0; i < 4; ++i)
      std::fprintf(trace, ",a%d,mode%d,fz%d,fn%d,pz%d,pdz%d,px%d,pdx%d,py%d,pdy%d", i, i, i, i, i, i,
                   i, i, i, i);
    std::fprintf(trace, "\n");
  }
  for (int k = 0; k <= n; ++k) {
    const double t = k * cfg.dt_s;
    terms_eval.compute(plant.q(), plant.u(), plant.joint_torques(), terms);
    in.t_s = t;
    in.trunk.R_WB = plant.R_WB();
    in.trunk.p_WB = plant.p_WB();
    in.trunk.v_WB = plant.v_WB();
    in.trunk.w_WB = plant.w_WB();
    in.q = model.joint_angles(plant.q());
    in.qd = model.joint_rates(plant.u());
    set_from_dynamics_terms(terms, in);
    const auto contacts = plant.contacts();
    std::array<bool, 4> s_hat{};
    for (int i = 0; i < 4; ++i) s_hat[i] = contacts[i].normal_force > cfg.contact_threshold_n;
    const GaitState gs = ctl.schedule(t);
    std::array<bool, 4> s_phi{};
    for (int i = 0; i < 4; ++i) s_phi[i] = gs.legs[i].s_phi;
    fsm.update(t, s_phi, s_hat);
    for (int i = 0; i < 4; ++i) in.leg_mode[i] = fsm.mode(i);
    const ControllerOutput& out = ctl.update(in);

    // Metrics.
    const Eigen::Vector3d p = plant.p_WB();
    const Eigen::Matrix3d R = plant.R_WB().toRotationMatrix();
    const double roll = std::atan2(R(2, 1), R(2, 2)) * 180.0 / M_PI;
    const double pitch = std::asin(std::clamp(-R(2, 0), -1.0, 1.0)) * 180.0 / M_PI;
    if (trace) {
      const Eigen::Vector3d v = plant.v_WB();
      int refl = 0, climb = 0;
      for (int i = 0; i < 4; ++i) {
        refl |= out.reflex[i] ? 1 << i : 0;
        climb |= out.climb[i] ? 1 << i : 0;
      }
      std::fprintf(trace, "%.4f,%.5f,%.5f,%.5f,%.3f,%.3f,%.3f,%.4f,%.4f,%.4f,%d,%d,%d,%d", t, p.x(),
                   p.y(), p.z(), roll, pitch, std::atan2(R(1, 0), R(0, 0)) * 180 / M_PI, v.x(),
                   v.y(), v.z(), out.num_balance_legs, static_cast<int>(out.qp_status), refl,
                   climb);
      for (int i = 0; i < 4; ++i)
        std::fprintf(trace, ",%d,%d,%.1f,%.1f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f",
                     static_cast<int>(out.action[i]), static_cast<int>(in.leg_mode[i]),
                     out.f_W[i].z(), contacts[i].normal_force, in.p_WF[i].z(),
                     out.p_des_WF[i].z(), in.p_WF[i].x(), out.p_des_WF[i].x(), in.p_WF[i].y(),
                     out.p_des_WF[i].y());
      std::fprintf(trace, "\n");
    }
    const double ground = terrain->height(p.x(), p.y());
    if (p.z() - ground < 0.25 || std::abs(roll) > 40 || std::abs(pitch) > 40) {
      res.fell = true;
      res.t_end_s = t;
      break;
    }
    if (t >= cfg.settle_s) {
      if (!window_started) {
        window_started = true;
        x_start = p.x();
        t_window = t;
      }
      res.max_height_dev = std::max(res.max_height_dev, std::abs(p.z() - ground - res.z_nominal));
      res.max_roll_deg = std::max(res.max_roll_deg, std::abs(roll));
      res.max_pitch_deg = std::max(res.max_pitch_deg, std::abs(pitch));
      for (int i = 0; i < 4; ++i) {
        if (contacts[i].normal_force > res.peak_normal_force) {
          res.peak_normal_force = contacts[i].normal_force;
          res.peak_force_t_s = t;
        }
        const bool c = contacts[i].in_contact;
        if (c && !prev_contact[i]) t_touchdown[i] = t;
        if (c && !prev_contact[i]) true_td[i].push_back(k);
        if (s_phi[i] && !prev_s_phi[i]) sched_td[i].push_back(k);
        if (!s_phi[i] && prev_s_phi[i]) {
          ++res.scheduled_liftoffs;
          res.max_liftoff_force = std::max(res.max_liftoff_force, contacts[i].normal_force);
        }
        if (!c && prev_contact[i] && t_touchdown[i] >= 0 && t - t_touchdown[i] < 0.05)
          ++res.touchdown_bounces;
      }
      res.qp_fallbacks += out.qp_fallback ? 1 : 0;
      res.max_clipped = std::max(res.max_clipped, out.clipped_joints);
      res.collisions = out.collisions;
      res.distance_x = p.x() - x_start;
      res.mean_vx = t > t_window ? res.distance_x / (t - t_window) : 0.0;
    }
    for (int i = 0; i < 4; ++i) {
      prev_contact[i] = contacts[i].in_contact;
      prev_s_phi[i] = s_phi[i];
    }
    res.t_end_s = t;
    if (k == n) break;
    for (int j = 0; j < 12; ++j) tau[j] = out.tau[j];
    plant.set_joint_torques(tau);
    plant.advance_to((k + 1) * cfg.dt_s);
  }
  if (trace) std::fclose(trace);
  // Each scheduled touchdown matched to the nearest true touchdown within 0.1 s.
  const int window = static_cast<int>(std::lround(0.1 / cfg.dt_s));
  double sum = 0;
  for (int i = 0; i < 4; ++i)
    for (int ks : sched_td[i]) {
      int best = window + 1, off = 0;
      for (int kt : true_td[i])
        if (std::abs(kt - ks) < best) {
          best = std::abs(kt - ks);
          off = kt - ks;
        }
      if (best > window) continue;
      ++res.touchdowns_matched;
      sum += off * cfg.dt_s;
      res.max_abs_touchdown_offset_s = std::max(res.max_abs_touchdown_offset_s, best * cfg.dt_s);
    }
  if (res.touchdowns_matched) res.mean_touchdown_offset_s = sum / res.touchdowns_matched;
  res.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return res;
}

}  // namespace footfall::control::testing
