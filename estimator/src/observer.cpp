#include "footfall/estimator/observer.hpp"

#include <cassert>
#include <cmath>
#include <cstring>
#include <numbers>
#include <stdexcept>
#include <string>

#include "validate.hpp"

namespace footfall::estimator {

ObserverKind observer_kind_from_name(std::string_view name) {
  if (name == "continuous") return ObserverKind::kContinuous;
  if (name == "discrete") return ObserverKind::kDiscrete;
  if (name == "integral") return ObserverKind::kIntegral;
  throw std::invalid_argument("footfall::estimator: unknown observer \"" + std::string(name) +
                              "\": must be continuous, discrete or integral");
}

std::string_view observer_kind_name(ObserverKind kind) {
  switch (kind) {
    case ObserverKind::kContinuous: return "continuous";
    case ObserverKind::kDiscrete: return "discrete";
    case ObserverKind::kIntegral: return "integral";
  }
  return "unknown";
}

double cutoff_hz_to_lambda(double cutoff_hz) { return 2.0 * std::numbers::pi * cutoff_hz; }

void validate(const ObserverParams& params) {
  EstimatorParams e;
  e.observer = params;
  detail::check_group(e, ParamGroup::kObserver);
}

MomentumObserver::MomentumObserver(const ObserverParams& params, int nu) : params_(params) {
  validate(params);
  detail::require(nu >= 1 && nu <= 100000, "observer nu", nu, "in [1, 100000]");
  lambda_ = cutoff_hz_to_lambda(params.cutoff_hz);
  gamma_ = std::exp(-lambda_ * params.dt);
  beta_ = (1.0 - gamma_) / (gamma_ * params.dt);
  feedforward_ = params.kind == ObserverKind::kDiscrete ? beta_ : lambda_;
  tau_d_ = Eigen::VectorXd::Zero(nu);
  w_ = Eigen::VectorXd::Zero(nu);
  p0_ = Eigen::VectorXd::Zero(nu);
  integral_ = Eigen::VectorXd::Zero(nu);
  x_last_ = Eigen::VectorXd::Zero(nu);
}

double MomentumObserver::pole() const {
  return params_.kind == ObserverKind::kIntegral ? 1.0 - lambda_ * params_.dt : gamma_;
}

void MomentumObserver::reset() {
  initialized_ = false;
  tau_d_.setZero();
  w_.setZero();
  p0_.setZero();
  integral_.setZero();
  x_last_.setZero();
}

const Eigen::VectorXd& MomentumObserver::update(const Eigen::Ref<const Eigen::VectorXd>& p,
                                                const Eigen::Ref<const Eigen::VectorXd>& CTu,
                                                const Eigen::Ref<const Eigen::VectorXd>& g,
                                                const Eigen::Ref<const Eigen::VectorXd>& Stau) {
  assert(p.size() == tau_d_.size() && CTu.size() == tau_d_.size() &&
         g.size() == tau_d_.size() && Stau.size() == tau_d_.size());
  if (params_.kind == ObserverKind::kIntegral) {
    if (!initialized_) {
      p0_ = p;
      integral_.setZero();
      tau_d_.setZero();
    } else {
      // Forward Euler: the feedback term uses the previous residual.
      integral_ += params_.dt * (Stau + CTu - g + tau_d_);
      tau_d_ = lambda_ * (p - p0_ - integral_);
    }
  } else {
    const double k = feedforward_;
    if (!initialized_) {
      w_ = k * p;  // tau_d_0 = 0 (absorbs the p_0 term of the summation by parts)
    } else {
      w_ = gamma_ * w_ + (1.0 - gamma_) * (k * p + Stau + CTu - g);
    }
    tau_d_ = k * p - w_;
  }
  x_last_ = Stau + CTu - g;
  initialized_ = true;
  return tau_d_;
}

const Eigen::VectorXd& MomentumObserver::bridge(const Eigen::Ref<const Eigen::VectorXd>& p,
                                                const Eigen::Ref<const Eigen::VectorXd>& CTu,
                                                const Eigen::Ref<const Eigen::VectorXd>& g,
                                                const Eigen::Ref<const Eigen::VectorXd>& Stau,
                                                int intervals) {
  assert(p.size() == tau_d_.size() && CTu.size() == tau_d_.size() &&
         g.size() == tau_d_.size() && Stau.size() == tau_d_.size());
  if (!initialized_ || intervals <= 1) return update(p, CTu, g, Stau);
  const double h = intervals * params_.dt;
  const double a = std::pow(pole(), intervals);
  const bool integral = params_.kind == ObserverKind::kIntegral;
  for (Eigen::Index i = 0; i < tau_d_.size(); ++i) {
    const double p_last =
        integral ? p0_[i] + integral_[i] + tau_d_[i] / lambda_ : (w_[i] + tau_d_[i]) / feedforward_;
    const double x = Stau[i] + CTu[i] - g[i];
    const double d = (p[i] - p_last) / h - 0.5 * (x + x_last_[i]);
    tau_d_[i] = a * tau_d_[i] + (1.0 - a) * d;
  }
  resync(p);
  x_last_ = Stau + CTu - g;
  return tau_d_;
}

void MomentumObserver::resync(const Eigen::Ref<const Eigen::VectorXd>& p) {
  assert(p.size() == tau_d_.size());
  if (!initialized_) {
    // Nothing to hold yet: the same as a first sample.
    if (params_.kind == ObserverKind::kIntegral) {
      p0_ = p;
      integral_.setZero();
    } else {
      w_ = feedforward_ * p;
    }
    tau_d_.setZero();
    initialized_ = true;
    return;
  }
  if (params_.kind == ObserverKind::kIntegral) {
    integral_ = p - p0_ - tau_d_ / lambda_;  // lambda (p - p0 - I) = tau_d
  } else {
    w_ = feedforward_ * p - tau_d_;  // k p - w = tau_d
  }
}

void MomentumObserver::save_state(StateWriter& out) const {
  out.put_bool(initialized_);
  out.put_vector(tau_d_);
  out.put_vector(w_);
  out.put_vector(p0_);
  out.put_vector(integral_);
  out.put_vector(x_last_);
}

void MomentumObserver::mark(Mark& m) const {
  const std::size_t n = static_cast<std::size_t>(tau_d_.size());
  m.x.resize(static_cast<Eigen::Index>(5 * n));  // a no-op once sized
  double* x = m.x.data();
  for (const Eigen::VectorXd* v : {&tau_d_, &w_, &p0_, &integral_, &x_last_}) {
    std::memcpy(x, v->data(), n * sizeof(double));
    x += n;
  }
  m.initialized = initialized_;
}

void MomentumObserver::undo_to(const Mark& m) {
  const std::size_t n = static_cast<std::size_t>(tau_d_.size());
  assert(static_cast<std::size_t>(m.x.size()) == 5 * n);
  const double* x = m.x.data();
  for (Eigen::VectorXd* v : {&tau_d_, &w_, &p0_, &integral_, &x_last_}) {
    std::memcpy(v->data(), x, n * sizeof(double));
    x += n;
  }
  initialized_ = m.initialized;
}

void MomentumObserver::load_state(StateReader& in) {
  initialized_ = in.get_bool();
  in.get_vector(tau_d_);
  in.get_vector(w_);
  in.get_vector(p0_);
  in.get_vector(integral_);
  in.get_vector(x_last_);
}

}  // namespace footfall::estimator
