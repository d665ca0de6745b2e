#include "eigen_rhs.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "spatial_algebra.hpp"

namespace footfall::model {
namespace {

using spatial::about_origin;
using spatial::cross_force;
using spatial::cross_motion;
using spatial::force_to_parent;
using spatial::inertia_times;
using spatial::motion_to_child;
using spatial::skew;
using spatial::Vector6d;

[[noreturn]] void refuse(const std::string& why) {
  throw std::invalid_argument("integrator: rhs = eigen does not support this model: " + why);
}

}  // namespace

EigenRhs::EigenRhs(const RobotDescription& robot, const ModelOptions& options,
                   std::vector<std::optional<JointLimit>> limits, const Terrain* terrain,
                   const ContactParams& contact)
    : options_(options), terrain_(terrain) {
  contact_.fill(contact);
  if (options.rotors == RotorModel::kArmature)
    refuse("rotor model armature (the plant supports exact and lumped)");
  robot_ = approximate_rotors(robot, options.rotors);
  if (!robot_.floating()) refuse(robot_.source + " is not floating-base");
  const auto nb = static_cast<int>(robot_.bodies.size());
  for (int i = 0; i < nb; ++i) {
    const BodyDesc& b = robot_.bodies[static_cast<size_t>(i)];
    if (i > 0 && b.type != JointType::kRevolute)
      refuse("body '" + b.name + "' is not on a revolute joint");
    if (i > 0 && !(b.parent >= 0 && b.parent < i))
      refuse("body '" + b.name + "' does not follow its parent");
    Body out;
    out.parent = i == 0 ? -1 : b.parent;
    out.coord = i == 0 ? -1 : 5 + i;
    out.R_PJ = b.X_PJ.linear();
    out.p_PJ = b.X_PJ.translation();
    out.axis = b.axis_J.normalized();
    out.mass = b.mass;
    out.h = b.mass * b.p_BCom;
    out.I_o = about_origin(b.mass, b.p_BCom, b.I_Bcom);
    bodies_.push_back(out);
  }
  nj_ = nb - 1;
  if (static_cast<int>(limits.size()) != nj_) throw std::logic_error("eigen rhs: limits size");
  for (int i = 1; i < nb; ++i) {  // exact rotors: one more body each, after the robot's
    const BodyDesc& b = robot_.bodies[static_cast<size_t>(i)];
    JointForce jf;
    jf.k = i - 1;
    if (options_.joint_friction) {
      jf.damping = b.damping;
      jf.friction = b.friction;
    }
    if (options_.actuator && b.transmission && b.transmission->motor) {
      jf.motor = &*b.transmission->motor;
      jf.ratio = b.transmission->gear_ratio;
    }
    jf.limit = limits[static_cast<size_t>(i - 1)];
    joints_.push_back(jf);
    const RotorDesc* r = b.rotor();
    if (!r) continue;
    Body rotor;
    rotor.parent = b.parent;
    rotor.coord = 5 + i;
    rotor.ratio = b.transmission->gear_ratio;
    rotor.R_PJ = r->X_PR.linear();
    rotor.p_PJ = r->X_PR.translation();
    rotor.axis = r->axis_R.normalized();
    rotor.mass = r->mass;
    rotor.h = r->mass * r->p_RCom;
    rotor.I_o = about_origin(r->mass, r->p_RCom, r->I_Rcom);
    bodies_.push_back(rotor);
  }
  if (terrain_) {
    if (!robot_.legs) refuse("contact needs a quadruped leg map");
    for (int leg = 0; leg < kNumLegs; ++leg) {
      foot_body_[leg] = (*robot_.legs)[leg].body[2];
      p_BS_[leg] = (*robot_.legs)[leg].p_KF;
      contact_[static_cast<size_t>(leg)].foot_radius = (*robot_.legs)[leg].foot_radius;
    }
  }
  const size_t n = bodies_.size();
  R_PB_.resize(n);
  R_WB_.resize(n);
  p_WB_.resize(n);
  v_.resize(n);
  a_.resize(n);
  f_.resize(n);
  Ic_.resize(n);
  M_ = Eigen::MatrixXd::Zero(nu(), nu());
  b_ = Eigen::VectorXd::Zero(nu());
  tau_ = Eigen::VectorXd::Zero(nu());
  tau_cmd_ = Eigen::VectorXd::Zero(nj_);
}

void EigenRhs::kinematics(const double* q) {
  R_WB_[0] = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
  p_WB_[0] = Eigen::Vector3d(q[4], q[5], q[6]);
  for (size_t i = 1; i < bodies_.size(); ++i) {
    const Body& b = bodies_[i];
    const double angle = b.ratio * q[b.coord + 1];
    R_PB_[i] = b.R_PJ * Eigen::AngleAxisd(angle, b.axis).toRotationMatrix();
    const auto p = static_cast<size_t>(b.parent);
    R_WB_[i] = R_WB_[p] * R_PB_[i];
    p_WB_[i] = p_WB_[p] + R_WB_[p] * b.p_PJ;
  }
}

void EigenRhs::velocities(const double* u) {
  const Eigen::Matrix3d& R0 = R_WB_[0];
  v_[0].head<3>() = R0.transpose() * Eigen::Vector3d(u[0], u[1], u[2]);
  v_[0].tail<3>() = R0.transpose() * Eigen::Vector3d(u[3], u[4], u[5]);
  for (size_t i = 1; i < bodies_.size(); ++i) {
    const Body& b = bodies_[i];
    v_[i] = motion_to_child(R_PB_[i], b.p_PJ, v_[static_cast<size_t>(b.parent)]);
    Vector6d Sqd = Vector6d::Zero();
    Sqd.head<3>() = b.axis * (b.ratio * u[b.coord]);
    v_[i] += Sqd;
    a_[i] = cross_motion(v_[i], Sqd);  // the velocity product, completed by bias()
  }
}

void EigenRhs::bias(Eigen::VectorXd& out) {
  const Eigen::Matrix3d& R0 = R_WB_[0];
  // Trunk: spatial acceleration at udot = 0 is -w x v (classical -> spatial), and gravity
  // enters as an upward acceleration of the base.
  a_[0].head<3>().setZero();
  a_[0].tail<3>() = -v_[0].head<3>().cross(v_[0].tail<3>()) +
                    R0.transpose() * Eigen::Vector3d(0, 0, options_.gravity);
  for (size_t i = 0; i < bodies_.size(); ++i) {
    const Body& b = bodies_[i];
    if (i > 0)  // a_[i] holds the velocity product v x (S qd) (velocities())
      a_[i] += motion_to_child(R_PB_[i], b.p_PJ, a_[static_cast<size_t>(b.parent)]);
    f_[i] = inertia_times(b.mass, b.h, b.I_o, a_[i]) +
            cross_force(v_[i], inertia_times(b.mass, b.h, b.I_o, v_[i]));
  }
  if (terrain_) {
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const auto k = static_cast<size_t>(foot_body_[leg]);
      const Eigen::Matrix3d& R = R_WB_[k];
      const Eigen::Vector3d p_WS = p_WB_[k] + R * p_BS_[leg];
      const Eigen::Vector3d w_W = R * v_[k].head<3>();
      const Eigen::Vector3d v_WS = R * (v_[k].tail<3>() + v_[k].head<3>().cross(p_BS_[leg]));
      const FootContact c = compute_foot_contact(*terrain_, p_WS, v_WS, w_W,
                                                    contact_[static_cast<size_t>(leg)]);
      if (!c.in_contact) continue;
      f_[k].head<3>() -= R.transpose() * (c.p_WC - p_WB_[k]).cross(c.f_W);
      f_[k].tail<3>() -= R.transpose() * c.f_W;
    }
  }
  out.setZero();
  for (size_t i = bodies_.size() - 1; i > 0; --i) {
    const Body& b = bodies_[i];
    out[b.coord] += b.ratio * b.axis.dot(f_[i].head<3>());
    f_[static_cast<size_t>(b.parent)] += force_to_parent(R_PB_[i], b.p_PJ, f_[i]);
  }
  out.head<3>() = R0 * f_[0].head<3>();
  out.segment<3>(3) = R0 * f_[0].tail<3>();
}

void EigenRhs::crba(Eigen::MatrixXd& M) {
  for (size_t i = 0; i < bodies_.size(); ++i)
    Ic_[i] = {bodies_[i].mass, bodies_[i].h, bodies_[i].I_o};
  for (size_t i = bodies_.size() - 1; i > 0; --i) {  // composite inertias, about each origin
    const Body& b = bodies_[i];
    const Eigen::Matrix3d& R = R_PB_[i];
    const Eigen::Vector3d& r = b.p_PJ;
    const Inertia& c = Ic_[i];
    const Eigen::Vector3d h = R * c.h;
    const Eigen::Matrix3d Sr = skew(r), Sh = skew(h);
    Inertia& p = Ic_[static_cast<size_t>(b.parent)];
    p.m += c.m;
    p.h += h + c.m * r;
    p.I += R * c.I * R.transpose() - c.m * Sr * Sr - Sr * Sh - Sh * Sr;
  }
  M.setZero();
  const Eigen::Matrix3d& R0 = R_WB_[0];
  for (size_t i = 1; i < bodies_.size(); ++i) {
    const Body& b = bodies_[i];
    Vector6d F;
    F.head<3>() = Ic_[i].I * b.axis;
    F.tail<3>() = -Ic_[i].h.cross(b.axis);
    M(b.coord, b.coord) += b.ratio * b.ratio * b.axis.dot(F.head<3>());
    size_t j = i;
    while (bodies_[j].parent >= 0) {
      F = force_to_parent(R_PB_[j], bodies_[j].p_PJ, F);
      j = static_cast<size_t>(bodies_[j].parent);
      if (j == 0) {
        Vector6d col;
        col.head<3>() = R0 * F.head<3>();
        col.tail<3>() = R0 * F.tail<3>();
        M.block<6, 1>(0, b.coord) += b.ratio * col;
        break;
      }
      const Body& a = bodies_[j];
      M(a.coord, b.coord) += b.ratio * a.ratio * a.axis.dot(F.head<3>());
    }
  }
  // Every entry above is at (ancestor's u, descendant's u), and an ancestor's u index is the
  // smaller (bodies follow their parents): the upper triangle; the lower one by symmetry.
  const Inertia& c0 = Ic_[0];
  const Eigen::Matrix3d Sh = skew(R0 * c0.h);
  M.topLeftCorner<3, 3>() = R0 * c0.I * R0.transpose();
  M.block<3, 3>(0, 3) = Sh;
  M.block<3, 3>(3, 3) = c0.m * Eigen::Matrix3d::Identity();
  M.triangularView<Eigen::StrictlyLower>() = M.transpose();
}

void EigenRhs::joint_torques(const double* q, const double* u, Eigen::VectorXd& tau) const {
  tau.head<6>().setZero();
  for (const JointForce& j : joints_) {
    const int c = 6 + j.k;
    const double qd = u[c], qj = q[c + 1];
    double t = tau_cmd_[j.k];
    if (j.motor) t = actuator_torque(*j.motor, j.ratio, t, qd);
    if (j.damping > 0 || j.friction > 0)
      t += -j.damping * qd - j.friction * std::tanh(qd / options_.friction_velocity);
    if (j.limit && (qj < j.limit->lower || qj > j.limit->upper))
      t += joint_limit_torque(*j.limit, qj, qd).tau;
    tau[c] = t;
  }
}

void EigenRhs::mass_matrix(const double* q, Eigen::MatrixXd& M) {
  kinematics(q);
  if (M.rows() != nu() || M.cols() != nu()) M.resize(nu(), nu());
  crba(M);
}

void EigenRhs::evaluate(const double* y, double* ydot) {
  const double* q = y;
  const double* u = y + nq();
  kinematics(q);
  velocities(u);
  // qdot: quaternion 1/2 [0; w] (x) q on the stored q, then p_dot = v, joint rates.
  const double e0 = q[0];
  const Eigen::Vector3d e(q[1], q[2], q[3]), w(u[0], u[1], u[2]);
  ydot[0] = -0.5 * e.dot(w);
  Eigen::Map<Eigen::Vector3d>(ydot + 1) = 0.5 * (e0 * w + w.cross(e));
  for (int i = 0; i < 3 + nj_; ++i) ydot[4 + i] = u[3 + i];
  bias(b_);
  crba(M_);
  joint_torques(q, u, tau_);
  tau_ -= b_;
  llt_.compute(M_);
  Eigen::Map<Eigen::VectorXd>(ydot + nq(), nu()) = llt_.solve(tau_);
}

}  // namespace footfall::model
