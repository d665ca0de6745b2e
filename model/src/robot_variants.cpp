// Descriptions derived from a description (robot_description.hpp): extra joints locked at a
// pose, a model mismatch applied, rotors approximated; and the description's mass queries.
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "urdf_detail.hpp"

namespace footfall::model {
namespace {

using urdf_detail::combine;
using urdf_detail::MassProps;
using urdf_detail::skew_sq;
using urdf_detail::transformed;

// Mass properties of a rotor in its carrier body's frame, averaged over the rotor angle (the
// mass distribution of the spinning rotor smeared around its axis): first moment projected on
// the axis line, inertia about the rotor origin averaged over a turn about the axis,
//   avg(R I R^T) = (a^T I a) a a^T + (tr I - a^T I a) / 2 (I3 - a a^T).
// For a balanced, axisymmetric rotor that is its mass properties at any angle.
MassProps rotor_in_carrier(const RotorDesc& r) {
  const Eigen::Vector3d& a = r.axis_R;
  const Eigen::Matrix3d I_o = r.I_Rcom + r.mass * skew_sq(r.p_RCom);  // about R's origin
  const double axial = a.dot(I_o * a);
  const Eigen::Matrix3d aa = a * a.transpose();
  const Eigen::Matrix3d I_avg =
      axial * aa + 0.5 * (I_o.trace() - axial) * (Eigen::Matrix3d::Identity() - aa);
  const Eigen::Vector3d c_R = a.dot(r.p_RCom) * a;  // averaged COM, in R
  MassProps mp;
  mp.m = r.mass;
  mp.c = r.X_PR * c_R;
  mp.I = r.X_PR.linear() * (I_avg - r.mass * skew_sq(c_R)) * r.X_PR.linear().transpose();
  return mp;
}

Eigen::Isometry3d joint_rotation(const BodyDesc& b, double q) {
  Eigen::Isometry3d R = Eigen::Isometry3d::Identity();
  R.linear() = Eigen::AngleAxisd(q, b.axis_J).toRotationMatrix();
  return R;
}

}  // namespace

std::vector<double> default_extra_joint_pose(const RobotDescription& robot) {
  std::vector<double> q;
  q.reserve(robot.extra_joints.size());
  for (const ExtraJointDesc& e : robot.extra_joints) {
    const BodyDesc& b = robot.bodies.at(static_cast<std::size_t>(e.body));
    q.push_back(std::min(std::max(0.0, b.lower), b.upper));
  }
  return q;
}

RobotDescription lock_extra_joints(const RobotDescription& robot,
                                   const std::vector<double>& q_extra) {
  if (q_extra.size() != robot.extra_joints.size())
    throw std::invalid_argument("lock_extra_joints: expected " +
                                std::to_string(robot.extra_joints.size()) + " angles, got " +
                                std::to_string(q_extra.size()));
  RobotDescription out = robot;
  if (robot.extra_joints.empty()) return out;
  const std::size_t n = robot.bodies.size();
  std::vector<bool> locked(n, false);
  std::vector<double> q(n, 0.0);
  for (std::size_t k = 0; k < q_extra.size(); ++k) {
    if (!std::isfinite(q_extra[k]))
      throw std::invalid_argument("lock_extra_joints: angle of joint '" +
                                  robot.extra_joints[k].name + "' is not finite");
    const auto b = static_cast<std::size_t>(robot.extra_joints[k].body);
    locked[b] = true;
    q[b] = q_extra[k];
  }
  // keep[i]: the kept body i is merged into; X_KB[i]: body i's frame in it. Parents come
  // before children in body order.
  std::vector<int> keep(n);
  std::vector<Eigen::Isometry3d> X_KB(n, Eigen::Isometry3d::Identity());
  for (std::size_t i = 0; i < n; ++i) {
    keep[i] = static_cast<int>(i);
    const BodyDesc& b = robot.bodies[i];
    if (!locked[i]) continue;
    const auto p = static_cast<std::size_t>(b.parent);
    keep[i] = keep[p];
    X_KB[i] = X_KB[p] * b.X_PJ * joint_rotation(b, q[i]);
    BodyDesc& k = out.bodies[static_cast<std::size_t>(keep[i])];
    MassProps mp{k.mass, k.p_BCom, k.I_Bcom};
    if (b.mass > 0) mp = combine(mp, transformed(MassProps{b.mass, b.p_BCom, b.I_Bcom}, X_KB[i]));
    if (const RotorDesc* r = b.rotor())
      mp = combine(mp, transformed(rotor_in_carrier(*r), X_KB[p]));
    k.mass = mp.m;
    k.p_BCom = mp.c;
    k.I_Bcom = mp.I;
  }
  // Drop the locked bodies; re-point the parents (a kept body's parent is never locked: only
  // the legs' bodies stay, and they hang off the trunk and each other).
  std::vector<int> index(n, -1);
  std::vector<BodyDesc> bodies;
  for (std::size_t i = 0; i < n; ++i) {
    if (locked[i]) continue;
    index[i] = static_cast<int>(bodies.size());
    bodies.push_back(out.bodies[i]);
  }
  for (BodyDesc& b : bodies) {
    if (b.parent < 0) continue;
    if (locked[static_cast<std::size_t>(b.parent)])
      throw std::logic_error("lock_extra_joints: a kept body hangs off a locked one");
    b.parent = index[static_cast<std::size_t>(b.parent)];
  }
  out.bodies = std::move(bodies);
  if (out.legs)
    for (LegDesc& l : *out.legs)
      for (int& b : l.body) b = index[static_cast<std::size_t>(b)];
  out.extra_joints.clear();
  return out;
}

double RotorDesc::spin_inertia() const {
  const Eigen::Vector3d r = p_RCom;  // COM relative to the axis line through R's origin
  return axis_R.dot((I_Rcom + mass * skew_sq(r)) * axis_R);
}

double RobotDescription::total_mass() const {
  double m = 0;
  for (const auto& b : bodies) {
    m += b.mass;
    if (const RotorDesc* r = b.rotor()) m += r->mass;
  }
  return m;
}

int RobotDescription::num_rotors() const {
  return static_cast<int>(std::count_if(bodies.begin(), bodies.end(),
                                        [](const BodyDesc& b) { return b.rotor() != nullptr; }));
}

Eigen::Vector3d RobotDescription::com_root() const {
  // Body poses in the root frame at q = 0 (revolute joints at zero: B = J).
  std::vector<Eigen::Isometry3d> X_RB(bodies.size(), Eigen::Isometry3d::Identity());
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < bodies.size(); ++i) {
    if (bodies[i].parent >= 0) X_RB[i] = X_RB[bodies[i].parent] * bodies[i].X_PJ;
    sum += bodies[i].mass * (X_RB[i] * bodies[i].p_BCom);
    if (const RotorDesc* r = bodies[i].rotor())  // carried by the parent, at rotor angle 0
      sum += r->mass * (X_RB[bodies[i].parent] * (r->X_PR * r->p_RCom));
  }
  const double m = total_mass();
  return m > 0 ? Eigen::Vector3d(sum / m) : Eigen::Vector3d::Zero();
}

int RobotDescription::num_revolute() const {
  return static_cast<int>(std::count_if(bodies.begin(), bodies.end(), [](const BodyDesc& b) {
    return b.type == JointType::kRevolute;
  }));
}

bool ModelMismatch::is_identity() const {
  return mass_scale == 1.0 && inertia_scale == 1.0 && com_offset_B.isZero(0) &&
         added_damping == 0.0 && added_friction == 0.0;
}

RobotDescription apply_mismatch(RobotDescription robot, const ModelMismatch& mm) {
  if (!(mm.mass_scale > 0) || !(mm.inertia_scale > 0))
    throw std::invalid_argument("model mismatch: mass_scale and inertia_scale must be > 0");
  if (!(mm.added_damping >= 0) || !(mm.added_friction >= 0))
    throw std::invalid_argument("model mismatch: added_damping and added_friction must be >= 0");
  for (auto& b : robot.bodies) {
    if (b.mass <= 0) continue;
    b.mass *= mm.mass_scale;
    b.I_Bcom *= mm.mass_scale * mm.inertia_scale;
    b.p_BCom += mm.com_offset_B;
    if (b.type == JointType::kRevolute) {
      b.damping += mm.added_damping;
      b.friction += mm.added_friction;
    }
    if (b.transmission && b.transmission->rotor) {
      RotorDesc& r = *b.transmission->rotor;
      r.mass *= mm.mass_scale;
      r.I_Rcom *= mm.mass_scale * mm.inertia_scale;
    }
  }
  return robot;
}

const char* rotor_model_name(RotorModel model) {
  switch (model) {
    case RotorModel::kExact: return "exact";
    case RotorModel::kArmature: return "armature";
    case RotorModel::kLumped: return "lumped";
  }
  return "?";
}

RobotDescription approximate_rotors(RobotDescription robot, RotorModel model) {
  if (model == RotorModel::kExact) return robot;
  for (BodyDesc& b : robot.bodies) {
    const RotorDesc* r = b.rotor();
    if (!r) continue;
    BodyDesc& carrier = robot.bodies.at(static_cast<std::size_t>(b.parent));
    const MassProps merged =
        combine(MassProps{carrier.mass, carrier.p_BCom, carrier.I_Bcom}, rotor_in_carrier(*r));
    carrier.mass = merged.m;
    carrier.p_BCom = merged.c;
    carrier.I_Bcom = merged.I;
    const double N = b.transmission->gear_ratio;
    if (model == RotorModel::kArmature) b.armature = N * N * r->spin_inertia();
    b.transmission->rotor.reset();
  }
  return robot;
}

}  // namespace footfall::model
