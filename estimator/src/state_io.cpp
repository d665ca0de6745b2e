#include "footfall/estimator/state_io.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "validate.hpp"

namespace footfall::estimator {

void StateWriter::put_vector(const Eigen::VectorXd& v) {
  put_int(v.size());
  for (Eigen::Index i = 0; i < v.size(); ++i) out_.push_back(v[i]);
}

double StateReader::get() {
  if (pos_ >= in_.size()) {
    throw std::invalid_argument("footfall::estimator: state snapshot is truncated at entry " +
                                std::to_string(pos_));
  }
  return in_[pos_++];
}

bool StateReader::get_bool() {
  const double v = get();
  if (v != 0.0 && v != 1.0) {
    throw std::invalid_argument("footfall::estimator: state snapshot entry " +
                                std::to_string(pos_ - 1) + " should be a flag (0 or 1), got " +
                                std::to_string(v));
  }
  return v == 1.0;
}

std::int64_t StateReader::get_int() {
  const double v = get();
  // Exact integers only; the bound keeps the cast defined.
  if (!(std::abs(v) <= 9007199254740992.0) || std::trunc(v) != v) {
    throw std::invalid_argument("footfall::estimator: state snapshot entry " +
                                std::to_string(pos_ - 1) + " should be an integer, got " +
                                std::to_string(v));
  }
  return static_cast<std::int64_t>(v);
}

void StateReader::get_vector(Eigen::VectorXd& v) {
  const std::int64_t n = get_int();
  if (n != v.size()) {
    throw std::invalid_argument("footfall::estimator: state snapshot holds a vector of size " +
                                std::to_string(n) + " where size " + std::to_string(v.size()) +
                                " is expected (snapshot from an estimator with other parameters?)");
  }
  for (Eigen::Index i = 0; i < v.size(); ++i) v[i] = get();
}

namespace detail {

void throw_bad_parameter(std::string_view name, double value, std::string_view rule) {
  std::string msg = "footfall::estimator: parameter ";
  msg.append(name);
  msg.append(" = ");
  msg.append(format_number(value));
  msg.append(" is invalid: must be ");
  msg.append(rule);
  throw std::invalid_argument(msg);
}

}  // namespace detail
}  // namespace footfall::estimator
