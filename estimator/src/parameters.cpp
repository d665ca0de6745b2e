#include "footfall/estimator/parameters.hpp"

#include <numbers>

#include "validate.hpp"

namespace footfall::estimator {
namespace {

bool is_infinite(double v) { return v == detail::kInf || v == -detail::kInf; }

std::string range_text(const ParamRange& r, std::string_view unit) {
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

std::string choices_text(const ParamDef& p) {
  std::string s;
  for (std::size_t i = 0; i < p.choices.size(); ++i) {
    if (i > 0) s += i + 1 == p.choices.size() ? " or " : ", ";
    s += std::to_string(i);
    s += " (";
    s += p.choices[i];
    s += ')';
  }
  return s;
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

std::string range_text(const ParamDef& p) {
  if (p.kind == ParamKind::kBoolean || p.kind == ParamKind::kChoice) return "";
  std::string s = range_text(p.range, "");
  return s.starts_with("in ") ? s.substr(3) : s;
}

std::string rule_text(const ParamDef& p) {
  switch (p.kind) {
    case ParamKind::kBoolean: return "true or false";
    case ParamKind::kChoice: return choices_text(p);
    case ParamKind::kInteger: return "a whole number " + range_text(p.range, p.unit);
    case ParamKind::kReal: break;
  }
  return range_text(p.range, p.unit);
}

std::string value_text(const ParamDef& p, double v) {
  switch (p.kind) {
    case ParamKind::kBoolean: return v != 0.0 ? "true" : "false";
    case ParamKind::kChoice:
      if (allowed(p, v)) return std::string(p.choices[static_cast<std::size_t>(v)]);
      break;
    case ParamKind::kInteger:
    case ParamKind::kReal: break;
  }
  return detail::format_number(v);
}

bool allowed(const ParamDef& p, double v) {
  if (!p.range.contains(v)) return false;
  switch (p.kind) {
    case ParamKind::kReal: return true;
    case ParamKind::kInteger: return v == std::floor(v);
    case ParamKind::kBoolean: return v == 0.0 || v == 1.0;
    case ParamKind::kChoice:
      return v == std::floor(v) && v < static_cast<double>(p.choices.size());
  }
  return false;
}

std::optional<ParameterProblem> find_problem(const EstimatorParams& params,
                                             std::optional<ParamGroup> group) {
  for (const ParamDef& p : estimator_parameters()) {
    if (group && p.group != *group) continue;
    const double v = p.get(params);
    if (!allowed(p, v)) return ParameterProblem{&p, v, rule_text(p)};
  }
  return cross_problem(params, group);
}

namespace detail {

void check_group(const EstimatorParams& params, ParamGroup group) {
  if (const auto problem = find_problem(params, group))
    throw_bad_parameter(problem->param->name, problem->value, problem->rule);
}

}  // namespace detail
}  // namespace footfall::estimator
