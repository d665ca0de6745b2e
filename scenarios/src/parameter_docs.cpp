// The estimator's parameter table as Markdown (scenarios/README.md's table is this text; a
// test compares them).
#include "footfall/estimator/parameters.hpp"
#include "footfall/scenarios/scenario_file.hpp"

namespace footfall::scenarios {
namespace {

namespace fe = footfall::estimator;

std::string_view type_name(const fe::ParamDef& p) {
  switch (p.kind) {
    case fe::ParamKind::kReal: return "number";
    case fe::ParamKind::kInteger: return "integer";
    case fe::ParamKind::kBoolean: return "bool";
    case fe::ParamKind::kChoice: return "string";
  }
  return "";
}

std::string allowed_values(const fe::ParamDef& p) {
  if (p.kind != fe::ParamKind::kChoice) return fe::range_text(p);
  std::string s;
  for (std::size_t i = 0; i < p.choices.size(); ++i) {
    if (i > 0) s += ", ";
    s += p.choices[i];
  }
  return s;
}

}  // namespace

std::string estimator_parameters_markdown() {
  std::string s = "| name | type | unit | default | range | meaning |\n|---|---|---|---|---|---|\n";
  for (const fe::ParamDef& p : fe::estimator_parameters()) {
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

}  // namespace footfall::scenarios
