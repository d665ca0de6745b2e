// The scenario file's section readers shared by its translation units (scenario_file.cpp:
// the file, the estimator, controller, gait and expectations; scenario_plant_sections.cpp:
// terrain, robot, plant, sensors, mismatch; scenario_fmu_sections.cpp: third-party FMUs in the
// estimator and controller slots), and the parameter-table readers they use. Private to
// scenarios/src; the YAML primitives are yaml_reader.hpp.
#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <algorithm>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "footfall/control/parameters.hpp"
#include "footfall/estimator/param_table.hpp"
#include "footfall/model/terrain.hpp"
#include "footfall/scenarios/scenario_file.hpp"
#include "footfall/scenarios/simulation.hpp"
#include "yaml_reader.hpp"

namespace footfall::scenarios::detail {

namespace fe = footfall::estimator;

// One row of a parameter table from `m` under its key (the name's last part).
template <class P, class G>
void read_parameter(Map& m, const std::string& key, const fe::ParamRow<P, G>& row, P& e) {
  switch (row.kind) {
    case fe::ParamKind::kReal: {
      double v = 0;
      if (number(m, key, v, row.range, row.unit)) row.set(e, v);
      return;
    }
    case fe::ParamKind::kInteger: {
      long long v = 0;
      if (integer(m, key, v, static_cast<long long>(row.range.lo), static_cast<long long>(row.range.hi)))
        row.set(e, static_cast<double>(v));
      return;
    }
    case fe::ParamKind::kBoolean: {
      bool v = false;
      if (boolean(m, key, v)) row.set(e, v ? 1.0 : 0.0);
      return;
    }
    case fe::ParamKind::kChoice: {
      const std::vector<std::string> names(row.choices.begin(), row.choices.end());
      if (const int v = choice(m, key, names); v >= 0) row.set(e, v);
      return;
    }
  }
}

// A vector row (3 numbers) from `m` under its key.
template <class P, class G>
void read_parameter(Map& m, const std::string& key, const fe::VectorParamRow<P, G>& row, P& e) {
  if (row.size != 3) throw std::logic_error("read_parameter: vector rows have 3 elements");
  Eigen::Vector3d v(row.get(e, 0), row.get(e, 1), row.get(e, 2));
  if (vector3(m, key, v, row.range, row.unit))
    for (int i = 0; i < 3; ++i) row.set(e, i, v[i]);
}

// Every scenario row of `rows` and `vectors` whose name is under `prefix` ("" : every row;
// "contact": the rows "contact.*"), each by its key path below m (a dot is a nested map, read
// as its own Map and closed: unknown keys there fail). hook(section, map) runs on each nested
// map before it is closed, for the keys there that are not rows.
struct NoHook {
  void operator()(const std::string& /*section*/, Map& /*map*/) const {}
};
template <class P, class G, class Hook = NoHook>
void read_rows(const Ctx& ctx, Map& m, const std::string& prefix,
               std::span<const fe::ParamRow<P, G>> rows,
               std::span<const fe::VectorParamRow<P, G>> vectors, P& p, Hook hook = {}) {
  const std::string lead = prefix.empty() ? prefix : prefix + ".";
  std::vector<std::string> sections;
  const auto visit = [&](const auto& row, bool scenario) {
    if (!scenario || !row.name.starts_with(lead)) return;
    const std::string_view rest = row.name.substr(lead.size());
    const std::size_t dot = rest.find('.');
    if (dot == std::string_view::npos) {
      read_parameter(m, std::string(rest), row, p);
    } else if (std::find(sections.begin(), sections.end(), rest.substr(0, dot)) == sections.end()) {
      sections.emplace_back(rest.substr(0, dot));
    }
  };
  for (const fe::ParamRow<P, G>& row : rows) visit(row, row.scenario);
  for (const fe::VectorParamRow<P, G>& row : vectors) visit(row, true);
  for (const std::string& section : sections) {
    const YAML::Node* n = m.get(section);
    if (n == nullptr) continue;
    Map s(ctx, *n, m.join(section));
    read_rows(ctx, s, lead + section, rows, vectors, p, hook);
    hook(section, s);
    s.done();
  }
}
template <class P, class G, class Hook = NoHook>
void read_rows(const Ctx& ctx, Map& m, const std::string& prefix,
               std::span<const fe::ParamRow<P, G>> rows, P& p, Hook hook = {}) {
  read_rows(ctx, m, prefix, rows, std::span<const fe::VectorParamRow<P, G>>{}, p, hook);
}

// terrain: {type: flat | ..., ...} at `path` (composite parts recurse with depth + 1).
footfall::model::TerrainSpec read_terrain(const Ctx& ctx, const YAML::Node& node,
                                          const std::string& path, std::uint64_t default_seed,
                                          int depth);

// The robot keys that steer the derivation (robot_defaults.hpp) rather than set a field.
struct RobotKeys {
  double stance_fraction = 0.7;
  bool nominal_given = false;
  control::JointVector nominal = control::JointVector::Zero();
};
void read_robot(const Ctx& ctx, const YAML::Node& node, SimulationConfig& cfg, RobotKeys& keys);

// The plant and estimator FMUs have the 12 leg joints only: another robot with joints outside
// the legs (an arm) is refused at `section`.backend (robot.urdf was read and checked before).
void refuse_joints_outside_legs(const Ctx& ctx, const YAML::Mark& mark, const SimulationConfig& cfg,
                                const std::string& section);
void read_plant(const Ctx& ctx, const YAML::Node& node, SimulationConfig& cfg);
void read_sensors(const Ctx& ctx, const YAML::Node& node, SimulationConfig& cfg);
void read_mismatch(Map& m, footfall::model::ModelMismatch& mm);

// <section>.backend (in_process | fmi2 | fmi3) and <section>.fmu (a path relative to the
// scenario file's directory, which must exist, only with an FMU backend; stored normalized in
// fmu_path): the backend's index, 0 in process, 1 FMI 2, 2 FMI 3 (`current` when not given).
int read_fmu_backend_index(const Ctx& ctx, Map& m, const std::string& section, int current,
                           std::string& fmu_path);
// The same into `backend`, an enum with kInProcess, kFmi2, kFmi3 (PlantBackend,
// EstimatorBackend).
template <class Backend>
void read_fmu_backend(const Ctx& ctx, Map& m, const std::string& section, Backend& backend,
                      std::string& fmu_path) {
  const Backend all[] = {Backend::kInProcess, Backend::kFmi2, Backend::kFmi3};
  const int current = backend == Backend::kFmi3 ? 2 : backend == Backend::kFmi2 ? 1 : 0;
  backend = all[read_fmu_backend_index(ctx, m, section, current, fmu_path)];
}

// estimator: {external_fmu: PATH, parameters: {...}, ports: {...}} and the same for the
// controller: a third-party FMU in the slot (scenario_fmu_sections.cpp).
void read_external_estimator(const Ctx& ctx, Map& m, SimulationConfig& cfg, bool event_mode);
void read_external_controller(const Ctx& ctx, Map& m, SimulationConfig& cfg);

}  // namespace footfall::scenarios::detail
