// PlantSnapshot <-> bytes (plant.hpp). Layout (byte_stream.hpp): magic, format, the model's
// joint count / nq / nu, the integrator configuration field by field, t0, t, the
// torques-pending flag, the start stats (counters, BDF orders, step-limit counts), q0, u0, the
// held torques, the history.
#include <cmath>
#include <limits>
#include <string>

#include "footfall/model/byte_stream.hpp"
#include "footfall/model/plant.hpp"

namespace footfall::model {
namespace {

constexpr std::uint64_t kSnapshotMagic = 0x50534e4150534e50ull;  // "PNSPANSP"
constexpr std::uint32_t kSnapshotFormat = 2;  // 2: the stats' step-limit counts
// A history longer than this (doubles) is refused as implausible (8 GB).
constexpr std::size_t kMaxHistory = std::size_t{1} << 30;

void put_config(ByteWriter& w, const IntegratorConfig& c) {
  w.put(c.rtol);
  w.put(c.atol_q);
  w.put(c.atol_u);
  w.put<std::int64_t>(c.max_steps);
  w.put(c.max_step);
  w.put<std::uint8_t>(c.project_quaternion ? 1 : 0);
  w.put<std::uint8_t>(c.restart_at_samples ? 1 : 0);
  w.put<std::uint8_t>(c.analytic_jacobian ? 1 : 0);
  w.put<std::int64_t>(c.lsetup_max_steps);
  w.put(c.dgamma_lsetup);
  w.put<std::int64_t>(c.jac_max_steps);
  w.put<std::uint8_t>(c.rhs == IntegratorConfig::Rhs::kEigen ? 1 : 0);
}

bool get_flag(ByteReader& r, const char* name) {
  const auto b = r.get<std::uint8_t>();
  if (b > 1) throw std::invalid_argument(r.what + ": flag " + name + " is not 0 or 1");
  return b == 1;
}

IntegratorConfig get_config(ByteReader& r) {
  IntegratorConfig c;
  c.rtol = r.get<double>();
  c.atol_q = r.get<double>();
  c.atol_u = r.get<double>();
  c.max_steps = static_cast<long>(r.get<std::int64_t>());
  c.max_step = r.get<double>();
  c.project_quaternion = get_flag(r, "project_quaternion");
  c.restart_at_samples = get_flag(r, "restart_at_samples");
  c.analytic_jacobian = get_flag(r, "analytic_jacobian");
  c.lsetup_max_steps = static_cast<long>(r.get<std::int64_t>());
  c.dgamma_lsetup = r.get<double>();
  c.jac_max_steps = static_cast<long>(r.get<std::int64_t>());
  c.rhs = get_flag(r, "rhs") ? IntegratorConfig::Rhs::kEigen : IntegratorConfig::Rhs::kSimbody;
  try {
    c.validate();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(r.what + ": " + e.what());
  }
  return c;
}

void put_stats(ByteWriter& w, const IntegratorStats& s) {
  for (long v : {s.steps, s.rhs_evals, s.jac_evals, s.error_test_fails, s.nonlinear_fails})
    w.put<std::int64_t>(v);
  for (long v : s.bdf_order) w.put<std::int64_t>(v);
  w.put<std::uint32_t>(static_cast<std::uint32_t>(s.limiting.size()));
  for (long v : s.limiting) w.put<std::int64_t>(v);
}

long get_count(ByteReader& r) {
  const auto v = static_cast<long>(r.get<std::int64_t>());
  if (v < 0) throw std::invalid_argument(r.what + ": a negative integrator count");
  return v;
}

// `ny` = nq + nu: the length of a non-empty limiting vector.
IntegratorStats get_stats(ByteReader& r, int ny) {
  IntegratorStats s;
  for (long* v : {&s.steps, &s.rhs_evals, &s.jac_evals, &s.error_test_fails, &s.nonlinear_fails})
    *v = get_count(r);
  for (long& v : s.bdf_order) v = get_count(r);
  const auto n = r.get<std::uint32_t>();
  if (n != 0 && n != static_cast<std::uint32_t>(ny))
    throw std::invalid_argument(r.what + ": " + std::to_string(n) +
                                " step-limit counts for a state of " + std::to_string(ny));
  s.limiting.resize(n);
  for (long& v : s.limiting) v = get_count(r);
  return s;
}

void put_vector(ByteWriter& w, const Eigen::VectorXd& x) {
  w.put_doubles(x.data(), static_cast<std::size_t>(x.size()));
}

Eigen::VectorXd get_vector(ByteReader& r, int n, const char* name) {
  const std::vector<double> x = r.get_doubles(static_cast<std::size_t>(n));
  for (double v : x)
    if (!std::isfinite(v)) throw std::invalid_argument(r.what + ": " + name + " is not finite");
  return Eigen::Map<const Eigen::VectorXd>(x.data(), n);
}

double get_time(ByteReader& r, const char* name) {
  const double t = r.get<double>();
  if (!std::isfinite(t)) throw std::invalid_argument(r.what + ": " + name + " is not finite");
  return t;
}

}  // namespace

std::vector<std::uint8_t> PlantSnapshot::to_bytes() const {
  if (model_ == nullptr) throw std::logic_error("plant: to_bytes() of an empty snapshot");
  ByteWriter w;
  w.put(kSnapshotMagic);
  w.put(kSnapshotFormat);
  w.put<std::int32_t>(num_joints_);
  w.put<std::int32_t>(model_->nq());
  w.put<std::int32_t>(model_->nu());
  put_config(w, config_);
  w.put(t0_);
  w.put(t_);
  w.put<std::uint8_t>(torques_pending_ ? 1 : 0);
  put_stats(w, start_stats_);
  put_vector(w, q0_);
  put_vector(w, u0_);
  put_vector(w, tau_);
  w.put_doubles(history_.data(), history_.size());
  return std::move(w.out);
}

PlantSnapshot PlantSnapshot::from_bytes(const RobotModel& model, const std::uint8_t* data,
                                        std::size_t size) {
  ByteReader r{data, size, "plant state"};
  if (data == nullptr && size > 0) throw std::invalid_argument("plant state: no data");
  if (r.get<std::uint64_t>() != kSnapshotMagic)
    throw std::invalid_argument("plant state: not a footfall plant snapshot");
  if (const auto f = r.get<std::uint32_t>(); f != kSnapshotFormat)
    throw std::invalid_argument("plant state: format " + std::to_string(f) + ", this build reads " +
                                std::to_string(kSnapshotFormat));
  const auto nj = r.get<std::int32_t>(), nq = r.get<std::int32_t>(), nu = r.get<std::int32_t>();
  if (nj != model.num_joints() || nq != model.nq() || nu != model.nu())
    throw std::invalid_argument("plant state: saved for a model with " + std::to_string(nj) +
                                " joints, nq " + std::to_string(nq) + ", nu " + std::to_string(nu) +
                                "; this model has " + std::to_string(model.num_joints()) + ", " +
                                std::to_string(model.nq()) + ", " + std::to_string(model.nu()));
  PlantSnapshot s;
  s.num_joints_ = nj;
  s.config_ = get_config(r);
  s.t0_ = get_time(r, "t0");
  s.t_ = get_time(r, "t");
  s.torques_pending_ = get_flag(r, "torques_pending");
  s.start_stats_ = get_stats(r, nq + nu);
  s.q0_ = get_vector(r, nq, "q0");
  s.u0_ = get_vector(r, nu, "u0");
  s.tau_ = get_vector(r, nj, "tau");
  s.history_ = r.get_doubles();
  r.expect_end();
  const std::size_t stride = static_cast<std::size_t>(nj) + 2;
  if (s.history_.size() > kMaxHistory || s.history_.size() % stride != 0)
    throw std::invalid_argument("plant state: a history of " + std::to_string(s.history_.size()) +
                                " values is not a whole number of samples (" +
                                std::to_string(stride) + " values each)");
  double t_prev = s.t0_;
  for (std::size_t k = 0; k < s.history_.size(); k += stride) {
    if (s.history_[k] != 0.0 && s.history_[k] != 1.0)
      throw std::invalid_argument("plant state: a history flag is not 0 or 1");
    for (std::size_t j = 1; j < stride; ++j)
      if (!std::isfinite(s.history_[k + j]))
        throw std::invalid_argument("plant state: a history value is not finite");
    const double t_next = s.history_[k + stride - 1];
    if (!(t_next > t_prev))
      throw std::invalid_argument("plant state: history times do not increase");
    t_prev = t_next;
  }
  if (t_prev != s.t_)
    throw std::invalid_argument("plant state: its time is not the history's last time");
  s.model_ = &model;
  return s;
}

}  // namespace footfall::model
