#include "footfall/model/contact.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace footfall::model {
namespace {

[[noreturn]] void bad_param(std::string_view what, double got) {
  std::ostringstream msg;
  msg.precision(17);
  msg << "ContactParams: " << what << ", got " << got;
  throw std::invalid_argument(msg.str());
}

// Distance of the sphere centre from the terrain's tangent plane at the point below it.
double centre_plane_distance(const TerrainSample& ground, const Eigen::Vector3d& p_WS) {
  return (p_WS.z() - ground.height) * ground.normal().z();
}

}  // namespace

void ContactParams::validate() const {
  const auto positive = [](std::string_view name, double v) {
    if (!std::isfinite(v) || !(v > 0.0))
      bad_param(std::string(name) + " must be finite and > 0", v);
  };
  const auto non_negative = [](std::string_view name, double v) {
    if (!std::isfinite(v) || v < 0.0) bad_param(std::string(name) + " must be finite and >= 0", v);
  };
  positive("stiffness [N/m]", stiffness);
  non_negative("dissipation [s/m]", dissipation);
  non_negative("friction_coefficient", friction_coefficient);
  positive("slip_velocity [m/s]", slip_velocity);
  positive("foot_radius [m]", foot_radius);
}

double foot_signed_distance(const Terrain& terrain, const Eigen::Vector3d& p_WS, double radius) {
  return centre_plane_distance(terrain.sample(p_WS.x(), p_WS.y()), p_WS) - radius;
}

FootContact compute_foot_contact(const Terrain& terrain, const Eigen::Vector3d& p_WS,
                                 const Eigen::Vector3d& v_WS, const Eigen::Vector3d& w_WB,
                                 const ContactParams& params) {
  const TerrainSample ground = terrain.sample(p_WS.x(), p_WS.y());
  const Eigen::Vector3d n = ground.normal();
  const double centre_distance = centre_plane_distance(ground, p_WS);

  FootContact c;
  c.normal = n;
  c.signed_distance = centre_distance - params.foot_radius;
  c.p_WC = p_WS - centre_distance * n;
  // Material point of the foot body at C; rotation adds only a tangential part (r_SC || n).
  const Eigen::Vector3d v_WC = v_WS + w_WB.cross(c.p_WC - p_WS);
  const double v_n = n.dot(v_WC);
  c.penetration_rate = -v_n;
  c.v_slip_W = v_WC - v_n * n;
  if (!(c.signed_distance < 0.0)) return c;  // separated or just touching: no force
  // The tangent plane under the centre extends without bound; on a steep, short riser (a
  // smoothed step edge) it would reach far above the real ground and stop a foot passing
  // over the edge. The sphere cannot touch ground lower than its lowest point: compare with
  // the highest terrain under its footprint. On any plane this bound is never the tighter
  // one near contact ((1 - sin a) / cos a <= 1), so slopes stay exact.
  const double r = params.foot_radius;
  double h_max = ground.height;
  for (const auto& [dx, dy] : {std::pair{r, 0.0}, {-r, 0.0}, {0.0, r}, {0.0, -r}})
    h_max = std::max(h_max, terrain.height(p_WS.x() + dx, p_WS.y() + dy));
  const double footprint_gap = p_WS.z() - r - h_max;
  if (footprint_gap > c.signed_distance) {
    c.signed_distance = footprint_gap;
    if (!(c.signed_distance < 0.0)) return c;
  }

  c.in_contact = true;
  c.penetration = -c.signed_distance;
  const double d = c.penetration;
  // Damping scaled by penetration keeps the force continuous at touchdown; clip: never pull.
  c.normal_force =
      std::max(0.0, params.stiffness * d * (1.0 + params.dissipation * c.penetration_rate));
  const double v_eps = params.slip_velocity;
  const Eigen::Vector3d f_t = (-params.friction_coefficient * c.normal_force /
                               std::sqrt(c.v_slip_W.squaredNorm() + v_eps * v_eps)) *
                              c.v_slip_W;
  c.f_W = c.normal_force * n + f_t;
  return c;
}

bool foot_contact_derivatives(const Terrain& terrain, const Eigen::Vector3d& p_WS,
                              const Eigen::Vector3d& v_WS, const Eigen::Vector3d& w_WB,
                              const ContactParams& params, Eigen::Matrix3d& K_p,
                              Eigen::Matrix3d& K_v) {
  K_p.setZero();
  K_v.setZero();
  const FootContact c = compute_foot_contact(terrain, p_WS, v_WS, w_WB, params);
  if (!c.in_contact) return false;
  const Eigen::Vector3d& n = c.normal;
  // Which bound set the gap: the tangent plane (gradient n) or the footprint cap (e_z).
  const double plane_gap = centre_plane_distance(terrain.sample(p_WS.x(), p_WS.y()), p_WS) -
                           params.foot_radius;
  const Eigen::Vector3d e = c.signed_distance > plane_gap ? Eigen::Vector3d::UnitZ() : n;
  const double k = params.stiffness, cd = params.dissipation, d = c.penetration;
  if (!(k * d * (1.0 + cd * c.penetration_rate) > 0.0)) return true;  // clipped: f_n = 0
  const Eigen::Vector3d grad_p = -k * (1.0 + cd * c.penetration_rate) * e;
  const Eigen::Vector3d grad_v = -k * cd * d * n;
  const Eigen::Vector3d& v_t = c.v_slip_W;
  const double v_eps = params.slip_velocity;
  const double s = std::sqrt(v_t.squaredNorm() + v_eps * v_eps);
  const double mu = params.friction_coefficient;
  const Eigen::Matrix3d T = Eigen::Matrix3d::Identity() - n * n.transpose();
  const Eigen::Matrix3d dir = (Eigen::Matrix3d::Identity() / s -
                               v_t * v_t.transpose() / (s * s * s)) * T;
  K_p = n * grad_p.transpose() - (mu / s) * v_t * grad_p.transpose();
  K_v = n * grad_v.transpose() - (mu / s) * v_t * grad_v.transpose() - mu * c.normal_force * dir;
  return true;
}

FootContact compute_foot_contact(const Terrain& terrain, const Eigen::Vector3d& p_WS,
                                 const Eigen::Vector3d& v_WS, const ContactParams& params) {
  return compute_foot_contact(terrain, p_WS, v_WS, Eigen::Vector3d::Zero(), params);
}

// ---------------------------------------------------------------------------------------------

void BallRunConfig::validate() const {
  const auto fail = [](std::string_view what, double got) {
    std::ostringstream msg;
    msg.precision(17);
    msg << "BallRunConfig: " << what << ", got " << got;
    throw std::invalid_argument(msg.str());
  };
  if (!std::isfinite(mass) || !(mass > 0.0)) fail("mass must be finite and > 0 [kg]", mass);
  if (!std::isfinite(gravity) || gravity < 0.0) fail("gravity must be finite and >= 0", gravity);
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(p_WS0[i])) fail("p_WS0 must be finite", p_WS0[i]);
    if (!std::isfinite(v_WS0[i])) fail("v_WS0 must be finite", v_WS0[i]);
    if (!std::isfinite(w_WB0[i])) fail("w_WB0 must be finite", w_WB0[i]);
  }
  if (!std::isfinite(duration) || !(duration > 0.0))
    fail("duration must be finite and > 0", duration);
  if (!std::isfinite(sample_interval) || !(sample_interval > 0.0))
    fail("sample_interval must be finite and > 0", sample_interval);
  if (!std::isfinite(accuracy) || !(accuracy > 0.0))
    fail("accuracy must be finite and > 0", accuracy);
}

}  // namespace footfall::model
