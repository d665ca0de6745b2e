#include "footfall/model/rigid_body_terms.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "spatial_algebra.hpp"

namespace footfall::model {
namespace {

using Vector6d = RigidBodyTerms::Vector6d;

using spatial::cross_force;
using spatial::cross_motion;
using spatial::force_to_parent;
using spatial::inertia_times;
using spatial::motion_to_child;
using spatial::about_origin;

}  // namespace

RigidBodyTerms::RigidBodyTerms(const RobotDescription& robot_in, double gravity,
                               RotorModel rotors)
    : rotor_model_(rotors), gravity_(gravity) {
  const RobotDescription robot = approximate_rotors(robot_in, rotors);
  if (!robot.floating())
    throw std::invalid_argument("rigid-body terms: " + robot.source + " is not floating-base");
  if (!robot.legs)
    throw std::invalid_argument("rigid-body terms: " + robot.source + " has no leg map");
  for (size_t i = 0; i < robot.bodies.size(); ++i) {
    const BodyDesc& b = robot.bodies[i];
    if (i > 0 && b.type != JointType::kRevolute)
      throw std::invalid_argument("rigid-body terms: body '" + b.name + "' is not revolute");
    Body out;
    out.parent = b.parent;
    out.R_PJ = b.X_PJ.linear();
    out.p_PJ = b.X_PJ.translation();
    out.axis = b.axis_J.normalized();
    out.mass = b.mass;
    out.h = b.mass * b.p_BCom;
    out.I_o = about_origin(b.mass, b.p_BCom, b.I_Bcom);
    out.armature = b.armature;
    if (const RotorDesc* r = b.rotor()) {
      out.has_rotor = true;
      out.ratio = b.transmission->gear_ratio;
      out.R_PR0 = r->X_PR.linear();
      out.p_PR = r->X_PR.translation();
      out.axis_R = r->axis_R.normalized();
      out.rotor_mass = r->mass;
      out.rotor_h = r->mass * r->p_RCom;
      out.rotor_I_o = about_origin(r->mass, r->p_RCom, r->I_Rcom);
    }
    bodies_.push_back(out);
  }
  nj_ = static_cast<int>(bodies_.size()) - 1;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    leg_body_[leg] = (*robot.legs)[leg].body;
    p_KF_[leg] = (*robot.legs)[leg].p_KF;
  }
  const size_t n = bodies_.size();
  for (Kinematics* k : {&kin_, &kin_plus_, &kin_minus_}) {
    k->R_WB.resize(n);
    k->R_PB.resize(n);
    k->p_WB.resize(n);
    k->p_PB.resize(n);
    k->R_PR.assign(n, Eigen::Matrix3d::Identity());
  }
  v_.resize(n);
  a_.resize(n);
  f_.resize(n);
  vr_.assign(n, Vector6d::Zero());
  ar_.assign(n, Vector6d::Zero());
  fr_.assign(n, Vector6d::Zero());
  zero_ = Eigen::VectorXd::Zero(nu());
  joints_plus_.resize(nj_);
  joints_minus_.resize(nj_);
  Mu_plus_.resize(nu());
  Mu_minus_.resize(nu());
  cu_.resize(nu());
}

void RigidBodyTerms::forward_kinematics(const Eigen::Quaterniond& quat_W0, const Eigen::Vector3d& p_W0,
                                        const double* joints, Kinematics& k) const {
  k.R_WB[0] = quat_W0.toRotationMatrix();
  k.p_WB[0] = p_W0;
  k.R_PB[0] = k.R_WB[0];
  k.p_PB[0] = p_W0;
  for (size_t i = 1; i < bodies_.size(); ++i) {
    const Body& b = bodies_[i];
    k.R_PB[i] = b.R_PJ * Eigen::AngleAxisd(joints[i - 1], b.axis).toRotationMatrix();
    k.p_PB[i] = b.p_PJ;
    k.R_WB[i] = k.R_WB[b.parent] * k.R_PB[i];
    k.p_WB[i] = k.p_WB[b.parent] + k.R_WB[b.parent] * b.p_PJ;
    if (b.has_rotor)
      k.R_PR[i] = b.R_PR0 * Eigen::AngleAxisd(b.ratio * joints[i - 1], b.axis_R).toRotationMatrix();
  }
}

void RigidBodyTerms::rnea(const Kinematics& k, const Eigen::VectorXd& u,
                          const Eigen::VectorXd& udot, bool with_velocity, bool with_gravity,
                          Eigen::VectorXd& tau) {
  const Eigen::Matrix3d& R0 = k.R_WB[0];
  // Trunk: u = [w_W, v_W] (World), so the body-frame spatial velocity is R^T u and its
  // spatial acceleration R^T udot minus w x v (classical -> spatial acceleration).
  v_[0].head<3>() = with_velocity ? Eigen::Vector3d(R0.transpose() * u.head<3>()) : Eigen::Vector3d::Zero();
  v_[0].tail<3>() = with_velocity ? Eigen::Vector3d(R0.transpose() * u.segment<3>(3)) : Eigen::Vector3d::Zero();
  a_[0].head<3>() = R0.transpose() * udot.head<3>();
  a_[0].tail<3>() = R0.transpose() * udot.segment<3>(3) - v_[0].head<3>().cross(v_[0].tail<3>());
  if (with_gravity) a_[0].tail<3>() -= R0.transpose() * Eigen::Vector3d(0, 0, -gravity_);

  for (size_t i = 0; i < bodies_.size(); ++i) {
    const Body& b = bodies_[i];
    if (i > 0) {
      const auto dof = static_cast<Eigen::Index>(5 + i);  // body i's joint coordinate
      const double qd = with_velocity ? u[dof] : 0.0;
      const double qdd = udot[dof];
      Vector6d S;
      S << b.axis, Eigen::Vector3d::Zero();
      v_[i] = motion_to_child(k.R_PB[i], k.p_PB[i], v_[b.parent]) + S * qd;
      a_[i] = motion_to_child(k.R_PB[i], k.p_PB[i], a_[b.parent]) + S * qdd;
      if (with_velocity) a_[i] += cross_motion(v_[i], S * qd);
      if (b.has_rotor) {  // the joint's rotor, on the parent, turning at N qd
        Vector6d Sr;
        Sr << b.axis_R, Eigen::Vector3d::Zero();
        vr_[i] = motion_to_child(k.R_PR[i], b.p_PR, v_[b.parent]) + Sr * (b.ratio * qd);
        ar_[i] = motion_to_child(k.R_PR[i], b.p_PR, a_[b.parent]) + Sr * (b.ratio * qdd);
        if (with_velocity) ar_[i] += cross_motion(vr_[i], Sr * (b.ratio * qd));
        fr_[i] = inertia_times(b.rotor_mass, b.rotor_h, b.rotor_I_o, ar_[i]);
        if (with_velocity)
          fr_[i] += cross_force(vr_[i], inertia_times(b.rotor_mass, b.rotor_h, b.rotor_I_o, vr_[i]));
      }
    }
    // f = I a + v x* I v, with I = [[I_o, h x], [-h x, m]] about the body origin.
    f_[i] = inertia_times(b.mass, b.h, b.I_o, a_[i]);
    if (with_velocity) f_[i] += cross_force(v_[i], inertia_times(b.mass, b.h, b.I_o, v_[i]));
  }
  for (size_t i = bodies_.size() - 1; i > 0; --i) {
    const Body& b = bodies_[i];
    const auto dof = static_cast<Eigen::Index>(5 + i);
    tau[dof] = b.axis.dot(f_[i].head<3>());
    f_[b.parent] += force_to_parent(k.R_PB[i], k.p_PB[i], f_[i]);
    if (b.armature != 0) tau[dof] += b.armature * udot[dof];
    if (b.has_rotor) {
      tau[dof] += b.ratio * b.axis_R.dot(fr_[i].head<3>());
      f_[b.parent] += force_to_parent(k.R_PR[i], b.p_PR, fr_[i]);
    }
  }
  tau.head<3>() = R0 * f_[0].head<3>();
  tau.segment<3>(3) = R0 * f_[0].tail<3>();
}

Eigen::VectorXd RigidBodyTerms::inverse_dynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& u,
                                                 const Eigen::VectorXd& udot, bool with_gravity) {
  if (q.size() != nq() || u.size() != nu() || udot.size() != nu())
    throw std::invalid_argument("rigid-body terms: q/u/udot sizes do not match the robot");
  forward_kinematics(Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized(), q.segment<3>(4),
                     q.data() + 7, kin_);
  Eigen::VectorXd tau(nu());
  rnea(kin_, u, udot, true, with_gravity, tau);
  return tau;
}

void RigidBodyTerms::compute(const Eigen::VectorXd& q, const Eigen::VectorXd& u,
                             const Eigen::VectorXd& tau, estimator::DynamicsTerms& out) {
  if (q.size() != nq() || u.size() != nu() || tau.size() != nj_)
    throw std::invalid_argument("rigid-body terms: q/u/tau sizes " + std::to_string(q.size()) +
                                "/" + std::to_string(u.size()) + "/" + std::to_string(tau.size()) +
                                ", expected " + std::to_string(nq()) + "/" + std::to_string(nu()) +
                                "/" + std::to_string(nj_));
  out.p.resize(nu());
  out.CTu.resize(nu());
  out.g.resize(nu());
  out.Stau.resize(nu());
  const Eigen::Quaterniond quat_W0 = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized();
  const Eigen::Vector3d p_W0 = q.segment<3>(4);
  forward_kinematics(quat_W0, p_W0, q.data() + 7, kin_);

  rnea(kin_, u, u, false, false, out.p);      // M u
  rnea(kin_, u, zero_, true, false, cu_);     // C u
  rnea(kin_, zero_, zero_, false, true, out.g);  // g

  // Mdot u: M u at the configurations h before and after along the current motion.
  const double h = kMdotStep;
  const Eigen::Vector3d w_W = u.head<3>();
  const double wn = w_W.norm();
  const Eigen::Quaterniond dR =
      wn > 0 ? Eigen::Quaterniond(Eigen::AngleAxisd(h * wn, w_W / wn)) : Eigen::Quaterniond::Identity();
  joints_plus_ = q.tail(nj_) + h * u.tail(nj_);
  joints_minus_ = q.tail(nj_) - h * u.tail(nj_);
  forward_kinematics(dR * quat_W0, p_W0 + h * u.segment<3>(3), joints_plus_.data(), kin_plus_);
  forward_kinematics(dR.conjugate() * quat_W0, p_W0 - h * u.segment<3>(3), joints_minus_.data(),
                     kin_minus_);
  rnea(kin_plus_, u, u, false, false, Mu_plus_);
  rnea(kin_minus_, u, u, false, false, Mu_minus_);
  out.CTu = (Mu_plus_ - Mu_minus_) / (2 * h) - cu_;

  out.Stau.head<6>().setZero();
  out.Stau.tail(nj_) = tau;
  out.qd.resize(nj_);
  out.qd = u.tail(nj_);

  for (int leg = 0; leg < kNumLegs; ++leg) {
    const int knee = leg_body_[leg][2];
    const Eigen::Vector3d p_WF = kin_.p_WB[knee] + kin_.R_WB[knee] * p_KF_[leg];
    out.p_WF[leg] = p_WF;
    for (int r = 0; r < kJointsPerLeg; ++r) {
      const int i = leg_body_[leg][r];
      const Eigen::Vector3d a_W = kin_.R_WB[i] * bodies_[i].axis;
      out.J_leg[leg].col(r) = a_W.cross(p_WF - kin_.p_WB[i]);
    }
  }
}

}  // namespace footfall::model
