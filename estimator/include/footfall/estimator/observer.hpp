// Generalized-momentum disturbance observers (paper Section III), three discretizations.
//
// Sample convention (all three kinds). Sample k is taken at t_k; dt = t_k - t_{k-1} is fixed.
//   p_k    = M(q_k) u_k                          momentum at sample k
//   Stau_k = S^T tau that ACTED OVER (t_{k-1}, t_k]  (the torque commanded at t_{k-1} and held)
//   CTu_k, g_k evaluated at sample k
//   x_k    = Stau_k + CTu_k - g_k
// With Mdot = C + C^T, pdot = S^T tau + C^T u - g + tau_d, so over one interval
//   (p_k - p_{k-1}) / dt = x_k + d_k                                                    (*)
// defines the sampled disturbance d_k (exact when x is constant over the interval; otherwise
// the rectangle rule on the newest sample, as in the paper's eq. 8, which uses udot_{k+1}).
//
// "discrete" (eq. 10). Filter d with y_k = gamma y_{k-1} + (1 - gamma) d_k (eq. 4, impulse
// response (1 - gamma) gamma^k, eq. 5). Summation by parts over j = 1..k of
// gamma^(k-j) (p_j - p_{j-1}) gives p_k / gamma - ((1 - gamma) / gamma) sum_j gamma^(k-j) p_j
// - gamma^(k-1) p_0, hence
//   tau_d_k = beta p_k - w_k,  w_k = gamma w_{k-1} + (1 - gamma) (beta p_k + x_k),
//   beta = (1 - gamma) / (gamma dt).
// Our derivation AGREES with the printed beta = (1 - gamma) gamma^-1 / dt, provided (a) the
// low-pass includes the current input (w_k uses x_k, not x_{k-1}) and (b) the torque over the
// last interval is paired with the newest momentum sample, as in (*). The p_0 term is absorbed
// by starting at w_0 = beta p_0 (tau_d_0 = 0). Equivalent recursion, checked to round-off by
// the tests: tau_d_k = gamma tau_d_{k-1} + (1 - gamma) [(p_k - p_{k-1}) / dt - x_k], i.e. the
// discrete observer IS the first-order filter of the sampled disturbance.
//
// "continuous" (eq. 3 run in discrete time, the paper's comparator): the same low-pass (pole
// gamma = exp(-lambda dt), gain 1 - gamma) with the continuous feed-forward lambda instead of
// beta. Then tau_d_k = gamma tau_d_{k-1} + (1 - gamma) [kappa (p_k - p_{k-1}) / dt - x_k] with
// kappa = gamma lambda dt / (1 - gamma) ~ 1 - lambda dt / 2 (0.954 at 15 Hz, 1 kHz): the
// momentum increment is under-weighted, and ~4.6 % of the filtered pdot shows up as a
// fictitious disturbance whenever the momentum changes fast (swing).
//
// "integral" (De Luca's residual, the integral form above eq. 2, forward Euler):
//   r_k = lambda (p_k - p_0 - I_k),  I_k = I_{k-1} + dt (x_k + r_{k-1}).
// Then r_k = (1 - lambda dt) r_{k-1} + lambda dt d_k exactly: the discrete structure with the
// Euler pole 1 - lambda dt (0.906) instead of gamma (0.910). Needs lambda dt < 1. (Forward Euler
// applied to the w-form of eq. 2 instead would scale the momentum increment by 1 - lambda dt,
// a worse error than "continuous"; p enters the residual form directly, so it does not.)
//
// Cutoff: lambda [rad/s] = 2 pi f_c, f_c in Hz (default 15 Hz as in the paper); the discrete
// pole is gamma = exp(-lambda dt).
//
// Gaps (missed samples, e.g. a sensor dropout): the recursions above need the momentum of the
// previous sample and the torque over the one interval in between. bridge() instead takes a
// sample that comes m > 1 intervals (h = m dt) after the last one: the sampled disturbance
// over the gap is d = (p_k - p_last) / h - (x_last + x_k) / 2 (the generalized force over the
// gap by the trapezoid rule: exact if d is constant and x linear over the gap), and the filter
// advances by the gap's pole, tau_d = pole^m tau_d + (1 - pole^m) d, the first-order filter's
// exact response over m intervals of constant input. Then the state is re-anchored at p_k
// (resync) so the next update() continues the recursion from there. p_last is recovered from
// the state (discrete/continuous: (w + tau_d) / k; integral: p_0 + I + tau_d / lambda); x_last
// is kept. Without it, the momentum change over the whole gap would be read as one interval's:
// a transient of about (1 - pole) (m - 1) x. Measured on replayed trot inputs (scenarios/
// README.md, "Faults"), the bridge leaves a smaller force error after a gap than holding
// tau_d or ignoring the gap, for gaps of 1 to 100 samples.
// resync(p_k) alone re-anchors and HOLDS tau_d (no information used from the gap).
#pragma once

#include <Eigen/Core>
#include <string_view>

#include "footfall/estimator/state_io.hpp"

namespace footfall::estimator {

enum class ObserverKind : int { kContinuous = 0, kDiscrete = 1, kIntegral = 2 };
inline constexpr int kNumObserverKinds = 3;

// "continuous" | "discrete" | "integral"; anything else throws std::invalid_argument.
ObserverKind observer_kind_from_name(std::string_view name);
std::string_view observer_kind_name(ObserverKind kind);

// lambda [rad/s] = 2 pi f_c [Hz].
double cutoff_hz_to_lambda(double cutoff_hz);

struct ObserverParams {
  ObserverKind kind = ObserverKind::kDiscrete;
  // Cutoff f_c [Hz]. continuous, discrete: 0 < f_c < 0.5 / dt (Nyquist).
  // integral: 0 < f_c < 1 / (2 pi dt) (Euler pole 1 - lambda dt must stay positive).
  double cutoff_hz = 15.0;
  double dt = 1e-3;  // sample period [s], 0 < dt <= 1
};

// Throws std::invalid_argument naming the parameter and value if out of range.
void validate(const ObserverParams& params);

// One observer over nu generalized velocities. Value type: a copy is a full snapshot.
// update() does not allocate.
class MomentumObserver {
 public:
  MomentumObserver(const ObserverParams& params, int nu);

  // One sample (see the convention above); all vectors have size nu (checked by assert
  // only: the Estimator checks sizes before calling). The first call after construction or
  // reset() only initializes and returns tau_d = 0.
  const Eigen::VectorXd& update(const Eigen::Ref<const Eigen::VectorXd>& p,
                                const Eigen::Ref<const Eigen::VectorXd>& CTu,
                                const Eigen::Ref<const Eigen::VectorXd>& g,
                                const Eigen::Ref<const Eigen::VectorXd>& Stau);
  void reset();
  // A sample `intervals` (>= 1) sample periods after the previous one (see "Gaps" above);
  // intervals == 1 is update(). Before the first sample it is the first sample. No allocation.
  const Eigen::VectorXd& bridge(const Eigen::Ref<const Eigen::VectorXd>& p,
                                const Eigen::Ref<const Eigen::VectorXd>& CTu,
                                const Eigen::Ref<const Eigen::VectorXd>& g,
                                const Eigen::Ref<const Eigen::VectorXd>& Stau, int intervals);
  // Re-anchor at momentum p, holding tau_d (see above). Before the first sample it is the
  // first sample (initialization). No allocation.
  void resync(const Eigen::Ref<const Eigen::VectorXd>& p);

  const Eigen::VectorXd& tau_d() const { return tau_d_; }  // disturbance estimate (nu)
  bool initialized() const { return initialized_; }
  int nu() const { return static_cast<int>(tau_d_.size()); }
  const ObserverParams& params() const { return params_; }
  double lambda() const { return lambda_; }  // 2 pi f_c [rad/s]
  double gamma() const { return gamma_; }    // exp(-lambda dt)
  double beta() const { return beta_; }      // (1 - gamma) / (gamma dt) [1/s]
  // The pole of the equivalent first-order filter of d_k: gamma, or 1 - lambda dt (integral).
  double pole() const;

  void save_state(StateWriter& out) const;
  void load_state(StateReader& in);

  // A restore point of what update(), bridge(), resync() and reset() change (the five state
  // vectors and the flag; not the parameters): undo_to() makes this observer bit-identical to
  // the moment of mark(). No allocation once a Mark has been used.
  struct Mark {
    Eigen::VectorXd x;  // tau_d, w, p0, integral, x_last (5 nu)
    bool initialized = false;
  };
  void mark(Mark& m) const;
  void undo_to(const Mark& m);  // m from this observer (or one of the same nu)

 private:
  ObserverParams params_;
  double lambda_ = 0.0;
  double gamma_ = 0.0;
  double beta_ = 0.0;
  double feedforward_ = 0.0;  // beta (discrete) or lambda (continuous)
  bool initialized_ = false;
  Eigen::VectorXd tau_d_;     // estimate at the last sample                    (nu)
  Eigen::VectorXd w_;         // continuous/discrete: low-pass state            (nu)
  Eigen::VectorXd p0_;        // integral: momentum at the first sample         (nu)
  Eigen::VectorXd integral_;  // integral: I_k                                  (nu)
  Eigen::VectorXd x_last_;    // x = S^T tau + C^T u - g of the last sample     (nu)
};

}  // namespace footfall::estimator
