// The scenario file's third-party FMU sections (scenario_sections.hpp): an FMU in the
// estimator or the controller slot, its parameters and its port map.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "footfall/fmu/slot.hpp"
#include "footfall/scenarios/fmu_check.hpp"
#include "scenario_sections.hpp"

namespace footfall::scenarios::detail {
namespace {

// <slot>.parameters: each name checked against the FMU's parameters, its value read as the
// parameter's type asks and checked (connect_slot, footfall/fmu/slot.hpp).
std::vector<fmu::SlotParameter> read_fmu_parameters(const Ctx& ctx, const YAML::Node& node,
                                                    const fmu::ModelDescription& md,
                                                    const fmu::SlotSpec& spec,
                                                    const fmu::SlotPortMap& ports) {
  Map m(ctx, node, std::string(spec.name) + ".parameters");
  std::vector<fmu::SlotParameter> out;
  for (Map::Entry& e : m.entries()) {
    e.used = true;
    const std::string path = m.join(e.key);
    fmu::SlotParameter p;
    p.name = e.key;
    try {
      p.kind = fmu::slot_parameter_kind(fmu::slot_parameter(md, e.key));
    } catch (const fmu::FmuError& err) {
      fail_at(ctx, e.key_node.Mark(), path, err.what());
    }
    const YAML::Node& v = e.value;
    if (!v.IsScalar() || v.Tag() == "!")
      fail_at(ctx, v.Mark(), path, "expected a scalar value, got " + type_name(v));
    switch (p.kind) {
      case fmu::SlotParameter::Kind::kNumber:
        p.number = to_number(ctx, v, path);
        break;
      case fmu::SlotParameter::Kind::kBoolean:
        try {
          p.boolean = v.as<bool>();
        } catch (const YAML::Exception&) {
          fail_at(ctx, v.Mark(), path, "expected true or false, got " + quote(v.Scalar()));
        }
        break;
      case fmu::SlotParameter::Kind::kString:
        p.text = v.Scalar();
        break;
    }
    try {
      fmu::connect_slot(md, spec, {p}, ports);  // the type's own checks (an Int32 takes integers)
    } catch (const fmu::FmuError& err) {
      fail_at(ctx, v.Mark(), path, err.what());
    }
    out.push_back(std::move(p));
  }
  return out;
}

// A slot's section {external_fmu: PATH, parameters: {...}} (the key spec.name: estimator,
// controller): footfall's own keys of the section refused, PATH taken relative to the scenario
// file's directory, the FMU's modelDescription read and connected to the slot (then `check`,
// which throws FmuError for what this run needs beyond the slot), its parameters read.
struct ExternalFmu {
  std::string path;
  std::vector<fmu::SlotParameter> parameters;
  fmu::SlotPortMap ports;
};

// <slot>.ports: {port: FMU variable name, ...} (fmu::SlotPortMap), checked by connect_slot.
fmu::SlotPortMap read_port_map(const Ctx& ctx, const YAML::Node& node, const std::string& path) {
  Map m(ctx, node, path);
  fmu::SlotPortMap ports;
  for (Map::Entry& e : m.entries()) {
    e.used = true;
    if (!e.value.IsScalar() || e.value.Tag() == "!")
      fail_at(ctx, e.value.Mark(), m.join(e.key), "expected an FMU variable name, got " + type_name(e.value));
    ports.emplace_back(e.key, e.value.Scalar());
  }
  return ports;
}
ExternalFmu read_external_fmu(const Ctx& ctx, Map& m, const fmu::SlotSpec& spec,
                              const std::function<void(const fmu::SlotConnection&)>& check) {
  const std::string section(spec.name);
  std::string not_used = "not used with external_fmu (footfall's " + section;
  not_used += " settings do not apply to another FMU; set the FMU's own parameters under ";
  not_used += section;
  not_used += ".parameters)";
  for (const Map::Entry& e : m.entries())
    if (e.key != "external_fmu" && e.key != "parameters" && e.key != "ports")
      fail_at(ctx, e.key_node.Mark(), m.join(e.key), not_used);
  ExternalFmu out;
  string(m, "external_fmu", out.path);
  std::filesystem::path p(out.path);
  if (p.is_relative()) p = std::filesystem::path(ctx.base_dir) / p;
  out.path = p.lexically_normal().string();
  const YAML::Mark mark = m.key_mark("external_fmu");
  const std::string key = section + ".external_fmu";
  fmu::ModelDescription md;
  if (const std::string why = read_fmu_description(out.path, md); !why.empty())
    fail_at(ctx, mark, key, out.path + ": " + why);
  const YAML::Mark ports_mark = m.key_mark("ports");
  if (const YAML::Node* n = m.get("ports")) out.ports = read_port_map(ctx, *n, section + ".ports");
  try {
    check(fmu::connect_slot(md, spec, {}, out.ports));
  } catch (const fmu::FmuError& err) {
    const bool map_entry = std::string_view(err.what()).starts_with("port map: ");
    fail_at(ctx, map_entry ? ports_mark : mark, map_entry ? section + ".ports" : key,
            out.path + ": " + err.what());
  }
  if (const YAML::Node* n = m.get("parameters"))
    out.parameters = read_fmu_parameters(ctx, *n, md, spec, out.ports);
  m.done();
  return out;
}

// estimator: {external_fmu: PATH, parameters: {...}}: any contact-estimator FMU in the
// estimator slot (EstimatorBackend::kExternalFmu); footfall's estimator keys do not apply.

}  // namespace

int read_fmu_backend_index(const Ctx& ctx, Map& m, const std::string& section, int current,
                           std::string& fmu_path) {
  const int given = choice(m, "backend", {"in_process", "fmi2", "fmi3"});
  const int backend = given >= 0 ? given : current;
  if (string(m, "fmu", fmu_path)) {
    const std::string key = section + ".fmu";
    if (backend == 0) fail_at(ctx, m.key_mark("fmu"), key, "needs backend: fmi2 or fmi3");
    std::filesystem::path p(fmu_path);
    if (p.is_relative()) p = std::filesystem::path(ctx.base_dir) / p;
    std::error_code ec;
    if (!std::filesystem::exists(p, ec))
      fail_at(ctx, m.key_mark("fmu"), key,
              (ec ? "cannot access (" + ec.message() + "): " : "no such file: ") + p.string());
    fmu_path = p.lexically_normal().string();
  }
  return backend;
}

void read_external_estimator(const Ctx& ctx, Map& m, SimulationConfig& cfg, bool event_mode) {
  ExternalFmu ext =
      read_external_fmu(ctx, m, fmu::estimator_slot(), [&](const fmu::SlotConnection& c) {
        if (event_mode && !c.outputs[static_cast<int>(fmu::SlotOutput::kMode)].present)
          throw fmu::FmuError(
              "the FMU has no output 'mode' (Int32[4], the per-leg FSM mode) that "
              "the event-based controller acts on: run it in timed mode");
      });
  cfg.estimator_backend = EstimatorBackend::kExternalFmu;
  cfg.fmu_path = std::move(ext.path);
  cfg.fmu_parameters = std::move(ext.parameters);
  cfg.fmu_ports = std::move(ext.ports);
}

// controller: {external_fmu: PATH, parameters: {...}}: any controller FMU in the controller
// slot (ControllerBackend::kExternalFmu); footfall's controller keys do not apply.
void read_external_controller(const Ctx& ctx, Map& m, SimulationConfig& cfg) {
  ExternalFmu ext =
      read_external_fmu(ctx, m, fmu::controller_slot(), [](const fmu::SlotConnection&) {});
  cfg.controller_backend = ControllerBackend::kExternalFmu;
  cfg.controller_fmu_path = std::move(ext.path);
  cfg.controller_fmu_parameters = std::move(ext.parameters);
  cfg.controller_fmu_ports = std::move(ext.ports);
}

}  // namespace footfall::scenarios::detail
