// The scenario file's plant-side sections (scenario_sections.hpp): terrain, robot, plant,
// sensors (with the Kalman filter's rows) and the estimator's model mismatch.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "footfall/model/legs.hpp"
#include "footfall/model/robot_description.hpp"
#include "footfall/scenarios/fmu_check.hpp"
#include "footfall/scenarios/robot_defaults.hpp"
#include "scenario_sections.hpp"

namespace footfall::scenarios::detail {

namespace fm = footfall::model;
namespace fc = footfall::control;

fm::TerrainSpec read_terrain(const Ctx& ctx, const YAML::Node& node, const std::string& path,
                             std::uint64_t default_seed, int depth) {
  if (++ctx.terrains > kMaxScenarioTerrains)
    fail_at(ctx, node.Mark(), path,
            "more than " + std::to_string(kMaxScenarioTerrains) +
                " terrains in the file (composite parts included)");
  Map m(ctx, node, path);
  if (node.IsNull()) return {};
  const int kind = choice(m, "kind", {"flat", "step", "boxes", "slope", "rough", "composite"});
  if (kind < 0) fail_at(ctx, m.mark(), path, "missing key 'kind' (flat, step, boxes, slope, rough, composite)");
  fm::TerrainSpec spec;
  const Range height = closed(-10, 10);
  switch (kind) {
    case 0: {
      fm::FlatParams p;
      number(m, "height", p.height, height, "m");
      spec.params = p;
      break;
    }
    case 1: {
      fm::StepParams p;
      number(m, "x_edge", p.x_edge, closed(-100, 100), "m");
      number(m, "height_before", p.height_before, height, "m");
      number(m, "height_after", p.height_after, height, "m");
      number(m, "smoothing_width", p.smoothing_width, closed(0, 1), "m");
      spec.params = p;
      break;
    }
    case 2: {
      fm::BoxesParams p;
      number(m, "base_height", p.base_height, height, "m");
      number(m, "edge_width", p.edge_width, closed(0, 1), "m");
      const YAML::Node* blocks = m.get("blocks");
      if (!blocks) fail_at(ctx, m.mark(), path, "missing key 'blocks' (a sequence of blocks)");
      if (!blocks->IsSequence())
        fail_at(ctx, blocks->Mark(), m.join("blocks"), "expected a sequence of blocks, got " + type_name(*blocks));
      if (blocks->size() > kMaxScenarioBlocks)
        fail_at(ctx, blocks->Mark(), m.join("blocks"),
                std::to_string(blocks->size()) + " blocks, more than " +
                    std::to_string(kMaxScenarioBlocks));
      for (size_t i = 0; i < blocks->size(); ++i) {
        const std::string bp = m.join("blocks") + "[" + std::to_string(i) + "]";
        Map b(ctx, (*blocks)[i], bp);
        fm::Block blk;
        const char* keys[] = {"x_min", "x_max", "y_min", "y_max", "top"};
        double* vals[] = {&blk.x_min, &blk.x_max, &blk.y_min, &blk.y_max, &blk.top};
        for (int j = 0; j < 5; ++j)
          if (!number(b, keys[j], *vals[j], j < 4 ? closed(-100, 100) : height, "m"))
            fail_at(ctx, b.mark(), bp, std::string("missing key '") + keys[j] + "'");
        b.done();
        if (!(blk.x_max > blk.x_min)) fail_at(ctx, b.key_mark("x_max"), bp + ".x_max", "must be > x_min");
        if (!(blk.y_max > blk.y_min)) fail_at(ctx, b.key_mark("y_max"), bp + ".y_max", "must be > y_min");
        p.blocks.push_back(blk);
      }
      spec.params = p;
      break;
    }
    case 3: {
      fm::SlopeParams p;
      double angle_deg = 0, h0 = 0;
      Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
      const bool has_angle = number(m, "angle_deg", angle_deg, open(-60, 60), "deg");
      const bool has_normal = vector3(m, "normal", normal, closed(-1e3, 1e3));
      number(m, "height_at_origin", h0, height, "m");
      if (has_angle && has_normal)
        fail_at(ctx, m.key_mark("normal"), m.join("normal"), "give either angle_deg or normal, not both");
      if (has_normal) {
        if (!(normal.z() > 0)) fail_at(ctx, m.key_mark("normal"), m.join("normal"), "must point up (z > 0)");
        p.normal = normal;
        p.height_at_origin = h0;
      } else {
        p = fm::SlopeParams::incline_along_x(angle_deg * std::numbers::pi / 180, h0);
      }
      spec.params = p;
      break;
    }
    case 4: {
      fm::RoughParams p;
      p.seed = default_seed;
      number(m, "amplitude", p.amplitude, closed(0, 0.2), "m");
      number(m, "correlation_length", p.correlation_length, lopen(0, 100), "m");
      integer(m, "seed", p.seed, 0, std::numeric_limits<long long>::max());
      if (integer(m, "num_waves", p.num_waves, 8, 4096) && p.num_waves % 8 != 0)
        fail_at(ctx, m.get("num_waves")->Mark(), m.join("num_waves"),
                "must be a multiple of 8, got " + std::to_string(p.num_waves));
      number(m, "mean_height", p.mean_height, height, "m");
      spec.params = p;
      break;
    }
    case 5: {
      if (depth > 8) fail_at(ctx, m.mark(), path, "composites nested too deeply");
      fm::CompositeParams p;
      const YAML::Node* parts = m.get("parts");
      if (!parts || !parts->IsSequence() || parts->size() == 0)
        fail_at(ctx, parts ? parts->Mark() : m.mark(), m.join("parts"),
                "a composite needs a non-empty sequence of terrains");
      for (size_t i = 0; i < parts->size(); ++i)
        p.parts.push_back(read_terrain(ctx, (*parts)[i], m.join("parts") + "[" + std::to_string(i) + "]",
                                       default_seed + i, depth + 1));
      spec.params = p;
      break;
    }
  }
  m.done();
  wrap(ctx, m.mark(), path, [&] { (void)fm::make_terrain(spec); });
  return spec;
}

void read_robot(const Ctx& ctx, const YAML::Node& node, SimulationConfig& cfg, RobotKeys& keys) {
  Map m(ctx, node, "robot");
  number(m, "stance_fraction", keys.stance_fraction, closed(0.3, 0.95));
  if (const YAML::Node* n = m.get("nominal_joints")) {
    const std::string path = "robot.nominal_joints";
    if (!n->IsSequence() || (n->size() != 3 && n->size() != 12))
      fail_at(ctx, n->Mark(), path,
              "expected 3 joint angles (abad, hip, knee; every leg) or 12 (leg-major FR, FL, RR, "
              "RL) [rad]");
    for (std::size_t i = 0; i < 12; ++i) {
      const YAML::Node e = (*n)[n->size() == 3 ? i % 3 : i];
      const double v = to_number(ctx, e, path + "[" + std::to_string(i % n->size()) + "]");
      check_range(ctx, e, path, v, closed(-10, 10), "rad");
      keys.nominal[static_cast<Eigen::Index>(i)] = v;
    }
    keys.nominal_given = true;
  }
  if (const YAML::Node* n = m.get("extra_joints")) {
    Map e(ctx, *n, "robot.extra_joints");
    auto values = [&](const char* key, const Range& r, std::string_view unit,
                      std::vector<double>& out) {
      const YAML::Node* v = e.get(key);
      if (!v) return;
      const std::string path = e.join(key);
      if (v->IsScalar()) {
        out = {to_number(ctx, *v, path)};
        check_range(ctx, *v, path, out[0], r, unit);
        return;
      }
      if (!v->IsSequence() || v->size() < 1 || v->size() > 64)
        fail_at(ctx, v->Mark(), path,
                "expected a number (every extra joint) or a sequence of 1 to 64 numbers (one per "
                "extra joint)");
      out.clear();
      for (std::size_t i = 0; i < v->size(); ++i) {
        const std::string at = path + "[" + std::to_string(i) + "]";
        out.push_back(to_number(ctx, (*v)[i], at));
        check_range(ctx, (*v)[i], at, out.back(), r, unit);
      }
    };
    values("nominal", closed(-10, 10), "rad", cfg.extra_joints.nominal);
    values("kp", closed(0, 1e5), "N m/rad", cfg.extra_joints.kp);
    values("kd", closed(0, 1e4), "N m s/rad", cfg.extra_joints.kd);
    e.done();
  }
  std::string urdf;
  if (string(m, "urdf", urdf) && urdf != "embedded") {
    if (urdf.empty())
      fail_at(ctx, m.get("urdf")->Mark(), "robot.urdf", "empty path (a URDF file, or embedded)");
    std::filesystem::path p(urdf);
    if (p.is_relative()) p = std::filesystem::path(ctx.base_dir) / p;
    // The error_code overload: a path the system refuses (e.g. too long) is an input error too.
    std::error_code ec;
    if (!std::filesystem::exists(p, ec))
      fail_at(ctx, m.get("urdf")->Mark(), "robot.urdf",
              (ec ? "cannot access (" + ec.message() + "): " : "no such file: ") + p.string());
    cfg.urdf = p.lexically_normal().string();
  }
  // The plant's drive and joint rows (model/plant_parameters.hpp: robot.*).
  read_rows(ctx, m, "robot", fm::plant_parameters(), cfg.plant);
  number(m, "default_foot_radius", cfg.legs.default_foot_radius, lopen(0, fm::kMaxFootRadius), "m");
  boolean(m, "balance_inertia", cfg.legs.balance_inertia);
  if (const YAML::Node* legs = m.get("legs")) {
    Map lm(ctx, *legs, "robot.legs");
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const std::string name(fm::kLegNames[leg]);
      const YAML::Node* ln = lm.get(name);
      if (!ln) continue;
      Map l(ctx, *ln, lm.join(name));
      string(l, "foot", cfg.legs.foot_links[leg]);
      if (const YAML::Node* j = l.get("joints")) {
        if (!j->IsSequence() || j->size() != 3)
          fail_at(ctx, j->Mark(), l.join("joints"),
                  "expected a sequence of 3 joint names (abad, hip, knee)");
        for (int k = 0; k < 3; ++k) {
          if (!(*j)[k].IsScalar())
            fail_at(ctx, (*j)[k].Mark(), l.join("joints"), "joint names must be strings");
          cfg.legs.joints[leg][k] = (*j)[k].Scalar();
        }
      }
      l.done();
    }
    lm.done();
  }
  m.done();
  // The robot file and leg map are checked now (cheap), not when the run starts.
  wrap(ctx, m.mark(), "robot", [&] {
    (void)fm::load_quadruped(cfg.urdf.empty() ? fm::embedded_cheetah3_urdf() : cfg.urdf, cfg.legs);
  });
  if (const YAML::Node* n = m.get("extra_joints")) {  // one value or one per extra joint
    const fm::RobotDescription robot =
        fm::load_quadruped(cfg.urdf.empty() ? fm::embedded_cheetah3_urdf() : cfg.urdf, cfg.legs);
    const std::size_t count = robot.extra_joints.size();
    if (count == 0)
      fail_at(ctx, n->Mark(), "robot.extra_joints",
              "the robot has no revolute joints outside its legs");
    const std::pair<const char*, const std::vector<double>*> given[] = {
        {"nominal", &cfg.extra_joints.nominal},
        {"kp", &cfg.extra_joints.kp},
        {"kd", &cfg.extra_joints.kd}};
    for (const auto& [key, v] : given) {
      if (v->empty() || v->size() == 1 || v->size() == count) continue;
      fail_at(ctx, (*n)[key].Mark(), std::string("robot.extra_joints.") + key,
              "expected 1 value or " + std::to_string(count) + " (one per extra joint, " +
                  robot.extra_joints.front().name + " first), got " + std::to_string(v->size()));
    }
  }
}

void refuse_joints_outside_legs(const Ctx& ctx, const YAML::Mark& mark, const SimulationConfig& cfg,
                                const std::string& section) {
  if (cfg.urdf.empty()) return;
  const fm::RobotDescription robot = fm::load_quadruped(cfg.urdf, cfg.legs);
  if (robot.extra_joints.empty()) return;
  fail_at(ctx, mark, section + ".backend",
          "the robot " + cfg.urdf + " has " + std::to_string(robot.extra_joints.size()) +
              " revolute joints outside the legs (first '" + robot.extra_joints.front().name +
              "'), the " + section + " FMU has 12 joint inputs (the legs'): run it with " +
              section + ": {backend: in_process}");
}

// plant: {backend: in_process | fmi2 | fmi3, fmu: PATH}: where the plant runs (simulation.hpp,
// PlantBackend); fmu (relative to the scenario file) replaces the build's plant FMU.
void read_plant(const Ctx& ctx, const YAML::Node& node, SimulationConfig& cfg) {
  Map m(ctx, node, "plant");
  read_fmu_backend(ctx, m, "plant", cfg.plant_backend, cfg.plant_fmu_path);
  // The FMU (given or the build's default) is checked now, not when the run starts.
  if (cfg.plant_backend != PlantBackend::kInProcess) {
    const std::string path = plant_fmu_file(cfg);
    const int version = cfg.plant_backend == PlantBackend::kFmi3 ? 3 : 2;
    if (const std::string why = fmu_file_problem(path, version); !why.empty())
      fail_at(ctx,
              m.has("fmu")       ? m.key_mark("fmu")
              : m.has("backend") ? m.key_mark("backend")
                                 : node.Mark(),
              m.has("fmu") ? "plant.fmu" : "plant.backend", path + ": " + why);
    refuse_joints_outside_legs(ctx, m.has("backend") ? m.key_mark("backend") : node.Mark(), cfg,
                               "plant");
  }
  m.done();
}

// sensors.state_estimator: the scenario rows of the Kalman filter's table
// (estimator/parameters.hpp, names "state_estimator.<key>").
void read_state_estimator(const Ctx& ctx, const YAML::Node& node, fe::StateEstimatorParams& se) {
  Map f(ctx, node, "sensors.state_estimator");
  if (f.has("kinematic_velocity_noise"))
    fail_at(ctx, f.key_mark("kinematic_velocity_noise"), "sensors.state_estimator.kinematic_velocity_noise",
            "is now kinematic_velocity_stance_std (and kinematic_velocity_swing_std for a swing leg)");
  constexpr std::string_view kPrefix = "state_estimator.";
  for (const fe::StateParamDef& row : fe::state_estimator_parameters())
    if (row.scenario) read_parameter(f, std::string(row.name.substr(kPrefix.size())), row, se);
  f.done();  // each row's range was checked as it was read; the table has no rule across rows
}

void read_sensors(const Ctx& ctx, const YAML::Node& node, SimulationConfig& cfg) {
  Map m(ctx, node, "sensors");
  // Trunk position/velocity for the estimator and the controller (simulation.hpp).
  const int trunk = choice(m, "trunk_state", {"kalman", "truth_noise"});
  if (trunk >= 0)
    cfg.trunk_state = trunk == 0 ? TrunkStateSource::kKalman : TrunkStateSource::kTruthNoise;
  if (const YAML::Node* n = m.get("state_estimator")) read_state_estimator(ctx, *n, cfg.state_estimator);
  // The plant's sensor rows (model/plant_parameters.hpp: sensors.*, sensors.noise.*, and
  // sensors.gear_ratio, one ratio per joint role for every leg); the cutoff's rule (below
  // Nyquist) is checked with the other plant rows in parse_scenario.
  read_rows(ctx, m, "sensors", fm::plant_parameters(), fm::plant_vector_parameters(), cfg.plant);
  m.done();
}

void read_mismatch(Map& m, fm::ModelMismatch& mm) {
  number(m, "mass_scale", mm.mass_scale, lopen(0, 10));
  number(m, "inertia_scale", mm.inertia_scale, lopen(0, 10));
  vector3(m, "com_offset", mm.com_offset_B, closed(-0.5, 0.5), "m");
  number(m, "added_damping", mm.added_damping, closed(0, 100), "N m s/rad");
  number(m, "added_friction", mm.added_friction, closed(0, 100), "N m");
  m.done();
}

}  // namespace footfall::scenarios::detail
