// The controller's parameter table (parameters.hpp): the range check over its rows.
#include "footfall/control/parameters.hpp"

namespace footfall::control {

std::optional<std::string> find_problem(const ControllerParams& params) {
  const auto problem = [](std::string_view name, double value, const std::string& rule) {
    std::string s = "parameter ";
    s += name;
    s += " = ";
    s += estimator::detail::format_number(value);
    s += " is outside its range: must be ";
    s += rule;
    return s;
  };
  if (const auto p =
          estimator::row_problem(controller_parameters(), params, std::optional<ControllerGroup>{}))
    return problem(p->param->name, p->value, p->rule);
  for (const ControllerVectorDef& row : controller_vector_parameters()) {
    if (const auto bad = estimator::vector_problem(row, params)) {
      std::string name(row.name);
      name += '[';
      name += std::to_string(bad->first);
      name += ']';
      return problem(name, bad->second,
                     estimator::detail::rule_text(estimator::ParamKind::kReal, row.range, row.unit, {}));
    }
  }
  return std::nullopt;
}

}  // namespace footfall::control
