// The scenario file reader (scenario_file.hpp): parse_scenario over the file's sections (the
// estimator, controller, gait, command, detection and expectations here; terrain, robot, plant
// and sensors in scenario_plant_sections.cpp; third-party FMU slots in
// scenario_fmu_sections.cpp), --set overrides, and reading a file (regular files only, size-bounded).
#include "footfall/scenarios/scenario_file.hpp"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <numbers>
#include <set>
#include <sstream>

#include "footfall/control/parameters.hpp"
#include "footfall/estimator/parameters.hpp"
#include "footfall/model/legs.hpp"
#include "footfall/model/robot_description.hpp"
#include "footfall/model/terrain.hpp"
#include "footfall/scenarios/fmu_check.hpp"
#include "footfall/scenarios/robot_defaults.hpp"
#include "scenario_sections.hpp"
#include "yaml_reader.hpp"

namespace footfall::scenarios {

namespace fm = footfall::model;
namespace fe = footfall::estimator;
namespace fc = footfall::control;

namespace {

std::string locate(const std::string& file, int line, int column) {
  std::string s = file;
  if (line > 0) s += ":" + std::to_string(line) + ":" + std::to_string(column);
  return s;
}

}  // namespace

ScenarioError::ScenarioError(std::string file, int line, int column, std::string key,
                             std::string message)
    : std::runtime_error(locate(file, line, column) + ": " +
                         (key.empty() ? std::string() : key + ": ") + message),
      file_(std::move(file)),
      key_(std::move(key)),
      message_(std::move(message)),
      line_(line),
      column_(column) {}

std::string format_number(double v) { return estimator::detail::format_number(v); }

std::string_view mode_key(fc::ControlMode mode) {
  return mode == fc::ControlMode::kEventBased ? "event" : "timed";
}

// ---------------------------------------------------------------------------------------------
// Sections (the YAML reading primitives: yaml_reader.hpp)

namespace {

using namespace detail;  // NOLINT(google-build-using-namespace): this file's own reader

fc::GaitParams read_gait(const Ctx& ctx, const YAML::Node& node) {
  Map m(ctx, node, "gait");
  const std::vector<std::string> names = {"stand", "trot", "pace", "bound", "walk"};
  const fc::GaitType types[] = {fc::GaitType::kStand, fc::GaitType::kTrot, fc::GaitType::kPace,
                                fc::GaitType::kBound, fc::GaitType::kWalk};
  const int type = choice(m, "type", names);
  fc::GaitParams g = fc::GaitParams::make(type < 0 ? fc::GaitType::kTrot : types[type]);
  number(m, "t0", g.t0_s, closed(0, 1e4), "s");
  number(m, "period", g.period_s, closed(0.05, 10), "s");  // >= 50 samples per cycle at 1 kHz
  number(m, "duty", g.duty, lopen(0, 1));
  if (const YAML::Node* o = m.get("offsets")) {
    if (!o->IsSequence() || o->size() != kNumLegs)
      fail_at(ctx, o->Mark(), "gait.offsets", "expected a sequence of 4 numbers (FR, FL, RR, RL)");
    for (int i = 0; i < kNumLegs; ++i) {
      const std::string p = "gait.offsets[" + std::to_string(i) + "]";
      const double v = to_number(ctx, (*o)[i], p);
      check_range(ctx, (*o)[i], p, v, ropen(0, 1), "");
      g.offsets[i] = v;
    }
  }
  m.done();
  wrap(ctx, m.mark(), "gait", [&] { g.validate(); });
  return g;
}

void read_command(Map& m, fc::Command& c) {
  number(m, "v_forward", c.v_forward, closed(-3, 3), "m/s");
  number(m, "v_lateral", c.v_lateral, closed(-2, 2), "m/s");
  number(m, "yaw_rate", c.yaw_rate, closed(-3, 3), "rad/s");
  number(m, "body_height", c.body_height, closed(0.05, 1.5), "m");
  m.done();
}

void read_controller(const Ctx& ctx, const YAML::Node& node, SimulationConfig& cfg,
                     std::optional<fc::ControlMode>& mode) {
  fc::ControllerParams& c = cfg.controller;
  Map m(ctx, node, "controller");
  if (m.has("external_fmu")) {
    read_external_controller(ctx, m, cfg);
    return;
  }
  if (m.has("parameters"))
    fail_at(ctx, m.key_mark("parameters"), "controller.parameters",
            "sets an external FMU's parameters: only with controller.external_fmu");
  const int md = choice(m, "mode", {"timed", "event"});
  if (md >= 0) mode = md == 0 ? fc::ControlMode::kTimed : fc::ControlMode::kEventBased;
  // Every row of the controller's table (control/parameters.hpp).
  read_rows(ctx, m, "", fc::controller_parameters(), fc::controller_vector_parameters(), c);
  m.done();
}

// hysteresis.enabled: false gives one threshold (off_level = on_level); a scenario-file
// convenience, not a parameter.
void read_hysteresis_switch(Map& h, fe::EstimatorParams& e) {
  bool enabled = true;
  boolean(h, "enabled", enabled);
  if (enabled) return;
  if (h.has("off_level"))
    fail_at(h.ctx(), h.key_mark("off_level"), "estimator.hysteresis.off_level",
            "not used when enabled is false (one threshold: on_level)");
  e.hysteresis.off_level = e.hysteresis.on_level;
}

// The mark of the value of key `name` ("a.b": key b of map a) under `node`; when it is not
// given, the mark of the deepest map on its path.
YAML::Mark mark_of(const YAML::Node& node, std::string_view name, bool& given) {
  given = false;
  if (!node.IsMap()) return node.Mark();
  const std::size_t dot = name.find('.');
  const std::string first(name.substr(0, dot));
  for (auto it = node.begin(); it != node.end(); ++it) {
    const YAML::Node k = it->first;
    if (!k.IsScalar() || k.Scalar() != first) continue;
    const YAML::Node v = it->second;
    if (dot == std::string_view::npos) {
      given = true;
      return v.Mark();
    }
    const YAML::Mark inner = mark_of(v, name.substr(dot + 1), given);
    return given ? inner : k.Mark();
  }
  return node.Mark();
}

// A table's problem (a row's value, or a rule across rows) at the value of the key it names
// below `node` (`lead` + name), "(the default)" when that key was not given.
template <class P, class G>
[[noreturn]] void fail_problem(const Ctx& ctx, const YAML::Node& node, const std::string& lead,
                               const fe::ParamProblem<P, G>& problem) {
  bool given = false;
  const YAML::Mark mark = mark_of(node, problem.param->name, given);
  fail_at(ctx, mark, lead + std::string(problem.param->name),
          "must be " + problem.rule + ", got " + fe::value_text(*problem.param, problem.value) +
              (given ? "" : " (the default)"));
}

// Every scenario row of the estimator's parameter table (estimator/parameters.hpp) by its
// name, then the rules across rows, each failure at the key it names.
void read_estimator_parameters(const Ctx& ctx, const YAML::Node& node, Map& m, fe::EstimatorParams& e,
                               double dt) {
  if (m.has("covariance"))
    fail_at(ctx, m.key_mark("covariance"), "estimator.covariance",
            "is now estimator.fusion, with keys var_w, var_v1, var_v2 (the values are variances)");
  read_rows(ctx, m, "", fe::estimator_parameters(), e, [&e](const std::string& section, Map& s) {
    if (section == "hysteresis") read_hysteresis_switch(s, e);
  });
  e.observer.dt = dt;
  if (const auto problem = fe::find_problem(e)) fail_problem(ctx, node, "estimator.", *problem);
}

void read_estimator(const Ctx& ctx, const YAML::Node& node, SimulationConfig& cfg, double dt,
                    bool event_mode) {
  fe::EstimatorParams& e = cfg.estimator;
  Map m(ctx, node, "estimator");
  if (m.has("external_fmu")) {
    read_external_estimator(ctx, m, cfg, event_mode);
    return;
  }
  if (m.has("parameters"))
    fail_at(ctx, m.key_mark("parameters"), "estimator.parameters",
            "sets an external FMU's parameters: only with estimator.external_fmu");
  read_fmu_backend(ctx, m, "estimator", cfg.estimator_backend, cfg.fmu_path);
  // The FMU (given or the build's default) is checked now, not when the run starts.
  if (!cfg.fmu_path.empty() && cfg.estimator_backend != EstimatorBackend::kInProcess) {
    const int version = cfg.estimator_backend == EstimatorBackend::kFmi3 ? 3 : 2;
    if (const std::string why = fmu_file_problem(cfg.fmu_path, version); !why.empty())
      fail_at(ctx, m.key_mark("fmu"), "estimator.fmu", cfg.fmu_path + ": " + why);
  }
  if (cfg.estimator_backend != EstimatorBackend::kInProcess)
    refuse_joints_outside_legs(ctx, m.has("backend") ? m.key_mark("backend") : node.Mark(), cfg,
                               "estimator");
  read_estimator_parameters(ctx, node, m, e, dt);
  // The estimator's rotor model (a model option, not an estimator parameter).
  const int rotors = choice(m, "rotors", {"armature", "lumped", "exact"});
  if (rotors >= 0)
    cfg.estimator_rotors = rotors == 0   ? fm::RotorModel::kArmature
                           : rotors == 1 ? fm::RotorModel::kLumped
                                         : fm::RotorModel::kExact;
  m.done();
}

void read_detection(Map& m, DetectionOptions& d) {
  number(m, "match_window", d.match_window_s, closed(0, 1), "s");
  number(m, "min_stance", d.min_stance_s, closed(0, 1), "s");
  number(m, "bounce_gap", d.bounce_gap_s, closed(0, 1), "s");
  number(m, "paper_window", d.paper_window_s, closed(0, 10), "s");
  number(m, "schedule_window", d.schedule_window_s, closed(0, 1), "s");
  m.done();
}

// Keys "<metric>_<min|max>[_<unit>]" and "falls".
void read_expect(const Ctx& ctx, Map& m, Expectations& out, bool allow_modes,
                 Expectations* timed, Expectations* event) {
  std::map<std::string, std::pair<const MetricInfo*, bool>> keys;
  std::vector<std::string> known;
  for (const auto& mi : metric_table()) {
    if (mi.name == "falls") continue;
    for (const bool is_min : {true, false}) {
      // Appended piecewise: GCC 12's -Wrestrict misfires on `k += "_" + std::string(...)`
      // here (a known false positive of its string inlining).
      std::string k(mi.name);
      k += is_min ? "_min" : "_max";
      if (!mi.unit.empty()) {
        k += '_';
        k += mi.unit;
      }
      keys[k] = {&mi, is_min};
      known.push_back(k);
    }
  }
  known.emplace_back("falls");
  if (allow_modes) known.insert(known.end(), {"timed", "event"});
  for (auto& e : m.entries()) {
    e.used = true;
    const std::string path = m.join(e.key);
    if (allow_modes && (e.key == "timed" || e.key == "event")) {
      Map sub(ctx, e.value, path);
      read_expect(ctx, sub, e.key == "timed" ? *timed : *event, false, nullptr, nullptr);
      continue;
    }
    Bound b;
    b.line = e.key_node.Mark().line + 1;
    if (e.key == "falls") {
      const double v = to_number(ctx, e.value, path);
      if (v != 0 && v != 1) fail_at(ctx, e.value.Mark(), path, "must be 0 or 1, got " + format_number(v));
      b.metric = "falls";
      b.is_min = v == 1;
      b.limit = v;
      out.bounds.push_back(b);
      continue;
    }
    const auto it = keys.find(e.key);
    if (it == keys.end())
      fail_at(ctx, e.key_node.Mark(), path, "unknown expected metric" + suggest(e.key, known));
    const MetricInfo& mi = *it->second.first;
    b.metric = std::string(mi.name);
    b.is_min = it->second.second;
    b.limit = to_number(ctx, e.value, path);
    const bool fraction = mi.name == "accuracy" || mi.name == "leg_accuracy";
    const bool count = mi.unit.empty() && !fraction && mi.name.find("ratio") == std::string_view::npos;
    if (fraction) check_range(ctx, e.value, path, b.limit, closed(0, 1), "");
    if (count || mi.unit == "N" || mi.unit == "deg" || mi.unit == "m")
      check_range(ctx, e.value, path, b.limit, nonnegative(), mi.unit == "m_s" ? "m/s" : mi.unit);
    if (mi.name.find("ratio") != std::string_view::npos)
      check_range(ctx, e.value, path, b.limit, nonnegative(), "");
    out.bounds.push_back(b);
  }
}

}  // namespace

// ---------------------------------------------------------------------------------------------

SimulationConfig ScenarioFile::config_for(fc::ControlMode mode) const {
  SimulationConfig c = config;
  c.controller.mode = mode;
  c.name = name + "/" + std::string(mode_key(mode));
  return c;
}

Expectations ScenarioFile::expectations_for(fc::ControlMode mode) const {
  Expectations e = expect_common;
  const Expectations& extra = mode == fc::ControlMode::kEventBased ? expect_event : expect_timed;
  e.bounds.insert(e.bounds.end(), extra.bounds.begin(), extra.bounds.end());
  return e;
}

namespace {
// Events of a document, ignored: only where the next document starts matters.
class DocumentStarts final : public YAML::EventHandler {
 public:
  YAML::Mark start;
  void OnDocumentStart(const YAML::Mark& mark) override { start = mark; }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};
}  // namespace

YAML::Node load_single_document(const std::string& text, const std::string& source,
                                const std::string& what) {
  YAML::Node root = YAML::Load(text);
  std::istringstream in(text);
  YAML::Parser parser(in);
  DocumentStarts starts;
  if (parser.HandleNextDocument(starts) && parser.HandleNextDocument(starts)) {
    throw ScenarioError(source, starts.start.line + 1, starts.start.column + 1, "",
                        what + " holds one YAML document; found 2 (a second one after `---` "
                               "would be ignored)");
  }
  return root;
}

void set_yaml_key(const YAML::Node& root, const std::string& key, const std::string& value) {
  std::vector<std::string> parts;
  std::string cur;
  for (char c : key) {
    if (c == '.') {
      parts.push_back(cur);
      cur.clear();
    } else {
      cur.push_back(c);
    }
  }
  parts.push_back(cur);
  // (yaml-cpp: `node = other` assigns the value into the node; reset() rebinds the handle.)
  YAML::Node n;
  n.reset(root);
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    const YAML::Node child = n[parts[i]];
    if (!child.IsDefined() || !child.IsMap()) n[parts[i]] = YAML::Node(YAML::NodeType::Map);
    YAML::Node next = n[parts[i]];
    n.reset(next);
  }
  n[parts.back()] = YAML::Load(value);
}

ScenarioFile parse_scenario(const std::string& text, const std::string& source,
                            const std::string& base_dir, const ScenarioOverrides& overrides) {
  const Ctx ctx{source, base_dir, 0, &overrides};
  if (text.size() > kMaxScenarioBytes)
    throw ScenarioError(source, 0, 0, "",
                        "larger than the limit of " + std::to_string(kMaxScenarioBytes) +
                            " bytes");
  YAML::Node root;
  try {
    root = load_single_document(text, source, "a scenario file");
  } catch (const YAML::Exception& e) {
    fail_at(ctx, e.mark, "", "YAML syntax: " + e.msg);
  }
  if (!root.IsMap()) fail_at(ctx, root.Mark(), "", "a scenario file must be a map of sections, got " + type_name(root));
  for (const auto& [key, value] : overrides) {
    try {
      set_yaml_key(root, key, value);
    } catch (const YAML::Exception& e) {
      throw ScenarioError(source, 0, 0, key, "the value set on the command line is not YAML: " + e.msg);
    }
  }

  ScenarioFile sf;
  sf.path = source;
  sf.overrides = overrides;
  sf.name = std::filesystem::path(source).stem().string();
  SimulationConfig& cfg = sf.config;
  Map m(ctx, root, "");

  // Scalars first: other ranges depend on dt and duration.
  if (string(m, "name", sf.name)) {
    const YAML::Node* n = m.get("name");
    if (const std::string why = scenario_name_problem(sf.name); !why.empty())
      fail_at(ctx, n->Mark(), "name", why);
  } else if (const std::string why = scenario_name_problem(sf.name); !why.empty()) {
    fail_at(ctx, YAML::Mark::null_mark(), "name",
            "no `name:` given, and the file name's stem (the default) " + why);
  }
  string(m, "description", sf.description);
  cfg.name = sf.name;
  number(m, "dt", cfg.dt, closed(kMinScenarioDt, 0.01), "s");
  number(m, "duration", cfg.duration, lopen(0, 600), "s");
  number(m, "settle", cfg.settle, ropen(0, cfg.duration), "s");
  std::uint64_t seed = cfg.plant.sensors.seed;
  integer(m, "seed", seed, 0, std::numeric_limits<long long>::max());
  cfg.plant.sensors.seed = seed;
  cfg.plant.sensors.dt = cfg.dt;
  cfg.estimator.observer.dt = cfg.dt;
  cfg.detection.dt = cfg.dt;
  number(m, "initial_clearance", cfg.initial_clearance, ropen(0, 0.5), "m");
  number(m, "contact_force_threshold", cfg.contact_force_threshold, closed(0, 1e4), "N");
  number(m, "fall_height", cfg.fall_height, closed(0, 2), "m");
  number(m, "fall_angle_deg", cfg.fall_angle_deg, lopen(0, 180), "deg");
  boolean(m, "record_trace", cfg.record_trace);

  RobotKeys robot_keys;
  if (const YAML::Node* n = m.get("robot")) read_robot(ctx, *n, cfg, robot_keys);
  // Another robot than the embedded Cheetah 3: the controller, stand pose, contact stiffness,
  // tolerances and fall height derived from it (robot_defaults.hpp); keys given in this file
  // (the sections read below, and a top-level fall_height) override them.
  if (!cfg.urdf.empty()) {
    const double fall_height = cfg.fall_height;
    wrap(ctx, m.get("robot")->Mark(), "robot", [&] {
      const RobotDefaults d =
          derive_robot_defaults(fm::load_quadruped(cfg.urdf, cfg.legs), robot_keys.stance_fraction);
      apply_robot_defaults(d, cfg);
    });
    if (m.get("fall_height")) cfg.fall_height = fall_height;
  }
  if (robot_keys.nominal_given) cfg.nominal_joints = robot_keys.nominal;
  // The stance (given or derived) inside the URDF's joint limits while their spring is on
  // (robot_description.hpp leg_joint_outside_limits): checked now, not when the run starts.
  if (cfg.plant.joint_limit_scale > 0.0)
    wrap(ctx, m.get("robot") != nullptr ? m.get("robot")->Mark() : m.mark(), "robot.nominal_joints", [&] {
      const fm::RobotDescription robot =
          fm::load_quadruped(cfg.urdf.empty() ? fm::embedded_cheetah3_urdf() : cfg.urdf, cfg.legs);
      if (const auto bad =
              fm::leg_joint_outside_limits(robot, cfg.nominal_joints, cfg.plant.joint_limit_scale))
        throw std::invalid_argument(*bad);
    });
  if (const YAML::Node* n = m.get("contact")) {
    Map c(ctx, *n, "contact");
    if (c.has("foot_radius"))
      fail_at(ctx, c.key_mark("foot_radius"), "contact.foot_radius",
              "is not a key: the foot spheres are the robot's (the URDF's <collision><sphere>, "
              "else robot.default_foot_radius)");
    read_rows(ctx, c, "contact", fm::plant_parameters(), cfg.plant);
    c.done();
  }
  if (const YAML::Node* n = m.get("terrain")) cfg.terrain = read_terrain(ctx, *n, "terrain", seed, 0);
  if (const YAML::Node* n = m.get("gait")) cfg.controller.gait = read_gait(ctx, *n);
  if (const YAML::Node* n = m.get("command")) {
    Map c(ctx, *n, "command");
    read_command(c, cfg.command);
  }
  std::optional<fc::ControlMode> mode;
  if (const YAML::Node* n = m.get("controller")) read_controller(ctx, *n, cfg, mode);
  if (const YAML::Node* n = m.get("modes")) {
    if (mode)
      fail_at(ctx, n->Mark(), "modes", "give either controller.mode or modes, not both");
    if (!n->IsSequence() || n->size() < 1 || n->size() > 2)
      fail_at(ctx, n->Mark(), "modes", "expected a sequence of 1 or 2 modes (timed, event)");
    for (size_t i = 0; i < n->size(); ++i) {
      const YAML::Node e = (*n)[i];
      if (!e.IsScalar() || (e.Scalar() != "timed" && e.Scalar() != "event"))
        fail_at(ctx, e.Mark(), "modes[" + std::to_string(i) + "]",
                "must be timed or event, got " + (e.IsScalar() ? quote(e.Scalar()) : type_name(e)));
      const fc::ControlMode md = e.Scalar() == "event" ? fc::ControlMode::kEventBased : fc::ControlMode::kTimed;
      if (std::find(sf.modes.begin(), sf.modes.end(), md) != sf.modes.end())
        fail_at(ctx, e.Mark(), "modes[" + std::to_string(i) + "]", "mode given twice");
      sf.modes.push_back(md);
    }
  } else {
    sf.modes.push_back(mode.value_or(fc::ControlMode::kTimed));
  }
  cfg.controller.mode = sf.modes.front();
  if (cfg.controller_backend == ControllerBackend::kExternalFmu &&
      std::find(sf.modes.begin(), sf.modes.end(), fc::ControlMode::kEventBased) != sf.modes.end())
    fail_at(ctx, m.get("controller")->Mark(), "controller.external_fmu",
            "an external controller FMU runs in timed mode only (footfall's timed / event "
            "modes are its own controller's; the FMU gets the estimator's mode as an input)");
  if (const YAML::Node* n = m.get("estimator")) {
    const bool event =
        std::find(sf.modes.begin(), sf.modes.end(), fc::ControlMode::kEventBased) != sf.modes.end();
    read_estimator(ctx, *n, cfg, cfg.dt, event);
  }
  if (const YAML::Node* n = m.get("sensors")) read_sensors(ctx, *n, cfg);
  if (const YAML::Node* n = m.get("mismatch")) {
    Map c(ctx, *n, "mismatch");
    read_mismatch(c, cfg.mismatch);
  }
  if (const YAML::Node* n = m.get("integrator")) {
    Map c(ctx, *n, "integrator");
    read_rows(ctx, c, "integrator", fm::plant_parameters(), cfg.plant);
    c.done();
  }
  if (const YAML::Node* n = m.get("plant")) read_plant(ctx, *n, cfg);
  // The plant table's rule across rows, at the key it names (every row was checked as read).
  if (const auto problem = fm::find_problem(cfg.plant)) fail_problem(ctx, root, "", *problem);
  if (const YAML::Node* n = m.get("detection")) {
    Map c(ctx, *n, "detection");
    read_detection(c, cfg.detection);
  }
  if (const YAML::Node* n = m.get("expect")) {
    Map e(ctx, *n, "expect");
    read_expect(ctx, e, sf.expect_common, true, &sf.expect_timed, &sf.expect_event);
    const auto runs = [&](fc::ControlMode md) {
      return std::find(sf.modes.begin(), sf.modes.end(), md) != sf.modes.end();
    };
    if (e.has("timed") && !runs(fc::ControlMode::kTimed))
      fail_at(ctx, e.key_mark("timed"), "expect.timed", "the scenario does not run in timed mode");
    if (e.has("event") && !runs(fc::ControlMode::kEventBased))
      fail_at(ctx, e.key_mark("event"), "expect.event", "the scenario does not run in event mode");
  }
  m.done();

  // The structs' own checks on the assembled config (every run mode).
  for (const fc::ControlMode md : sf.modes) {
    const SimulationConfig c = sf.config_for(md);
    try {
      c.validate();
    } catch (const std::exception& ex) {
      throw ScenarioError(source, 0, 0, "", ex.what());
    }
  }
  return sf;
}

std::string scenario_name_problem(const std::string& name) {
  if (name.empty()) return "must not be empty";
  if (name.size() > kMaxScenarioNameLength)
    return "must be at most " + std::to_string(kMaxScenarioNameLength) + " characters, got " +
           std::to_string(name.size());
  for (std::size_t i = 0; i < name.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(name[i]);
    const bool ok = std::isalnum(c) != 0 || ((c == '.' || c == '_' || c == '-') && i > 0);
    if (!ok || c > 0x7f) {
      char buf[96];
      std::snprintf(buf, sizeof buf, "character %zu (byte 0x%02x) is not allowed", i + 1, c);
      return std::string(buf) + "; a name is 1 to " + std::to_string(kMaxScenarioNameLength) +
             " of A-Z a-z 0-9 . _ - starting with a letter or digit";
    }
  }
  return "";
}

ScenarioFile load_scenario_file(const std::string& path, const ScenarioOverrides& overrides) {
  // Not opened unless a regular file: a FIFO would block, a directory reads as nothing.
  std::error_code fec;
  const auto st = std::filesystem::status(path, fec);
  if (fec && st.type() != std::filesystem::file_type::not_found)
    throw ScenarioError(path, 0, 0, "", "cannot access the file: " + fec.message());
  if (st.type() == std::filesystem::file_type::not_found &&
      std::filesystem::is_symlink(std::filesystem::symlink_status(path, fec)))
    throw ScenarioError(path, 0, 0, "", "a dangling symbolic link (its target does not exist)");
  if (st.type() != std::filesystem::file_type::not_found &&
      st.type() != std::filesystem::file_type::regular)
    throw ScenarioError(path, 0, 0, "", "not a regular file (a FIFO, device or directory is refused)");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ScenarioError(path, 0, 0, "", "cannot open the file");
  // At most one byte over the limit is read (a pipe or /dev/zero too); parse_scenario then
  // reports the size.
  std::string text(kMaxScenarioBytes + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (in.bad()) throw ScenarioError(path, 0, 0, "", "cannot read the file");
  text.resize(static_cast<std::size_t>(in.gcount()));
  const std::filesystem::path base = std::filesystem::path(path).parent_path();
  return parse_scenario(text, path, base.empty() ? "." : base.string(), overrides);
}

}  // namespace footfall::scenarios
