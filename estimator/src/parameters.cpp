#include "footfall/estimator/parameters.hpp"

#include <numbers>

#include "validate.hpp"

namespace footfall::estimator {
namespace {

// The rules across rows (parameters.hpp): the cutoff's limit, off_level <= on_level.
std::optional<ParameterProblem> cross_problem(const EstimatorParams& e,
                                              std::optional<ParamGroup> group) {
  const auto in = [&group](ParamGroup g) { return !group || *group == g; };
  if (in(ParamGroup::kObserver)) {
    const bool integral = e.observer.kind == ObserverKind::kIntegral;
    const double dt = e.observer.dt;
    const double f_max = integral ? 1.0 / (2.0 * std::numbers::pi * dt) : 0.5 / dt;
    if (!(e.observer.cutoff_hz < f_max)) {
      std::string rule = integral ? "< 1 / (2 pi sample_period) = " : "< 0.5 / sample_period = ";
      rule += detail::format_number(f_max);
      rule += integral ? " Hz (integral observer)" : " Hz (Nyquist)";
      return ParameterProblem{find_estimator_parameter("cutoff_hz"), e.observer.cutoff_hz, rule};
    }
  }
  if (in(ParamGroup::kHysteresis) && !(e.hysteresis.off_level <= e.hysteresis.on_level)) {
    return ParameterProblem{find_estimator_parameter("hysteresis.off_level"), e.hysteresis.off_level,
                            "<= hysteresis.on_level = " +
                                detail::format_number(e.hysteresis.on_level)};
  }
  return std::nullopt;
}

}  // namespace

std::optional<ParameterProblem> find_problem(const EstimatorParams& params,
                                             std::optional<ParamGroup> group) {
  if (auto problem = row_problem(estimator_parameters(), params, group)) return problem;
  return cross_problem(params, group);
}

std::optional<ParamProblem<StateEstimatorParams, ParamGroup>> find_problem(const StateEstimatorParams& params) {
  return row_problem(state_estimator_parameters(), params, std::optional<ParamGroup>{});
}

namespace detail {

void check_group(const EstimatorParams& params, ParamGroup group) {
  if (const auto problem = find_problem(params, group))
    throw_bad_parameter(problem->param->name, problem->value, problem->rule);
}

}  // namespace detail
}  // namespace footfall::estimator
