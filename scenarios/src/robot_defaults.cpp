#include "footfall/scenarios/robot_defaults.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string_view>

#include "footfall/model/rigid_body_terms.hpp"
#include "footfall/scenarios/json.hpp"
#include "footfall/scenarios/simulation.hpp"

namespace footfall::scenarios {
namespace {

namespace fm = footfall::model;
using Eigen::Isometry3d;
using Eigen::Matrix3d;
using Eigen::Vector3d;

// Body poses in the trunk frame for joint angles `joints` (leg-major) and `extra` (the extra
// joints', extra_joints order; empty: 0).
std::vector<Isometry3d> body_poses(const fm::RobotDescription& robot,
                                   const control::JointVector& joints,
                                   const std::vector<double>& extra = {}) {
  std::vector<Isometry3d> X(robot.bodies.size(), Isometry3d::Identity());
  std::vector<double> q(robot.bodies.size(), 0.0);
  const auto& legs = *robot.legs;
  for (int leg = 0; leg < fm::kNumLegs; ++leg)
    for (int r = 0; r < fm::kJointsPerLeg; ++r)
      q[static_cast<std::size_t>(legs[leg].body[r])] = joints[3 * leg + r];
  for (std::size_t k = 0; k < extra.size() && k < robot.extra_joints.size(); ++k)
    q[static_cast<std::size_t>(robot.extra_joints[k].body)] = extra[k];
  for (std::size_t i = 0; i < robot.bodies.size(); ++i) {
    const fm::BodyDesc& b = robot.bodies[i];
    if (b.parent < 0) continue;
    Isometry3d R = Isometry3d::Identity();
    if (b.type == fm::JointType::kRevolute) R.linear() = Eigen::AngleAxisd(q[i], b.axis_J).toRotationMatrix();
    X[i] = X[static_cast<std::size_t>(b.parent)] * b.X_PJ * R;
  }
  return X;
}

Vector3d foot_point(const fm::RobotDescription& robot, const std::vector<Isometry3d>& X, int leg) {
  const fm::LegDesc& l = (*robot.legs)[leg];
  return X[static_cast<std::size_t>(l.body[2])] * l.p_KF;
}

Matrix3d parallel_axis(const Vector3d& r) {
  return r.squaredNorm() * Matrix3d::Identity() - r * r.transpose();
}

double clamp_into(double v, const fm::BodyDesc& b) { return std::min(std::max(v, b.lower), b.upper); }

// Hip and knee of one leg putting the foot straight below the hip joint, `depth` down
// (Newton, central differences). Returns false if it did not converge.
bool solve_stance(const fm::RobotDescription& robot, int leg, double depth, int knee_sign,
                  control::JointVector& joints) {
  const fm::LegDesc& l = (*robot.legs)[leg];
  const int i0 = 3 * leg;
  joints[i0] = clamp_into(0.0, robot.bodies[static_cast<std::size_t>(l.body[0])]);
  joints[i0 + 1] = -0.8 * knee_sign;
  joints[i0 + 2] = 1.6 * knee_sign;
  auto residual = [&](const control::JointVector& j) {
    const auto X = body_poses(robot, j);
    const Vector3d p_H = X[static_cast<std::size_t>(l.body[1])].translation();
    const Vector3d p_F = foot_point(robot, X, leg);
    return Eigen::Vector2d(p_F.x() - p_H.x(), p_F.z() - (p_H.z() - depth));
  };
  for (int it = 0; it < 50; ++it) {
    const Eigen::Vector2d r = residual(joints);
    if (r.norm() < 1e-12) return true;
    Eigen::Matrix2d J;
    for (int c = 0; c < 2; ++c) {
      const double h = 1e-6;
      control::JointVector jp = joints, jm = joints;
      jp[i0 + 1 + c] += h;
      jm[i0 + 1 + c] -= h;
      J.col(c) = (residual(jp) - residual(jm)) / (2 * h);
    }
    Eigen::Vector2d step = J.fullPivLu().solve(-r);
    if (!step.allFinite()) return false;
    const double n = step.norm();
    if (n > 0.3) step *= 0.3 / n;  // keep to the starting branch
    joints[i0 + 1] += step[0];
    joints[i0 + 2] += step[1];
  }
  return residual(joints).norm() < 1e-9;
}

std::string quoted(std::string_view s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (static_cast<unsigned char>(c) < 0x20) continue;
    out += c;
  }
  return out + "\"";
}
std::string vec(const Eigen::Ref<const Eigen::VectorXd>& v) {
  std::string s = "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) s += (i ? ", " : "") + json_number(v[i]);
  return s + "]";
}

}  // namespace

namespace {

// The leg's inertia about its hip axis at body poses X, the hip rotor's reflected inertia
// (armature) included [kg m^2].
double hip_axis_inertia(const fm::RobotDescription& robot, const std::vector<Isometry3d>& X,
                        int leg) {
  const fm::LegDesc& l = (*robot.legs)[leg];
  const std::size_t h = static_cast<std::size_t>(l.body[1]);
  const Vector3d a = X[h].linear() * robot.bodies[h].axis_J, o = X[h].translation();
  double Ih = robot.bodies[h].armature;
  for (const int bi : {l.body[1], l.body[2]}) {
    const fm::BodyDesc& b = robot.bodies[static_cast<std::size_t>(bi)];
    const auto& Xb = X[static_cast<std::size_t>(bi)];
    const Matrix3d Ib = Xb.linear() * b.I_Bcom * Xb.linear().transpose();
    const Vector3d r = Xb * b.p_BCom - o;
    Ih += a.dot((Ib + b.mass * parallel_axis(r - a.dot(r) * a)) * a);
  }
  return Ih;
}

// foot_inertias() on a robot whose rotors are armature and whose extra joints are locked.
std::array<Matrix3d, fm::kNumLegs> foot_inertias_prepared(const fm::RobotDescription& robot,
                                                          const control::JointVector& joints) {
  fm::RigidBodyTerms terms(robot, 9.81, fm::RotorModel::kArmature);
  const int nu = terms.nu();
  Eigen::VectorXd q = Eigen::VectorXd::Zero(terms.nq());
  q[0] = 1.0;  // trunk level at the origin (q = [quat, p_WB, joints])
  q.tail(fm::kNumJoints) = joints;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(nu);
  estimator::DynamicsTerms terms_out;
  terms.compute(q, zero, Eigen::VectorXd::Zero(fm::kNumJoints), terms_out);
  std::array<Matrix3d, fm::kNumLegs> Lambda{};
  for (int leg = 0; leg < fm::kNumLegs; ++leg) {
    const int s = estimator::leg_dof_start(leg);
    Matrix3d M_leg;  // columns M e_k = ID(q, u = 0, udot = e_k), no gravity
    for (int c = 0; c < fm::kJointsPerLeg; ++c) {
      Eigen::VectorXd e = zero;
      e[s + c] = 1.0;
      M_leg.col(c) = terms.inverse_dynamics(q, zero, e, false).segment<3>(s);
    }
    const Matrix3d& J = terms_out.J_leg[static_cast<std::size_t>(leg)];
    Lambda[static_cast<std::size_t>(leg)] = (J * M_leg.inverse() * J.transpose()).inverse();
  }
  return Lambda;
}

fm::RobotDescription controller_view(const fm::RobotDescription& robot_in) {
  return fm::lock_extra_joints(fm::approximate_rotors(robot_in, fm::RotorModel::kArmature),
                               fm::default_extra_joint_pose(robot_in));
}

// Everything but the scale laws (they need the reference, which is this on Cheetah 3).
RobotDefaults derive_geometry(const fm::RobotDescription& robot_in, double stance_fraction) {
  if (!robot_in.legs) throw fm::ModelError(robot_in.source + ": not a quadruped (no leg map)");
  if (!(stance_fraction > 0.2 && stance_fraction < 0.98))
    throw std::invalid_argument("stance fraction must be in (0.2, 0.98), got " + json_number(stance_fraction));
  // Rotors: their mass welded to the carrier, their reflected inertia as joint armature; extra
  // joints (an arm) locked at their default pose, as the controller sees them.
  const fm::RobotDescription robot = controller_view(robot_in);
  const auto& legs = *robot.legs;
  RobotDefaults d;
  d.stance_fraction = stance_fraction;
  d.total_mass = robot.total_mass();
  double length_sum = 0, leg_mass_sum = 0;
  for (int leg = 0; leg < fm::kNumLegs; ++leg) {
    const fm::LegDesc& l = legs[leg];
    const double L = robot.bodies[static_cast<std::size_t>(l.body[2])].X_PJ.translation().norm() +
                     l.p_KF.norm();
    length_sum += L;
    for (int r = 0; r < fm::kJointsPerLeg; ++r)
      leg_mass_sum += robot.bodies[static_cast<std::size_t>(l.body[r])].mass;
    const fm::BodyDesc& knee = robot.bodies[static_cast<std::size_t>(l.body[2])];
    const double up = std::min(knee.upper, 1e3), lo = std::max(knee.lower, -1e3);
    d.knee_sign[leg] = up >= -lo ? 1 : -1;
    if (!solve_stance(robot, leg, stance_fraction * L, d.knee_sign[leg], d.nominal_joints))
      throw fm::ModelError(robot.source + ": leg " + std::string(fm::kLegNames[leg]) +
                           ": no nominal stance with the foot " + json_number(stance_fraction * L) +
                           " m below the hip (leg length " + json_number(L) + " m)");
    for (int r = 0; r < fm::kJointsPerLeg; ++r) {
      const fm::BodyDesc& b = robot.bodies[static_cast<std::size_t>(l.body[r])];
      const double v = d.nominal_joints[3 * leg + r];
      if (v < b.lower - 1e-9 || v > b.upper + 1e-9)
        throw fm::ModelError(robot.source + ": joint '" + b.joint + "': the nominal stance needs " +
                             json_number(v) + " rad, outside its limits [" + json_number(b.lower) + ", " +
                             json_number(b.upper) + "] (knee bending " +
                             (d.knee_sign[leg] > 0 ? "positive" : "negative") + ")");
    }
  }
  d.leg_length = length_sum / fm::kNumLegs;
  d.leg_mass = leg_mass_sum / fm::kNumLegs;

  const auto X = body_poses(robot, d.nominal_joints);
  // Composite COM and inertia at the nominal stance; feet, hips, leg inertia about the hip.
  Vector3d c = Vector3d::Zero();
  for (std::size_t i = 0; i < robot.bodies.size(); ++i)
    c += robot.bodies[i].mass * (X[i] * robot.bodies[i].p_BCom);
  c /= d.total_mass;
  Matrix3d I = Matrix3d::Zero();
  for (std::size_t i = 0; i < robot.bodies.size(); ++i) {
    const fm::BodyDesc& b = robot.bodies[i];
    const Vector3d ci = X[i] * b.p_BCom;
    I += X[i].linear() * b.I_Bcom * X[i].linear().transpose() + b.mass * parallel_axis(ci - c);
  }
  d.p_BCom = c;
  d.inertia_B = I.diagonal();
  double depth = 0, hip_inertia = 0;
  for (int leg = 0; leg < fm::kNumLegs; ++leg) {
    const Vector3d p_F = foot_point(robot, X, leg);
    depth += -p_F.z();
    // Under the hip, moved sideways with the COM (header: a lateral offset leans the trot).
    d.p_BH[leg] = Vector3d(p_F.x(), p_F.y() + c.y(), 0.0);
    hip_inertia += hip_axis_inertia(robot, X, leg);
  }
  d.body_height = depth / fm::kNumLegs;
  d.hip_inertia = hip_inertia / fm::kNumLegs;
  for (const Matrix3d& Lambda : foot_inertias_prepared(robot, d.nominal_joints)) {
    const Vector3d lambda =
        Eigen::SelfAdjointEigenSolver<Matrix3d>(Lambda, Eigen::EigenvaluesOnly).eigenvalues();
    d.foot_inertia_min += lambda[0] / fm::kNumLegs;  // ascending
    d.foot_inertia_max += lambda[2] / fm::kNumLegs;
  }
  // Standing, each foot's centre is its own radius above the ground: the trunk stands
  // body_height + the mean radius high (summed in pairs: exactly the radius when all four
  // are equal).
  const double mean_radius = ((legs[0].foot_radius + legs[1].foot_radius) +
                              (legs[2].foot_radius + legs[3].foot_radius)) / 4.0;
  d.fall_height = 0.5 * (d.body_height + mean_radius);
  return d;
}

}  // namespace

std::array<Matrix3d, fm::kNumLegs> foot_inertias(const fm::RobotDescription& robot,
                                                 const control::JointVector& joints) {
  if (!robot.legs) throw fm::ModelError(robot.source + ": not a quadruped (no leg map)");
  return foot_inertias_prepared(controller_view(robot), joints);
}

const ScaleReference& cheetah3_reference() {
  static const ScaleReference ref = [] {
    const RobotDefaults c3 = derive_geometry(fm::load_quadruped(fm::embedded_cheetah3_urdf()), 0.7);
    ScaleReference r;
    r.mass = c3.total_mass;
    r.leg_length = c3.leg_length;
    r.leg_mass = c3.leg_mass;
    r.hip_inertia = c3.hip_inertia;
    r.foot_inertia_min = c3.foot_inertia_min;
    r.foot_inertia_max = c3.foot_inertia_max;
    return r;
  }();
  return ref;
}

RobotDefaults derive_robot_defaults(const fm::RobotDescription& robot, double stance_fraction) {
  RobotDefaults d = derive_geometry(robot, stance_fraction);
  const ScaleReference& ref = cheetah3_reference();
  d.scale_mass = d.total_mass / ref.mass;
  d.scale_leg_mass = d.leg_mass / ref.leg_mass;
  d.scale_length = d.leg_length / ref.leg_length;
  d.scale_foot_min = d.foot_inertia_min / ref.foot_inertia_min;
  d.scale_foot_max = d.foot_inertia_max / ref.foot_inertia_max;
  d.stand_kp = ref.stand_kp * d.scale_mass * d.scale_length;
  d.stand_kd =
      ref.stand_kd * std::sqrt(d.stand_kp * d.hip_inertia / (ref.stand_kp * ref.hip_inertia));
  d.contact_stiffness = ref.contact_stiffness * d.scale_mass;
  d.encoder_counts = fm::stated_encoder_counts(robot);
  return d;
}

void apply_robot_defaults(const RobotDefaults& d, SimulationConfig& cfg) {
  control::ControllerParams& c = cfg.controller;
  const control::ControllerParams ref;  // Cheetah 3's hand-set values
  c.balance.mass = d.total_mass;
  c.balance.inertia_B = d.inertia_B;
  c.balance.p_BCom = d.p_BCom;
  c.balance.fz_min = ref.balance.fz_min * d.scale_mass;
  c.balance.fz_max = ref.balance.fz_max * d.scale_mass;
  // The event-mode stance minimum and hold press are forces too: the same fraction of the
  // weight (30 N each on Cheetah 3 = 7 % of its weight; a 3 kg robot weighs 29 N).
  c.stance_fz_min = ref.stance_fz_min * d.scale_mass;
  c.event.hold_press = ref.event.hold_press * d.scale_mass;
  c.p_BH = d.p_BH;
  // Foot PDs: stiffness by the heaviest, damping by the lightest foot direction (header).
  c.swing.gains.kp = ref.swing.gains.kp * d.scale_foot_max;
  c.swing.gains.kd = ref.swing.gains.kd * d.scale_foot_min;
  c.stance_damping = ref.stance_damping * d.scale_foot_min;
  c.swing.ff_mass = ref.swing.ff_mass * d.scale_leg_mass;
  c.swing.apex_height = ref.swing.apex_height * d.scale_length;
  c.swing.touchdown_depth = ref.swing.touchdown_depth * d.scale_length;
  c.event.hold_gains.kp = ref.event.hold_gains.kp * d.scale_foot_max;
  c.event.hold_gains.kd = ref.event.hold_gains.kd * d.scale_foot_min;
  cfg.command.body_height = d.body_height;
  cfg.fall_height = d.fall_height;
  cfg.plant.contact.stiffness = d.contact_stiffness;
  cfg.nominal_joints = d.nominal_joints;
  // The force model of the contact estimator (Table I: 40 N, 25 N^2 for Cheetah 3) in the
  // same fraction of the weight.
  const estimator::ForceModelParams fref;
  cfg.estimator.contact.force.mu_fc_N = fref.mu_fc_N * d.scale_mass;
  cfg.estimator.contact.force.var_fc_N2 = fref.var_fc_N2 * d.scale_mass * d.scale_mass;
  // The measured torque's noise, as the same fraction of the weight's torque (stand kp's law).
  cfg.plant.sensors.tau_noise_std = fm::SensorParams{}.tau_noise_std * d.scale_mass * d.scale_length;
  // The encoders the URDF states (robot_description.hpp, <footfall:encoder>); none: the default.
  cfg.plant.use_stated_encoder_counts(d.encoder_counts);
}

std::string encoder_counts_source(bool given, const fm::RobotDescription& robot) {
  if (given) return "scenario";
  return fm::stated_encoder_counts(robot) > 0 ? "urdf" : "default";
}

namespace {

// The hold derivation's constants (robot_defaults.hpp).
constexpr double kHoldBandwidthHz = 5.0;  // omega / 2 pi
constexpr double kHoldSagRad = 0.02;      // delta
constexpr double kHoldDamping = 1.0;      // zeta
constexpr double kHoldMaxOmegaH = 0.25;   // omega_j h at most (h: the sample period)
constexpr double kGravity = 9.81;         // [m/s^2]

// `v` empty: `fallback`; one value: every joint; else one per joint.
std::vector<double> per_joint(const std::vector<double>& v, const std::vector<double>& fallback,
                              const std::string& key) {
  if (v.empty()) return fallback;
  if (v.size() == 1) return std::vector<double>(fallback.size(), v[0]);
  if (v.size() != fallback.size())
    throw std::invalid_argument(key + ": expected 1 value or " + std::to_string(fallback.size()) +
                                " (one per extra joint), got " + std::to_string(v.size()));
  return v;
}

// The extra joints' effective inertias 1 / (M_x^-1)_jj, M_x their block of Simbody's mass
// matrix (rotors exact) at legs / q_extra, trunk level (robot_defaults.hpp).
Eigen::VectorXd effective_inertias(const fm::RobotDescription& robot,
                                   const control::JointVector& legs,
                                   const std::vector<double>& q_extra) {
  const fm::RobotModel model(robot);
  Eigen::VectorXd joints = Eigen::VectorXd::Zero(model.num_joints());
  joints.head<fm::kNumJoints>() = legs;
  for (std::size_t k = 0; k < q_extra.size(); ++k) joints[robot.extra_joints[k].joint] = q_extra[k];
  const Eigen::MatrixXd M =
      model.mass_matrix(model.make_q(Eigen::Quaterniond::Identity(), Vector3d::Zero(), joints));
  const Eigen::Index e0 = 6 + fm::kNumJoints;
  const auto ne = static_cast<Eigen::Index>(q_extra.size());
  return M.block(e0, e0, ne, ne).inverse().diagonal().cwiseInverse();
}

}  // namespace

std::vector<double> extra_joint_nominal(const fm::RobotDescription& robot,
                                        const ExtraJointSettings& settings) {
  return per_joint(settings.nominal, fm::default_extra_joint_pose(robot),
                   "robot.extra_joints.nominal");
}

control::JointHoldParams extra_joint_hold(const fm::RobotDescription& robot_in,
                                          const ExtraJointSettings& settings, double dt) {
  if (!(dt > 0)) throw std::invalid_argument("extra joint hold: the sample period must be > 0");
  control::JointHoldParams h;
  if (robot_in.extra_joints.empty()) return h;  // nothing to hold (no derivation to run)
  const fm::RobotDescription robot = fm::approximate_rotors(robot_in, fm::RotorModel::kArmature);
  const std::size_t n = robot.extra_joints.size();
  const std::vector<double> q_nom = extra_joint_nominal(robot, settings);
  control::JointVector legs = control::JointVector::Zero();
  try {
    legs = derive_geometry(robot_in, 0.7).nominal_joints;
  } catch (const std::exception&) {
    // The legs do not move the arm's axes (it hangs off the trunk): any pose will do.
  }
  const auto X = body_poses(robot, legs, q_nom);
  const Eigen::VectorXd I_eff = effective_inertias(robot_in, legs, q_nom);
  const Vector3d g(0, 0, -kGravity);
  h.q_nominal.resize(static_cast<Eigen::Index>(n));
  h.kp = h.kd = h.tau_ff = h.effort = h.q_nominal;
  for (std::size_t k = 0; k < n; ++k) {
    const int jb = robot.extra_joints[k].body;
    const fm::BodyDesc& bj = robot.bodies[static_cast<std::size_t>(jb)];
    const Vector3d a = X[static_cast<std::size_t>(jb)].linear() * bj.axis_J;
    const Vector3d o = X[static_cast<std::size_t>(jb)].translation();
    double m = 0;
    Vector3d mc = Vector3d::Zero();
    for (std::size_t i = 0; i < robot.bodies.size(); ++i) {
      int anc = static_cast<int>(i);
      while (anc > jb) anc = robot.bodies[static_cast<std::size_t>(anc)].parent;
      if (anc != jb) continue;  // not in the subtree of joint k
      const fm::BodyDesc& b = robot.bodies[i];
      const Vector3d r = X[i] * b.p_BCom - o;
      m += b.mass;
      mc += b.mass * r;
    }
    const Vector3d r_S = m > 0 ? Vector3d(mc / m) : Vector3d::Zero();
    // Gravity's moment about a: a . (r x m g) peaks at m |r_perp| |g_perp| over a turn (zero
    // for a vertical axis).
    const double G = m * (r_S - a.dot(r_S) * a).norm() * (g - a.dot(g) * a).norm();
    const double w = 2 * std::numbers::pi * kHoldBandwidthHz;
    const auto e = static_cast<Eigen::Index>(k);
    const double I = I_eff[e], w_max = kHoldMaxOmegaH / dt;
    h.names.push_back(robot.extra_joints[k].name);
    h.q_nominal[e] = q_nom[k];
    h.tau_ff[e] = -a.dot(mc.cross(g));
    h.kp[e] = std::min(std::max(w * w * I, G / kHoldSagRad), w_max * w_max * I);
    h.kd[e] = 2 * kHoldDamping * std::sqrt(h.kp[e] * I);
    h.effort[e] = bj.effort;
  }
  const std::vector<double> kp0(h.kp.data(), h.kp.data() + n), kd0(h.kd.data(), h.kd.data() + n);
  const std::vector<double> kp = per_joint(settings.kp, kp0, "robot.extra_joints.kp");
  const std::vector<double> kd = per_joint(settings.kd, kd0, "robot.extra_joints.kd");
  for (std::size_t k = 0; k < n; ++k) {
    h.kp[static_cast<Eigen::Index>(k)] = kp[k];
    h.kd[static_cast<Eigen::Index>(k)] = kd[k];
  }
  h.validate();
  return h;
}

Eigen::VectorXd standing_q(const fm::RobotModel& model, const control::JointVector& joints,
                           const fm::Terrain& terrain, double clearance,
                           const std::vector<double>& extra_joints) {
  Eigen::VectorXd all = Eigen::VectorXd::Zero(model.num_joints());
  all.head<fm::kNumJoints>() = joints;
  for (std::size_t k = 0; k < extra_joints.size(); ++k)
    all[fm::kNumJoints + static_cast<Eigen::Index>(k)] = extra_joints[k];
  return model.standing_q(all, terrain, clearance);
}

void count_limit_hits(const fm::RobotDescription& robot, const Eigen::VectorXd& joints, double t,
                      JointLimitHits& hits) {
  bool out = false;
  for (int leg = 0; leg < fm::kNumLegs; ++leg) {
    for (int r = 0; r < fm::kJointsPerLeg; ++r) {
      const fm::BodyDesc& b = robot.bodies[static_cast<std::size_t>((*robot.legs)[leg].body[r])];
      const double q = joints[3 * leg + r];
      const double excess = std::max(b.lower - q, q - b.upper);
      if (!(excess > 0)) continue;
      out = true;
      hits.max_excess = std::max(hits.max_excess, excess);
      if (hits.first_joint.empty()) {
        hits.first_joint = b.joint;
        hits.first_time = t;
      }
    }
  }
  hits.samples += out ? 1 : 0;
}

namespace {

// The extra joints and their hold (name, joint index in the plant, nominal, kp, kd, tau_ff,
// effort); the estimator and controller see them locked at the nominal pose.
std::string extra_joints_json(const fm::RobotDescription& robot, const ExtraJointSettings& set,
                              double dt) {
  std::string out = "[";
  if (robot.extra_joints.empty()) return out + "]";
  control::JointHoldParams h;
  try {
    h = extra_joint_hold(robot, set, dt);
  } catch (const std::exception& e) {
    return "{\"error\": " + quoted(e.what()) + "}";
  }
  for (std::size_t k = 0; k < robot.extra_joints.size(); ++k) {
    const auto e = static_cast<Eigen::Index>(k);
    out += std::string(k ? ", " : "") + "{\"joint\": " + quoted(robot.extra_joints[k].name) +
           ", \"index\": " + std::to_string(robot.extra_joints[k].joint) +
           ", \"nominal_rad\": " + json_number(h.q_nominal[e]) + ", \"kp\": " + json_number(h.kp[e]) +
           ", \"kd\": " + json_number(h.kd[e]) + ", \"tau_ff_N_m\": " + json_number(h.tau_ff[e]) +
           ", \"effort_N_m\": " + json_number(h.effort[e]) +
           ", \"estimator_model\": \"included\"}";
  }
  return out + "]";
}

}  // namespace

std::string robot_json(const fm::RobotDescription& robot, const SimulationConfig& cfg,
                       const JointLimitHits* hits) {
  RobotDefaults d;
  std::string derivation_error;
  try {
    d = derive_robot_defaults(robot);
  } catch (const std::exception& e) {
    derivation_error = e.what();
  }
  std::string legs = "[";
  for (int leg = 0; leg < fm::kNumLegs; ++leg) {
    const fm::LegDesc& l = (*robot.legs)[leg];
    std::string joints = "[";
    for (int r = 0; r < fm::kJointsPerLeg; ++r)
      joints += (r ? ", " : "") + quoted(robot.bodies[static_cast<std::size_t>(l.body[r])].joint);
    legs += std::string(leg ? ", " : "") + "{\"leg\": " + quoted(fm::kLegNames[leg]) +
            ", \"naming\": " + quoted(robot.leg_naming[leg]) + ", \"foot\": " +
            quoted(l.foot_link) + ", \"joints\": " + joints + "]" +
            ", \"knee_sign\": " + std::to_string(d.knee_sign[leg]) + "}";
  }
  legs += "]";
  std::string warnings = "[";
  for (std::size_t i = 0; i < robot.warnings.size(); ++i)
    warnings += (i ? ", " : "") + quoted(robot.warnings[i]);
  warnings += "]";
  std::string p_BH = "[";
  for (int leg = 0; leg < fm::kNumLegs; ++leg) p_BH += (leg ? ", " : "") + vec(cfg.controller.p_BH[leg]);
  p_BH += "]";
  const control::ControllerParams& c = cfg.controller;
  return "{\"name\": " + quoted(robot.name) + ", \"urdf\": " + quoted(robot.source) +
         ", \"total_mass_kg\": " + json_number(robot.total_mass()) + ", \"legs\": " + legs +
         ", \"extra_joints\": " + extra_joints_json(robot, cfg.extra_joints, cfg.dt) +
         ", \"warnings\": " + warnings +
         (hits ? ", \"joint_limits\": {\"samples\": " + std::to_string(hits->samples) +
                     ", \"first_joint\": " + quoted(hits->first_joint) +
                     ", \"first_time_s\": " + json_number(hits->first_time) +
                     ", \"max_excess_rad\": " + json_number(hits->max_excess) + "}"
               : std::string()) +
         (derivation_error.empty() ? "" : ", \"derivation_error\": " + quoted(derivation_error)) +
         ", \"derived\": {\"stance_fraction\": " + json_number(d.stance_fraction) +
         ", \"leg_length_m\": " + json_number(d.leg_length) + ", \"leg_mass_kg\": " + json_number(d.leg_mass) +
         ", \"hip_inertia_kg_m2\": " + json_number(d.hip_inertia) +
         ", \"foot_inertia_min_kg\": " + json_number(d.foot_inertia_min) +
         ", \"foot_inertia_max_kg\": " + json_number(d.foot_inertia_max) +
         ", \"nominal_joints_rad\": " + vec(d.nominal_joints) +
         ", \"body_height_m\": " + json_number(d.body_height) + ", \"fall_height_m\": " +
         json_number(d.fall_height) + ", \"p_BCom_m\": " + vec(d.p_BCom) + ", \"inertia_B_kg_m2\": " +
         vec(d.inertia_B) + ", \"stand_kp\": " + json_number(d.stand_kp) + ", \"stand_kd\": " +
         json_number(d.stand_kd) + ", \"contact_stiffness_N_m\": " + json_number(d.contact_stiffness) + "}" +
         ", \"used\": {\"nominal_joints_rad\": " + vec(cfg.nominal_joints) +
         ", \"body_height_m\": " + json_number(cfg.command.body_height) +
         ", \"fall_height_m\": " + json_number(cfg.fall_height) +
         ", \"balance_mass_kg\": " + json_number(c.balance.mass) +
         ", \"balance_inertia_B_kg_m2\": " + vec(c.balance.inertia_B) +
         ", \"balance_p_BCom_m\": " + vec(c.balance.p_BCom) +
         ", \"fz_min_N\": " + json_number(c.balance.fz_min) + ", \"fz_max_N\": " + json_number(c.balance.fz_max) +
         ", \"stance_fz_min_N\": " + json_number(c.stance_fz_min) +
         ", \"hold_press_N\": " + json_number(c.event.hold_press) +
         ", \"p_BH_m\": " + p_BH + ", \"swing_kp\": " + vec(c.swing.gains.kp) +
         ", \"swing_kd\": " + vec(c.swing.gains.kd) +
         ", \"stance_damping_N_s_m\": " + vec(c.stance_damping) + ", \"swing_ff_mass_kg\": " +
         json_number(c.swing.ff_mass) + ", \"apex_height_m\": " + json_number(c.swing.apex_height) +
         ", \"contact_stiffness_N_m\": " + json_number(cfg.plant.contact.stiffness) +
         ", \"force_model_mu_fc_N\": " + json_number(cfg.estimator.contact.force.mu_fc_N) +
         ", \"force_model_var_fc_N2\": " + json_number(cfg.estimator.contact.force.var_fc_N2) +
         ", \"torque_noise_N_m\": " + json_number(cfg.plant.sensors.tau_noise_std) +
         ", \"encoder_counts_per_motor_rev\": " +
         std::to_string(cfg.plant.sensors.encoder_counts_per_motor_rev) +
         ", \"encoder_counts_source\": " +
         quoted(encoder_counts_source(cfg.plant.encoder_counts_given, robot)) +
         ", \"atol_q\": " + json_number(cfg.plant.integrator.atol_q) + ", \"atol_u\": " +
         json_number(cfg.plant.integrator.atol_u) + "}}";
}

}  // namespace footfall::scenarios
