// Probabilistic contact models and their Kalman fusion (paper Section IV), and the
// hysteresis threshold on the fused probability (eq. 26).
//
// Models (all return a probability in [0, 1]; Table I gives the defaults):
//  phase  (after eq. 13): P(c | s_phi, phi) =
//           1/2 ( s_phi    [ erf((phi - mu_c0)/(sigma_c0 sqrt2)) + erf((mu_c1 - phi)/(sigma_c1 sqrt2)) ]
//               + sbar_phi [ 2 + erf((mu_cbar0 - phi)/(sigma_cbar0 sqrt2))
//                              + erf((phi - mu_cbar1)/(sigma_cbar1 sqrt2)) ] )
//         phi is the subphase in [0, 1] of the scheduled stance (s_phi = 1) or swing (s_phi = 0).
//         The erf sum is a probability only for ordered means (mu_c0 < mu_c1, mu_cbar0 <
//         mu_cbar1) and phi between them; beyond that, e.g. phi < mu_c0 with sigma_c0 <
//         sigma_c1, the stance branch goes negative. It is therefore clamped to [0, 1] (a
//         no-op for Table I's parameters and phi in [0, 1]).
//  height (eq. 20): P(c | p_z) = 1/2 [1 + erf((mu_zg - p_z) / (sigma_zg sqrt2))],  p_z = p_WF.z() [m]
//  force  (eq. 22): P(c | f_z) = 1/2 [1 + erf((f_z - mu_fc) / (sigma_fc sqrt2))],  f_z = f_W.z() [N]
//
// Fusion (eqs. 11-19, 24, 25), per leg, state x = P(c):
//   predict  x- = A x + B u = u (the phase model; A = 0, B = I),  Sigma- = A Sigma A^T + Sigma_w = Sigma_w
//   correct  K = Sigma- H^T (H Sigma- H^T + Sigma_v)^-1,  H = [I; I],  z = [z_height; z_force]
//            x+ = x- + K (z - H x-),  Sigma+ = (I - K H) Sigma-
// Eq. 17 is printed without the inverse; we implement the standard gain above. With A = 0
// nothing carries over between ticks (Sigma- = Sigma_w every tick), so the filter is a static
// fusion; with diagonal covariances the legs decouple and the update is, in closed form,
//   x+ = Sigma+ (u / s_w + z1 / s_v1 + z2 / s_v2),  Sigma+ = 1 / (1/s_w + 1/s_v1 + 1/s_v2),
// a convex combination of u, z1, z2 with constant weights. Since u, z1, z2 are in [0, 1],
// x+ is in [0, 1] mathematically; the result is clamped to [0, 1] only to remove round-off
// (never by more than a few ulps), so downstream code may rely on the range. No state is
// clamped between ticks because none is carried (A = 0).
// The tests check the closed form against hand values and the general 8 x 8 matrix form.
// When a leg's force estimate is flagged invalid (a near-singular leg Jacobian, foot_force.hpp)
// its force measurement is dropped (H = [I], z = z_height for that leg): x+ = Sigma+ (u / s_w +
// z1 / s_v1), Sigma+ = 1 / (1/s_w + 1/s_v1); the force model's value is still reported but
// does not enter P(c).
//
// Hysteresis (the paper's "hysteric threshold"): s_hat turns on when P(c) > on_level and off
// when P(c) <= off_level, otherwise it keeps its value. on_level == off_level is eq. 26 with
// a single threshold.
#pragma once

#include <array>

#include "footfall/estimator/state_io.hpp"

namespace footfall::estimator {

// Table I: means 0 / 1, variances 0.05 (dimensionless subphase).
struct PhaseModelParams {
  double mu_c0 = 0.0;      // stance: expected subphase of touchdown, [-1, 2]
  double var_c0 = 0.05;    // its variance, (0, 10]
  double mu_c1 = 1.0;      // stance: expected subphase of lift-off, [-1, 2]
  double var_c1 = 0.05;    // (0, 10]
  double mu_cbar0 = 0.0;   // swing: expected subphase of lift-off, [-1, 2]
  double var_cbar0 = 0.05; // (0, 10]
  double mu_cbar1 = 1.0;   // swing: expected subphase of touchdown, [-1, 2]
  double var_cbar1 = 0.05; // (0, 10]
};

struct HeightModelParams {
  double mu_zg_m = 0.0;    // mean ground height in World [m], [-100, 100]
  double var_zg_m2 = 0.1;  // ground height variance ("roughness") [m^2], (0, 100]
};

struct ForceModelParams {
  double mu_fc_N = 40.0;   // mean vertical force at contact initiation [N], [-1e5, 1e5]
  double var_fc_N2 = 25.0; // its variance [N^2], (0, 1e8]
};

// Diagonal entries of the covariance matrices (each is this value times I_4), tuned values
// from Section V-A. Each in (0, 1e6].
struct FusionParams {
  double var_w = 0.998;    // Sigma_w: trust in the phase model (process noise)
  double var_v1 = 0.841;   // Sigma_v1: height measurement
  double var_v2 = 0.930;   // Sigma_v2: force measurement
};

struct ContactModelParams {
  PhaseModelParams phase;
  HeightModelParams height;
  ForceModelParams force;
  FusionParams fusion;
};

void validate(const ContactModelParams& params);

// Direct evaluations of the three models (no validation; for tests and tools).
double phase_contact_probability(bool s_phi, double phi, const PhaseModelParams& params);
double height_contact_probability(double p_z_m, const HeightModelParams& params);
double force_contact_probability(double f_z_N, const ForceModelParams& params);

struct LegContactProbabilities {
  double phase = 0.0;   // u: P(c | s_phi, phi)
  double height = 0.0;  // z1: P(c | p_z)
  double force = 0.0;   // z2: P(c | f_z)
  double fused = 0.0;   // x+: P(c), in [0, 1]
};

// Stateless (A = 0): holds the validated parameters and the precomputed constants.
class ContactFusion {
 public:
  explicit ContactFusion(const ContactModelParams& params = {});

  // All three models and the fusion for one leg; force_valid = false drops the force
  // measurement from the fusion (`force` is still evaluated and returned).
  LegContactProbabilities evaluate(bool s_phi, double phi, double p_z_m, double f_z_N,
                                   bool force_valid = true) const;
  // The Kalman correction alone (closed form), clamped to [0, 1].
  double fuse(double u, double z_height, double z_force) const;
  // The correction with the phase prior and the height measurement only, clamped to [0, 1].
  double fuse_without_force(double u, double z_height) const;

  double posterior_variance() const { return var_post_; }  // Sigma+ (per leg)
  // Weights of u, z1, z2 in x+ (they sum to 1).
  double weight_phase() const { return w_u_; }
  double weight_height() const { return w_z1_; }
  double weight_force() const { return w_z2_; }
  const ContactModelParams& params() const { return params_; }

 private:
  ContactModelParams params_;
  // 1 / (sigma sqrt 2) for each erf argument.
  double k_c0_, k_c1_, k_cbar0_, k_cbar1_, k_zg_, k_fc_;
  double var_post_, w_u_, w_z1_, w_z2_;
  double var_post_nf_, w_u_nf_, w_z1_nf_;  // without the force measurement
};

// The paper does not give its threshold; the defaults are ours. With the default models an
// early touchdown late in swing (phase prior ~0.2) fuses to at most ~0.57 with full force,
// so on_level much above 0.5 would miss early contacts.
struct HysteresisParams {
  // s_hat turns on when P(c) > on_level: (0, 1). 0.5 is even odds.
  double on_level = 0.5;
  // s_hat turns off when P(c) <= off_level: [0, on_level]. The 0.1 band is about 4 N of
  // vertical force at the default models.
  double off_level = 0.4;
};

void validate(const HysteresisParams& params);

class Hysteresis {
 public:
  explicit Hysteresis(const HysteresisParams& params = {}, bool initial_state = false);
  bool update(double p_contact);
  bool state() const { return state_; }
  void set_state(bool s) { state_ = s; }
  const HysteresisParams& params() const { return params_; }

  void save_state(StateWriter& out) const { out.put_bool(state_); }
  void load_state(StateReader& in) { state_ = in.get_bool(); }

 private:
  HysteresisParams params_;
  bool state_ = false;
};

}  // namespace footfall::estimator
