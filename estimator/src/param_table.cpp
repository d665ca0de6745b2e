// What is derived from a parameter row (param_table.hpp): ranges, rules and values as text.
#include "footfall/estimator/param_table.hpp"

#include <cmath>
#include <cstdio>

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

}  // namespace

namespace detail {

std::string format_number(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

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

}  // namespace footfall::estimator
