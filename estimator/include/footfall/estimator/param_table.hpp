// Parameter tables: the row type every unit's table is made of (the estimator's and the
// Kalman filter's in parameters.hpp, the plant's in footfall/model/plant_parameters.hpp), and
// what is derived from a row (its range and rule as text, a value as text, whether a value is
// allowed, the first bad row of a struct).
//
// Conventions
// - A table is an array of ParamRow<P, G> over one struct P; G names the row's group (the part
//   of P a sub-struct's validate() checks, or the section of a scenario file).
// - `name` is the parameter's one name: the scenario file's key path (a dot is a nested map),
//   `--set`, the FMU variable (FMI structured naming), and every message.
// - `unit` is an FMI unit string ("m2" is m^2, "N.m" is N m); "" = dimensionless.
// - A range [lo, hi] with open or closed ends; infinite ends are written as such. The value
//   must also be finite. kInteger values are whole numbers in the range; kBoolean is 0 or 1;
//   kChoice is an index into `choices` (the FMU variable is that Int32, a scenario file writes
//   the choice's name).
// - get / set convert the member to and from double (exact for every kind: integers below
//   2^53, booleans, choice indices).
// - `scenario`: false for rows the loop sets itself (e.g. sample_period); FMU parameters only.
// - The defaults are the struct's: default_value(row) = row.get(P{}).
#pragma once

#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>

namespace footfall::estimator {

enum class ParamKind : int { kReal, kInteger, kBoolean, kChoice };

struct ParamRange {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;
  constexpr bool contains(double v) const {
    if (!(v == v) || v == std::numeric_limits<double>::infinity() ||
        v == -std::numeric_limits<double>::infinity())
      return false;
    return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
  }
};

// One row of a parameter table over the struct P, in group G.
template <class P, class G>
struct ParamRow {
  std::string_view name;
  ParamKind kind;
  G group;
  std::string_view unit;
  ParamRange range;
  std::span<const std::string_view> choices;  // kChoice only
  std::string_view doc;
  double (*get)(const P&);
  void (*set)(P&, double);
  bool scenario = true;
};

// A row of `size` numbers (a 3-vector of gains), each element in `range`: a scenario file
// writes a sequence of `size` numbers, the JSON an array. Element i through get / set (i <
// size). Used where a unit's setting is a vector (the controller's gains); not an FMU
// variable.
template <class P, class G>
struct VectorParamRow {
  std::string_view name;
  G group;
  std::string_view unit;
  ParamRange range;
  int size;
  std::string_view doc;
  double (*get)(const P&, int);
  void (*set)(P&, int, double);
};

namespace detail {
inline constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr ParamRange closed(double lo, double hi) { return {lo, hi, false, false}; }
constexpr ParamRange open(double lo, double hi) { return {lo, hi, true, true}; }
constexpr ParamRange lopen(double lo, double hi) { return {lo, hi, true, false}; }  // (lo, hi]
constexpr ParamRange ropen(double lo, double hi) { return {lo, hi, false, true}; }  // [lo, hi)

std::string range_text(ParamKind kind, const ParamRange& range);
std::string rule_text(ParamKind kind, const ParamRange& range, std::string_view unit,
                      std::span<const std::string_view> choices);
std::string value_text(ParamKind kind, const ParamRange& range,
                       std::span<const std::string_view> choices, double v);
bool allowed(ParamKind kind, const ParamRange& range, std::size_t num_choices, double v);
// Short form of a number for messages and scenario files (%.10g).
std::string format_number(double v);
}  // namespace detail

// A row's accessor pair over one member (P is a type name: it cannot be parenthesized).
// NOLINTBEGIN(bugprone-macro-parentheses)
#define FOOTFALL_PARAM_ACCESS_OF(P, member)                  \
  [](const P& p) { return static_cast<double>(p.member); }, \
      [](P& p, double v) { p.member = static_cast<decltype(p.member)>(v); }
// NOLINTEND(bugprone-macro-parentheses)

// A vector row's accessor pair over one Eigen member (element i).
// NOLINTBEGIN(bugprone-macro-parentheses)
#define FOOTFALL_VECTOR_ACCESS_OF(P, member)              \
  [](const P& p, int i) { return p.member[i]; }, [](P& p, int i, double v) { p.member[i] = v; }
// NOLINTEND(bugprone-macro-parentheses)

// The row named `name`, or nullptr.
template <class P, class G>
constexpr const ParamRow<P, G>* find_row(std::span<const ParamRow<P, G>> rows,
                                         std::string_view name) {
  for (const ParamRow<P, G>& p : rows)
    if (p.name == name) return &p;
  return nullptr;
}

template <class P, class G>
constexpr double default_value(const ParamRow<P, G>& p) {
  return p.get(P{});
}

// The range alone: "(0, 100]", "> 0", "[1, 1048576]" (kReal, kInteger), "" otherwise.
template <class P, class G>
std::string range_text(const ParamRow<P, G>& p) {
  return detail::range_text(p.kind, p.range);
}
// "in (0, 100] m2" (kReal, kInteger), "true or false", "0 (continuous), 1 (discrete) or 2
// (integral)".
template <class P, class G>
std::string rule_text(const ParamRow<P, G>& p) {
  return detail::rule_text(p.kind, p.range, p.unit, p.choices);
}
// A value as written in a scenario file: the number (%.10g), true / false, or the choice name.
template <class P, class G>
std::string value_text(const ParamRow<P, G>& p, double v) {
  return detail::value_text(p.kind, p.range, p.choices, v);
}
// Whether v is allowed for the row on its own (range, finiteness, whole number, choice index).
template <class P, class G>
bool allowed(const ParamRow<P, G>& p, double v) {
  return detail::allowed(p.kind, p.range, p.choices.size(), v);
}

// A value a row does not allow, or one that breaks a rule across rows.
template <class P, class G>
struct ParamProblem {
  const ParamRow<P, G>* param;  // the row the message names
  double value;
  std::string rule;  // what the value must be: "in (0, 100] m2", "< 500 Hz (Nyquist)"
};

// The first element of a vector row outside its range (or not finite), as a problem of the
// row: nullopt when every element is allowed.
template <class P, class G>
std::optional<std::pair<int, double>> vector_problem(const VectorParamRow<P, G>& row,
                                                     const P& params) {
  for (int i = 0; i < row.size; ++i)
    if (const double v = row.get(params, i); !row.range.contains(v)) return std::pair{i, v};
  return std::nullopt;
}

// The first row (of `group` when given) whose value in `params` is not allowed.
template <class P, class G>
std::optional<ParamProblem<P, G>> row_problem(std::span<const ParamRow<P, G>> rows,
                                              const P& params, std::optional<G> group) {
  for (const ParamRow<P, G>& p : rows) {
    if (group && p.group != *group) continue;
    const double v = p.get(params);
    if (!allowed(p, v)) return ParamProblem<P, G>{&p, v, rule_text(p)};
  }
  return std::nullopt;
}

}  // namespace footfall::estimator
