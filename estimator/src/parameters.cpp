#include "footfall/estimator/parameters.hpp"

#include <numbers>

#include "validate.hpp"

namespace footfall::estimator {
namespace {

bool is_infinite(double v) { return v == detail::kInf || v == -detail::kInf; }

std::string bounds_text(const ParamRange& r, std::string_view unit) {
  std::string s;
  if (is_infinite(r.lo) && is_infinite(r.hi)) {
    s = "finite";
  } else if (is_infinite(r.hi)) {
    s = r.lo_open ? "> " : ">= ";
    s += detail::format_number(r.lo);
  } else if (is_infinite(r.lo)) {
    s = r.hi_open ? "< " : "<= ";
    s += detail::format_number(r.hi);
  } else {
    s = r.lo_open ? "in (" : "in [";
    s += detail::format_number(r.lo);
    s += ", ";
    s += detail::format_number(r.hi);
    s += r.hi_open ? ")" : "]";
  }
  if (!unit.empty()) {
    s += ' ';
    s += unit;
  }
  return s;
}

std::string choices_text(std::span<const std::string_view> choices) {
  std::string s;
  for (std::size_t i = 0; i < choices.size(); ++i) {
    if (i > 0) s += i + 1 == choices.size() ? " or " : ", ";
    s += std::to_string(i);
    s += " (";
    s += choices[i];
    s += ')';
  }
  return s;
}

template <class P>
std::optional<ParamProblem<P>> row_problem(std::span<const ParamRow<P>> rows, const P& params,
                                           std::optional<ParamGroup> group) {
  for (const ParamRow<P>& p : rows) {
    if (group && p.group != *group) continue;
    const double v = p.get(params);
    if (!allowed(p, v)) return ParamProblem<P>{&p, v, rule_text(p)};
  }
  return std::nullopt;
}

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

namespace detail {

std::string range_text(ParamKind kind, const ParamRange& range) {
  if (kind == ParamKind::kBoolean || kind == ParamKind::kChoice) return "";
  std::string s = bounds_text(range, "");
  return s.starts_with("in ") ? s.substr(3) : s;
}

std::string rule_text(ParamKind kind, const ParamRange& range, std::string_view unit,
                      std::span<const std::string_view> choices) {
  switch (kind) {
    case ParamKind::kBoolean: return "true or false";
    case ParamKind::kChoice: return choices_text(choices);
    case ParamKind::kInteger: return "a whole number " + bounds_text(range, unit);
    case ParamKind::kReal: break;
  }
  return bounds_text(range, unit);
}

std::string value_text(ParamKind kind, const ParamRange& range,
                       std::span<const std::string_view> choices, double v) {
  switch (kind) {
    case ParamKind::kBoolean: return v != 0.0 ? "true" : "false";
    case ParamKind::kChoice:
      if (allowed(kind, range, choices.size(), v)) return std::string(choices[static_cast<std::size_t>(v)]);
      break;
    case ParamKind::kInteger:
    case ParamKind::kReal: break;
  }
  return format_number(v);
}

bool allowed(ParamKind kind, const ParamRange& range, std::size_t num_choices, double v) {
  if (!range.contains(v)) return false;
  switch (kind) {
    case ParamKind::kReal: return true;
    case ParamKind::kInteger: return v == std::floor(v);
    case ParamKind::kBoolean: return v == 0.0 || v == 1.0;
    case ParamKind::kChoice: return v == std::floor(v) && v < static_cast<double>(num_choices);
  }
  return false;
}

}  // namespace detail

std::optional<ParameterProblem> find_problem(const EstimatorParams& params,
                                             std::optional<ParamGroup> group) {
  if (auto problem = row_problem(estimator_parameters(), params, group)) return problem;
  return cross_problem(params, group);
}

std::optional<ParamProblem<StateEstimatorParams>> find_problem(const StateEstimatorParams& params) {
  return row_problem(state_estimator_parameters(), params, std::nullopt);
}

namespace detail {

void check_group(const EstimatorParams& params, ParamGroup group) {
  if (const auto problem = find_problem(params, group))
    throw_bad_parameter(problem->param->name, problem->value, problem->rule);
}

}  // namespace detail
}  // namespace footfall::estimator
