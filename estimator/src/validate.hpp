// Parameter checks shared by the estimator's constructors (private header).
#pragma once

#include <cmath>
#include <string>
#include <string_view>

#include "footfall/estimator/parameters.hpp"

namespace footfall::estimator::detail {

// Throws std::invalid_argument("footfall::estimator: parameter <name> = <value> is invalid:
// must be <rule>").
[[noreturn]] void throw_bad_parameter(std::string_view name, double value, std::string_view rule);

// Throws throw_bad_parameter for the first problem of find_problem(params, group).
void check_group(const EstimatorParams& params, ParamGroup group);

inline void require(bool ok, std::string_view name, double value, std::string_view rule) {
  if (!ok) throw_bad_parameter(name, value, rule);
}

// lo < x < hi, finite.
inline bool in_open(double x, double lo, double hi) { return std::isfinite(x) && x > lo && x < hi; }
// lo <= x <= hi, finite.
inline bool in_closed(double x, double lo, double hi) {
  return std::isfinite(x) && x >= lo && x <= hi;
}
// lo < x <= hi, finite.
inline bool in_open_closed(double x, double lo, double hi) {
  return std::isfinite(x) && x > lo && x <= hi;
}

}  // namespace footfall::estimator::detail
