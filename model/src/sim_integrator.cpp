#include "sim_integrator.hpp"

#include <cvode/cvode.h>
#include <cvode/cvode_proj.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <optional>
#include <sstream>

namespace footfall::model {

namespace {
std::string describe(double t, int flag, const std::string& message) {
  // CVodeGetReturnFlagName returns a malloc'ed copy: the caller frees it.
  const std::unique_ptr<char, decltype(&std::free)> name(CVodeGetReturnFlagName(flag), &std::free);
  std::ostringstream os;
  os << "CVODE failed at t = " << t << " s: " << (name ? name.get() : "?") << " (flag " << flag
     << ")";
  if (!message.empty()) os << ": " << message;
  return os.str();
}

extern "C" int cvode_rhs(realtype t, N_Vector y, N_Vector ydot, void* user) {
  return static_cast<CvodeIntegrator*>(user)->rhs(t, N_VGetArrayPointer(y),
                                                   N_VGetArrayPointer(ydot));
}

extern "C" int cvode_project(realtype, N_Vector y, N_Vector corr, realtype, N_Vector err,
                             void* user) {
  return static_cast<CvodeIntegrator*>(user)->project(
      N_VGetArrayPointer(y), N_VGetArrayPointer(corr), err ? N_VGetArrayPointer(err) : nullptr);
}

extern "C" int cvode_jacobian(realtype t, N_Vector y, N_Vector, SUNMatrix J, void* user,
                              N_Vector, N_Vector, N_Vector) {
  return static_cast<CvodeIntegrator*>(user)->jacobian(t, N_VGetArrayPointer(y),
                                                        SUNDenseMatrix_Data(J));
}

extern "C" void cvode_error(int code, const char*, const char* function, char* msg, void* user) {
  static_cast<CvodeIntegrator*>(user)->on_error(code, function, msg);
}
}  // namespace

void IntegratorConfig::validate() const {
  auto bad = [](const char* name, double v, const char* rule) {
    std::ostringstream os;
    os << "integrator: " << name << " = " << v << " is invalid (" << rule << ")";
    throw std::invalid_argument(os.str());
  };
  if (!(rtol > 0 && rtol < 1)) bad("rtol", rtol, "must be in (0, 1)");
  if (!(atol_q > 0)) bad("atol_q", atol_q, "must be > 0");
  if (!(atol_u > 0)) bad("atol_u", atol_u, "must be > 0");
  if (!(max_steps > 0)) bad("max_steps", static_cast<double>(max_steps), "must be > 0");
  if (!(max_step >= 0)) bad("max_step", max_step, "must be >= 0 (0 = no limit)");
  if (!(lsetup_max_steps > 0))
    bad("lsetup_max_steps", static_cast<double>(lsetup_max_steps), "must be > 0");
  if (!(dgamma_lsetup > 0)) bad("dgamma_lsetup", dgamma_lsetup, "must be > 0");
  if (!(jac_max_steps > 0)) bad("jac_max_steps", static_cast<double>(jac_max_steps), "must be > 0");
  if (rhs != Rhs::kSimbody && rhs != Rhs::kEigen)
    bad("rhs", static_cast<double>(rhs), "must be simbody (0) or eigen (1)");
}

IntegrationError::IntegrationError(double t, int flag, const std::string& message)
    : std::runtime_error(describe(t, flag, message)), t_(t), flag_(flag) {}

struct CvodeIntegrator::Sundials {
  SUNContext ctx = nullptr;
  N_Vector y = nullptr, atol = nullptr;
  N_Vector local_error = nullptr, weights = nullptr;  // step diagnostics (count_step_limits)
  SUNMatrix A = nullptr;
  SUNLinearSolver LS = nullptr;
  void* mem = nullptr;
  ~Sundials() {
    if (mem) CVodeFree(&mem);
    if (LS) SUNLinSolFree(LS);
    if (A) SUNMatDestroy(A);
    if (weights) N_VDestroy(weights);
    if (local_error) N_VDestroy(local_error);
    if (atol) N_VDestroy(atol);
    if (y) N_VDestroy(y);
    if (ctx) SUNContext_Free(&ctx);
  }
};

CvodeIntegrator::CvodeIntegrator(const Multibody& model, const SimTK::State& initial,
                                 const IntegratorConfig& config)
    : model_(model), config_(config), work_(initial), sample_(initial), cv_(new Sundials) {
  config_.validate();
  nq_ = model_.nq();  // the robot's; rotor coordinates are slaved, not integrated
  nu_ = model_.nu();
  const auto& matter = model_.matter();
  for (SimTK::MobilizedBodyIndex i(1); i < matter.getNumBodies(); ++i) {
    const SimTK::MobilizedBody& mb = matter.getMobilizedBody(i);
    const int nqb = mb.getNumQ(initial), nub = mb.getNumU(initial);
    const int q0 = mb.getFirstQIndex(initial), u0 = mb.getFirstUIndex(initial);
    if (q0 >= nq_) continue;  // a rotor: slaved, not integrated
    // A free (or ball) mobilizer in quaternion mode has 4 rotational q's first.
    const bool quaternion = (nqb == 7 && nub == 6) || (nqb == 4 && nub == 3);
    if (quaternion) {
      quaternion_q_.push_back(q0);
      quaternion_u_.push_back(u0);
      for (int k = 4; k < nqb; ++k) q_to_u_.emplace_back(q0 + k, u0 + k - 1);
    } else if (nqb == nub) {
      for (int k = 0; k < nqb; ++k) q_to_u_.emplace_back(q0 + k, u0 + k);
    } else {
      jacobian_ok_ = false;
    }
  }
  const int n = nq_ + nu_;
  const double t0 = initial.getTime();
  auto check = [&](int flag, const char* what) {
    if (flag < 0) throw IntegrationError(t0, flag, std::string("setting up: ") + what);
  };
  Sundials& cv = *cv_;
  check(SUNContext_Create(nullptr, &cv.ctx), "SUNContext_Create");
  cv.y = N_VNew_Serial(n, cv.ctx);
  cv.atol = N_VNew_Serial(n, cv.ctx);
  cv.local_error = N_VNew_Serial(n, cv.ctx);
  cv.weights = N_VNew_Serial(n, cv.ctx);
  if (!cv.y || !cv.atol || !cv.local_error || !cv.weights)
    throw IntegrationError(t0, CV_MEM_FAIL, "N_VNew_Serial");
  limiting_.assign(static_cast<std::size_t>(n), 0);
  double* y = N_VGetArrayPointer(cv.y);
  double* atol = N_VGetArrayPointer(cv.atol);
  for (int i = 0; i < nq_; ++i) {
    y[i] = initial.getQ()[i];
    atol[i] = config_.atol_q;
  }
  for (int i = 0; i < nu_; ++i) {
    y[nq_ + i] = initial.getU()[i];
    atol[nq_ + i] = config_.atol_u;
  }
  cv.mem = CVodeCreate(CV_BDF, cv.ctx);
  if (!cv.mem) throw IntegrationError(t0, CV_MEM_FAIL, "CVodeCreate");
  check(CVodeSetErrHandlerFn(cv.mem, cvode_error, this), "CVodeSetErrHandlerFn");
  check(CVodeInit(cv.mem, cvode_rhs, t0, cv.y), "CVodeInit");
  check(CVodeSetUserData(cv.mem, this), "CVodeSetUserData");
  check(CVodeSVtolerances(cv.mem, config_.rtol, cv.atol), "CVodeSVtolerances");
  cv.A = SUNDenseMatrix(n, n, cv.ctx);
  // SUNLinSol_Dense is the call that returns NULL when SimTK's old SUNDIALS symbols
  // interpose (the link-order trap): fail loudly rather than integrate garbage.
  cv.LS = cv.A ? SUNLinSol_Dense(cv.y, cv.A, cv.ctx) : nullptr;
  if (!cv.A || !cv.LS)
    throw IntegrationError(t0, CV_MEM_FAIL,
                           "SUNLinSol_Dense returned NULL (SUNDIALS/SimTK link-order trap?)");
  check(CVodeSetLinearSolver(cv.mem, cv.LS, cv.A), "CVodeSetLinearSolver");
  if (config_.analytic_jacobian && jacobian_ok_) {
    jac_state_ = initial;
    D_x_ = Eigen::MatrixXd::Zero(nu_, nu_);
    D_u_ = Eigen::MatrixXd::Zero(nu_, nu_);
    check(CVodeSetJacFn(cv.mem, cvode_jacobian), "CVodeSetJacFn");
  }
  check(CVodeSetLSetupFrequency(cv.mem, config_.lsetup_max_steps), "CVodeSetLSetupFrequency");
  check(CVodeSetDeltaGammaMaxLSetup(cv.mem, config_.dgamma_lsetup),
        "CVodeSetDeltaGammaMaxLSetup");
  check(CVodeSetJacEvalFrequency(cv.mem, config_.jac_max_steps), "CVodeSetJacEvalFrequency");
  check(CVodeSetMaxNumSteps(cv.mem, config_.max_steps), "CVodeSetMaxNumSteps");
  if (config_.max_step > 0) check(CVodeSetMaxStep(cv.mem, config_.max_step), "CVodeSetMaxStep");
  if (config_.project_quaternion && !quaternion_q_.empty())
    check(CVodeSetProjFn(cv.mem, cvode_project), "CVodeSetProjFn");
  if (config_.rhs == IntegratorConfig::Rhs::kEigen) {
    std::vector<std::optional<JointLimit>> limits;
    for (int k = 0; k < model_.num_joints(); ++k) {
      const JointLimit* l = model_.joint_limit(k);
      limits.push_back(l ? std::optional<JointLimit>(*l) : std::nullopt);
    }
    const FootContactForce* contact = model_.has_contact() ? &model_.contact_force() : nullptr;
    eigen_ = std::make_unique<EigenRhs>(model_.description(), model_.options(), std::move(limits),
                                        contact ? &contact->terrain() : nullptr,
                                        contact ? contact->params() : ContactParams{});
    if (eigen_->nq() != nq_ || eigen_->nu() != nu_)
      throw std::invalid_argument("integrator: rhs = eigen: the Eigen model's layout differs");
    eigen_->set_joint_torques(model_.joint_torques(initial));
  }
  // The rotor gears are Simbody constraints that only accelerations() solves; the reduced
  // equations slave the rotors themselves, so the integrator's states skip their position and
  // velocity errors (nothing else reads them).
  set_gears_enabled(work_, false);
  set_gears_enabled(sample_, false);
  if (config_.analytic_jacobian && jacobian_ok_) set_gears_enabled(jac_state_, false);
  model_.system().realize(sample_, SimTK::Stage::Velocity);
}

void CvodeIntegrator::set_gears_enabled(SimTK::State& s, bool enabled) const {
  const auto& matter = model_.matter();
  for (SimTK::ConstraintIndex c(0); c < matter.getNumConstraints(); ++c) {
    if (enabled) {
      matter.getConstraint(c).enable(s);
    } else {
      matter.getConstraint(c).disable(s);
    }
  }
  model_.system().realize(s, SimTK::Stage::Instance);
}

CvodeIntegrator::~CvodeIntegrator() = default;

void CvodeIntegrator::load(SimTK::State& s, double t, const double* y) const {
  s.setTime(t);
  SimTK::Vector& q = s.updQ();
  for (int i = 0; i < nq_; ++i) q[i] = y[i];
  SimTK::Vector& u = s.updU();
  for (int i = 0; i < nu_; ++i) u[i] = y[nq_ + i];
  model_.sync_rotors(s);
}

int CvodeIntegrator::rhs(double t, const double* y, double* ydot) {
  for (int i = 0; i < nq_ + nu_; ++i)
    if (!std::isfinite(y[i])) {
      rhs_error_ = "non-finite state component " + std::to_string(i);
      return 1;  // recoverable: CVODE retries with a smaller step
    }
  if (eigen_) {
    eigen_->evaluate(y, ydot);
    return finite_derivative(ydot);
  }
  try {
    load(work_, t, y);
    if (model_.num_rotors() > 0) {
      // Rotors: the reduced equations instead of Simbody's constraint solve (same solution,
      // Multibody::reduced_udot; Plant::udot() keeps the constrained route).
      model_.system().realize(work_, SimTK::Stage::Dynamics);
      const SimTK::Vector& qdot = work_.getQDot();
      for (int i = 0; i < nq_; ++i) ydot[i] = qdot[i];
      model_.reduced_udot(work_, reduced_, ydot + nq_);
    } else {
      model_.system().realize(work_, SimTK::Stage::Acceleration);
      const SimTK::Vector& qdot = work_.getQDot();
      const SimTK::Vector& udot = work_.getUDot();
      for (int i = 0; i < nq_; ++i) ydot[i] = qdot[i];
      for (int i = 0; i < nu_; ++i) ydot[nq_ + i] = udot[i];
    }
  } catch (const std::exception& e) {
    rhs_error_ = std::string("Simbody: ") + e.what();
    return 1;
  }
  return finite_derivative(ydot);
}

int CvodeIntegrator::finite_derivative(const double* ydot) {
  for (int i = 0; i < nq_ + nu_; ++i) {
    if (!std::isfinite(ydot[i])) {
      rhs_error_ = "non-finite derivative component " + std::to_string(i);
      return 1;
    }
  }
  return 0;
}

int CvodeIntegrator::jacobian(double t, const double* y, double* J) {
  const int n = nq_ + nu_;
  try {
    load(jac_state_, t, y);
    model_.system().realize(jac_state_, SimTK::Stage::Velocity);
    if (eigen_)  // the same M_red by the Eigen path's composite-rigid-body pass
      eigen_->mass_matrix(y, jac_mass_.M);
    else
      model_.reduced_mass_matrix(jac_state_, jac_mass_);
    jac_mass_.llt.compute(jac_mass_.M);
    D_x_.setZero();
    D_u_.setZero();
    model_.add_force_derivatives(jac_state_, D_x_, D_u_, js_);
  } catch (const std::exception& e) {
    rhs_error_ = std::string("Simbody (Jacobian): ") + e.what();
    return 1;
  }
  J_x_ = jac_mass_.llt.solve(D_x_);  // d udot / dx
  J_u_ = jac_mass_.llt.solve(D_u_);  // d udot / du
  Eigen::Map<Eigen::MatrixXd> Jm(J, n, n);
  Jm.setZero();
  Jm.bottomRightCorner(nu_, nu_) = J_u_;
  // d udot / dq = J_x N+: N+ is 1 on the q_i = u_j pairs, 4 N_quat^T on a quaternion.
  for (const auto& [qi, uj] : q_to_u_) {
    Jm(qi, nq_ + uj) = 1.0;  // qdot_i = u_j
    Jm.block(nq_, qi, nu_, 1) = J_x_.col(uj);
  }
  for (size_t b = 0; b < quaternion_q_.size(); ++b) {
    const int q0 = quaternion_q_[b], u0 = quaternion_u_[b];
    const double e0 = y[q0];
    const Eigen::Vector3d e(y[q0 + 1], y[q0 + 2], y[q0 + 3]);
    const Eigen::Vector3d w(y[nq_ + u0], y[nq_ + u0 + 1], y[nq_ + u0 + 2]);
    // qdot_quat = 1/2 [-e . w; e0 w + w x e] = N_quat w.
    Eigen::Matrix<double, 4, 3> N;
    N.row(0) = -0.5 * e.transpose();
    N.bottomRows<3>() << 0.5 * e0, 0.5 * e.z(), -0.5 * e.y(),  //
        -0.5 * e.z(), 0.5 * e0, 0.5 * e.x(),                  //
        0.5 * e.y(), -0.5 * e.x(), 0.5 * e0;
    Jm.block<4, 3>(q0, nq_ + u0) = N;
    // d qdot_quat / d quat = 1/2 [0 -w^T; w [w]x].
    Eigen::Matrix4d A;
    A << 0, -w.x(), -w.y(), -w.z(),  //
        w.x(), 0, -w.z(), w.y(),     //
        w.y(), w.z(), 0, -w.x(),     //
        w.z(), -w.y(), w.x(), 0;
    Jm.block<4, 4>(q0, q0) = 0.5 * A;
    Jm.block(nq_, q0, nu_, 4) = 4.0 * J_x_.middleCols<3>(u0) * N.transpose();
  }
  return 0;
}

int CvodeIntegrator::project(const double* y, double* corr, double* err) {
  // corr is not zeroed by CVODE: every component off the constraint must be set to 0.
  for (int i = 0; i < nq_ + nu_; ++i) corr[i] = 0.0;
  for (int q0 : quaternion_q_) {
    double norm2 = 0;
    for (int k = 0; k < 4; ++k) norm2 += y[q0 + k] * y[q0 + k];
    const double norm = std::sqrt(norm2);
    if (!(norm > 0)) return 1;
    for (int k = 0; k < 4; ++k) corr[q0 + k] = y[q0 + k] / norm - y[q0 + k];
    if (err) {  // keep only the error component tangent to the unit sphere
      double dot = 0;
      for (int k = 0; k < 4; ++k) dot += err[q0 + k] * y[q0 + k] / norm;
      for (int k = 0; k < 4; ++k) err[q0 + k] -= dot * y[q0 + k] / norm;
    }
  }
  return 0;
}

void CvodeIntegrator::on_error(int code, const char* function, const char* msg) {
  if (code >= 0) return;  // warnings are not errors
  last_error_ = std::string(function ? function : "?") + ": " + (msg ? msg : "");
}

void CvodeIntegrator::set_joint_torques(const Eigen::VectorXd& tau) {
  model_.set_joint_torques(work_, tau);
  model_.set_joint_torques(sample_, tau);
  if (eigen_) eigen_->set_joint_torques(tau);
  restart_pending_ = true;
}

void CvodeIntegrator::advance_to(double t_next) {
  const double t0 = time();
  if (!(t_next > t0)) {
    std::ostringstream os;
    os << "advance_to(" << t_next << ") is not after the current time " << t0;
    throw std::invalid_argument(os.str());
  }
  Sundials& cv = *cv_;
  last_error_.clear();
  rhs_error_.clear();
  int flag = 0;
  if (config_.restart_at_samples && restart_pending_) {
    base_ = counters();  // CVodeReInit zeroes CVODE's counters: keep the totals
    flag = CVodeReInit(cv.mem, t0, cv.y);
    restart_pending_ = false;
  }
  if (flag >= 0) flag = CVodeSetStopTime(cv.mem, t_next);
  double t_reached = t0;
  if (flag >= 0) flag = CVode(cv.mem, t_next, cv.y, &t_reached, CV_NORMAL);
  if (flag < 0)
    throw IntegrationError(t_reached, flag,
                           last_error_ + (rhs_error_.empty() ? "" : " [last right-hand-side "
                                                                    "failure: " + rhs_error_ + "]"));
  load(sample_, t_next, N_VGetArrayPointer(cv.y));
  count_step_limits();
}

void CvodeIntegrator::count_step_limits() {
  Sundials& cv = *cv_;
  int order = 0;
  if (CVodeGetLastOrder(cv.mem, &order) != CV_SUCCESS ||
      CVodeGetEstLocalErrors(cv.mem, cv.local_error) != CV_SUCCESS ||
      CVodeGetErrWeights(cv.mem, cv.weights) != CV_SUCCESS)
    return;  // no step taken (cannot happen after a successful advance; counted nowhere)
  const double* e = N_VGetArrayPointer(cv.local_error);
  const double* w = N_VGetArrayPointer(cv.weights);
  std::size_t worst = 0;
  double worst_value = -1;
  for (std::size_t i = 0; i < limiting_.size(); ++i) {
    const double v = std::abs(e[i] * w[i]);
    if (v > worst_value) {
      worst_value = v;
      worst = i;
    }
  }
  if (order >= 1 && order <= static_cast<int>(bdf_order_.size()))
    ++bdf_order_[static_cast<std::size_t>(order - 1)];
  ++limiting_[worst];
}

const SimTK::State& CvodeIntegrator::state() const {
  model_.system().realize(sample_, SimTK::Stage::Velocity);  // no-op when already realized
  return sample_;
}

const double* CvodeIntegrator::y() const { return N_VGetArrayPointer(cv_->y); }

bool CvodeIntegrator::sample_udot(double* udot) const {
  if (eigen_) return false;
  try {
    if (model_.num_rotors() > 0) {
      model_.system().realize(sample_, SimTK::Stage::Dynamics);
      model_.reduced_udot(sample_, reduced_, udot);
    } else {
      model_.system().realize(sample_, SimTK::Stage::Acceleration);
      const SimTK::Vector& u_dot = sample_.getUDot();
      for (int i = 0; i < nu_; ++i) udot[i] = u_dot[i];
    }
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string("plant: accelerations at the sample: Simbody: ") +
                             e.what());
  }
  for (int i = 0; i < nu_; ++i)
    if (!std::isfinite(udot[i]))
      throw std::runtime_error("plant: accelerations at the sample: non-finite udot component " +
                               std::to_string(i));
  return true;
}

const SimTK::State& CvodeIntegrator::accelerations() const {
  constrained_ = sample_;
  set_gears_enabled(constrained_, true);
  model_.system().realize(constrained_, SimTK::Stage::Acceleration);
  return constrained_;
}

IntegratorStats CvodeIntegrator::counters() const {
  IntegratorStats s = base_;
  IntegratorStats now;
  CVodeGetNumSteps(cv_->mem, &now.steps);
  CVodeGetNumRhsEvals(cv_->mem, &now.rhs_evals);
  CVodeGetNumErrTestFails(cv_->mem, &now.error_test_fails);
  CVodeGetNumNonlinSolvConvFails(cv_->mem, &now.nonlinear_fails);
  CVodeGetNumJacEvals(cv_->mem, &now.jac_evals);
  long jac_rhs = 0;  // right-hand sides spent on difference-quotient Jacobians
  CVodeGetNumLinRhsEvals(cv_->mem, &jac_rhs);
  now.rhs_evals += jac_rhs;
  s.add_counters(now);
  return s;
}

IntegratorStats CvodeIntegrator::stats() const {
  IntegratorStats s = counters();
  // The step diagnostics are this object's own counts (CVodeReInit does not reset them), so
  // they replace whatever base_ holds instead of adding to it.
  s.bdf_order = bdf_order_;
  s.limiting = limiting_;
  return s;
}

}  // namespace footfall::model
