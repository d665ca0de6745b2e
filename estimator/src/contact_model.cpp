#include "footfall/estimator/contact_model.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "validate.hpp"

namespace footfall::estimator {
namespace {

double inv_sigma_sqrt2(double variance) { return 1.0 / std::sqrt(2.0 * variance); }

double phase_probability(bool s_phi, double phi, double mu_c0, double k_c0, double mu_c1,
                         double k_c1, double mu_cbar0, double k_cbar0, double mu_cbar1,
                         double k_cbar1) {
  // Only the active branch is evaluated: s_phi and sbar_phi are 0/1 switches. The erf sum
  // is a probability only for ordered means and phi between them; otherwise the stance
  // branch can dip below 0 (phi < mu_c0 with sigma_c0 < sigma_c1) and the swing branch can
  // exceed 1 (mu_cbar0 > mu_cbar1), hence the clamp.
  const double p =
      s_phi ? 0.5 * (std::erf((phi - mu_c0) * k_c0) + std::erf((mu_c1 - phi) * k_c1))
            : 0.5 * (2.0 + std::erf((mu_cbar0 - phi) * k_cbar0) +
                     std::erf((phi - mu_cbar1) * k_cbar1));
  return std::clamp(p, 0.0, 1.0);
}

}  // namespace

void validate(const ContactModelParams& params) {
  EstimatorParams e;
  e.contact = params;
  detail::check_group(e, ParamGroup::kContact);
}

double phase_contact_probability(bool s_phi, double phi, const PhaseModelParams& p) {
  return phase_probability(s_phi, phi, p.mu_c0, inv_sigma_sqrt2(p.var_c0), p.mu_c1,
                           inv_sigma_sqrt2(p.var_c1), p.mu_cbar0, inv_sigma_sqrt2(p.var_cbar0),
                           p.mu_cbar1, inv_sigma_sqrt2(p.var_cbar1));
}

double height_contact_probability(double p_z_m, const HeightModelParams& p) {
  return 0.5 * (1.0 + std::erf((p.mu_zg_m - p_z_m) * inv_sigma_sqrt2(p.var_zg_m2)));
}

double force_contact_probability(double f_z_N, const ForceModelParams& p) {
  return 0.5 * (1.0 + std::erf((f_z_N - p.mu_fc_N) * inv_sigma_sqrt2(p.var_fc_N2)));
}

ContactFusion::ContactFusion(const ContactModelParams& params) : params_(params) {
  validate(params);
  const auto& ph = params.phase;
  k_c0_ = inv_sigma_sqrt2(ph.var_c0);
  k_c1_ = inv_sigma_sqrt2(ph.var_c1);
  k_cbar0_ = inv_sigma_sqrt2(ph.var_cbar0);
  k_cbar1_ = inv_sigma_sqrt2(ph.var_cbar1);
  k_zg_ = inv_sigma_sqrt2(params.height.var_zg_m2);
  k_fc_ = inv_sigma_sqrt2(params.force.var_fc_N2);
  const auto& f = params.fusion;
  var_post_ = 1.0 / (1.0 / f.var_w + 1.0 / f.var_v1 + 1.0 / f.var_v2);
  w_u_ = var_post_ / f.var_w;
  w_z1_ = var_post_ / f.var_v1;
  w_z2_ = var_post_ / f.var_v2;
  // Without the force measurement (H = [I], z = z_height): the same closed form over u, z1.
  var_post_nf_ = 1.0 / (1.0 / f.var_w + 1.0 / f.var_v1);
  w_u_nf_ = var_post_nf_ / f.var_w;
  w_z1_nf_ = var_post_nf_ / f.var_v1;
}

double ContactFusion::fuse_without_force(double u, double z_height) const {
  return std::clamp(w_u_nf_ * u + w_z1_nf_ * z_height, 0.0, 1.0);
}

double ContactFusion::fuse(double u, double z_height, double z_force) const {
  return std::clamp(w_u_ * u + w_z1_ * z_height + w_z2_ * z_force, 0.0, 1.0);
}

LegContactProbabilities ContactFusion::evaluate(bool s_phi, double phi, double p_z_m,
                                                double f_z_N, bool force_valid) const {
  const auto& ph = params_.phase;
  LegContactProbabilities out;
  out.phase = phase_probability(s_phi, phi, ph.mu_c0, k_c0_, ph.mu_c1, k_c1_, ph.mu_cbar0,
                                k_cbar0_, ph.mu_cbar1, k_cbar1_);
  out.height = 0.5 * (1.0 + std::erf((params_.height.mu_zg_m - p_z_m) * k_zg_));
  out.force = 0.5 * (1.0 + std::erf((f_z_N - params_.force.mu_fc_N) * k_fc_));
  out.fused = force_valid ? fuse(out.phase, out.height, out.force)
                          : fuse_without_force(out.phase, out.height);
  return out;
}

void validate(const HysteresisParams& params) {
  EstimatorParams e;
  e.hysteresis = params;
  detail::check_group(e, ParamGroup::kHysteresis);
}

Hysteresis::Hysteresis(const HysteresisParams& params, bool initial_state)
    : params_(params), state_(initial_state) {
  validate(params);
}

bool Hysteresis::update(double p_contact) {
  if (p_contact > params_.on_level) {
    state_ = true;
  } else if (p_contact <= params_.off_level) {
    state_ = false;
  }
  return state_;
}

}  // namespace footfall::estimator
