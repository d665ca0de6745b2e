// The parameter tables (the estimator's, the Kalman filter's, the plant's, the controller's) as
// Markdown (scenarios/README.md's tables are this text; a test compares them) and as a run's
// JSON record.
#include "footfall/control/parameters.hpp"
#include "footfall/estimator/parameters.hpp"
#include "footfall/model/plant_parameters.hpp"
#include "footfall/scenarios/json.hpp"
#include "footfall/scenarios/scenario_file.hpp"
#include "footfall/scenarios/simulation.hpp"

namespace footfall::scenarios {
namespace {

namespace fe = footfall::estimator;
namespace fm = footfall::model;
namespace fc = footfall::control;

template <class P, class G>
std::string_view type_name(const fe::ParamRow<P, G>& p) {
  switch (p.kind) {
    case fe::ParamKind::kReal: return "number";
    case fe::ParamKind::kInteger: return "integer";
    case fe::ParamKind::kBoolean: return "bool";
    case fe::ParamKind::kChoice: return "string";
  }
  return "";
}

template <class P, class G>
std::string allowed_values(const fe::ParamRow<P, G>& p) {
  if (p.kind != fe::ParamKind::kChoice) return fe::range_text(p);
  std::string s;
  for (std::size_t i = 0; i < p.choices.size(); ++i) {
    if (i > 0) s += ", ";
    s += p.choices[i];
  }
  return s;
}

template <class P, class G>
std::string table(std::span<const fe::ParamRow<P, G>> rows) {
  std::string s = "| name | type | unit | default | range | meaning |\n|---|---|---|---|---|---|\n";
  for (const fe::ParamRow<P, G>& p : rows) {
    s += "| `";
    s += p.name;
    s += "` | ";
    s += type_name(p);
    s += " | ";
    s += p.unit;
    s += " | ";
    s += fe::value_text(p, fe::default_value(p));
    s += " | ";
    s += allowed_values(p);
    s += " | ";
    s += p.doc;
    if (!p.scenario) s += " (an FMU parameter, not a scenario key: the loop sets it)";
    s += " |\n";
  }
  return s;
}

// The vector rows' lines of the same table: type "N numbers", default "(a, b, c)".
template <class P, class G>
std::string vector_lines(std::span<const fe::VectorParamRow<P, G>> rows) {
  const P defaults{};
  std::string s;
  for (const fe::VectorParamRow<P, G>& p : rows) {
    s += "| `";
    s += p.name;
    s += "` | ";
    s += std::to_string(p.size);
    s += " numbers | ";
    s += p.unit;
    s += " | (";
    for (int i = 0; i < p.size; ++i) {
      if (i > 0) s += ", ";
      s += fe::detail::format_number(p.get(defaults, i));
    }
    s += ") | ";
    s += fe::detail::range_text(fe::ParamKind::kReal, p.range);
    s += " each | ";
    s += p.doc;
    s += " |\n";
  }
  return s;
}

// {"name": value, ...} over every row (numbers, true / false, a choice's name), then
// "name": [a, b, c] over every vector row.
template <class P, class G>
std::string values_json(std::span<const fe::ParamRow<P, G>> rows, const P& params,
                        std::span<const fe::VectorParamRow<P, G>> vectors = {}) {
  std::string s = "{";
  for (const fe::ParamRow<P, G>& p : rows) {
    if (s.size() > 1) s += ", ";
    s += json_string(p.name);
    s += ": ";
    const double v = p.get(params);
    switch (p.kind) {
      case fe::ParamKind::kBoolean: s += v != 0.0 ? "true" : "false"; break;
      case fe::ParamKind::kChoice: s += json_string(fe::value_text(p, v)); break;
      case fe::ParamKind::kInteger:
      case fe::ParamKind::kReal: s += json_number(v); break;
    }
  }
  for (const fe::VectorParamRow<P, G>& p : vectors) {
    if (s.size() > 1) s += ", ";
    s += json_string(p.name);
    s += ": [";
    for (int i = 0; i < p.size; ++i) {
      if (i > 0) s += ", ";
      s += json_number(p.get(params, i));
    }
    s += ']';
  }
  return s + "}";
}

}  // namespace

std::string parameters_json(const fm::PlantParams& plant, const fc::ControllerParams* controller,
                            const fe::EstimatorParams* estimator,
                            const fe::StateEstimatorParams* state_estimator) {
  std::string s = "{\"plant\": ";
  s += values_json(fm::plant_parameters(), plant, fm::plant_vector_parameters());
  s += ", \"controller\": ";
  s += controller != nullptr ? values_json(fc::controller_parameters(), *controller,
                                           fc::controller_vector_parameters())
                             : "null";
  s += ", \"estimator\": ";
  s += estimator != nullptr ? values_json(fe::estimator_parameters(), *estimator) : "null";
  s += ", \"state_estimator\": ";
  s += state_estimator != nullptr ? values_json(fe::state_estimator_parameters(), *state_estimator)
                                  : "null";
  return s + "}";
}

std::string estimator_parameters_markdown() {
  std::string s = "Under `estimator:`\n\n";
  s += table(fe::estimator_parameters());
  s += "\nUnder `sensors:` (the trunk-state Kalman filter, estimator/state_estimator.hpp)\n\n";
  s += table(fe::state_estimator_parameters());
  return s;
}

std::string controller_parameters_markdown() {
  return "Under `controller:` (control/parameters.hpp)\n\n" + table(fc::controller_parameters()) +
         vector_lines(fc::controller_vector_parameters());
}

std::string plant_parameters_markdown() {
  return "Keys from the file's root (model/plant_parameters.hpp)\n\n" + table(fm::plant_parameters()) +
         vector_lines(fm::plant_vector_parameters());
}

}  // namespace footfall::scenarios
