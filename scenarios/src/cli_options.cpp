#include "footfall/scenarios/cli_options.hpp"

#include <sys/stat.h>

#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "footfall/model/leg_map_text.hpp"
#include "footfall/scenarios/output.hpp"
#include "text_format.hpp"

namespace footfall::scenarios {

const std::vector<CliOption>& cli_option_table() {
  static const std::vector<CliOption> table = {
      // stand (its --kd has no scenario key: checked in main.cpp)
      {"stand", "--duration", "duration", "simulated time [s]"},
      {"stand", "--drop", "initial_clearance", "initial foot clearance [m]"},
      {"stand", "--urdf", "robot.urdf", "robot URDF (default: embedded Cheetah 3)"},
      {"stand", "--legs", "robot.legs",
       "leg map LEG=FOOT[:ABAD:HIP:KNEE],... (LEG: FR FL RR RL; URDF link and joint names)"},
      {"stand", "--balance-inertia", "robot.balance_inertia",
       "a body whose inertia breaks the triangle inequality gets its principal moments' mean", true},
      {"stand", "--rtol", "integrator.rtol", "CVODE relative tolerance"},
      {"stand", "--atol-q", "integrator.atol_q", "CVODE absolute tolerance on q"},
      {"stand", "--atol-u", "integrator.atol_u", "CVODE absolute tolerance on u"},
      {"stand", "--restart", "integrator.restart_at_samples",
       "restart CVODE at every sample (reference runs)", true},
      {"stand", "--slip-velocity", "contact.slip_velocity", "friction regularization velocity [m/s]"},
      {"stand", "--contact-stiffness", "contact.stiffness",
       "contact stiffness [N/m] (default: m g / 4 per 1.1 mm, Cheetah 3: 1e5)"},
      {"stand", "--joint-friction", "robot.joint_friction", "URDF joint friction in the plant (true/false)"},
      {"stand", "--encoder-counts", "sensors.encoder_counts", "encoder counts per motor revolution"},
      {"stand", "--seed", "seed", "sensor noise seed"},
      // trot (its fault options have no scenario key: checked in main.cpp)
      {"trot", "--duration", "duration", "simulated time [s]"},
      {"trot", "--settle", "settle", "metrics ignore [0, settle) [s]"},
      {"trot", "--v", "command.v_forward", "forward velocity [m/s]"},
      {"trot", "--urdf", "robot.urdf", "robot URDF (default: embedded Cheetah 3)"},
      {"trot", "--legs", "robot.legs",
       "leg map LEG=FOOT[:ABAD:HIP:KNEE],... (LEG: FR FL RR RL; URDF link and joint names)"},
      {"trot", "--balance-inertia", "robot.balance_inertia",
       "a body whose inertia breaks the triangle inequality gets its principal moments' mean", true},
      {"trot", "--mode", "controller.mode", "timed | event"},
      {"trot", "--estimator", "estimator.backend",
       "in_process (alias inprocess) | fmi2 | fmi3 (run it in the FMU)"},
      {"trot", "--period", "gait.period", "gait period [s]"},
      {"trot", "--contact-threshold", "contact_force_threshold", "true contact above [N]"},
      {"trot", "--on", "estimator.hysteresis.on_level", "hysteresis on level"},
      {"trot", "--off", "estimator.hysteresis.off_level", "hysteresis off level"},
      {"trot", "--vel-noise", "sensors.noise.velocity", "trunk velocity noise [m/s]"},
      {"trot", "--gyro-noise", "sensors.noise.gyro", "gyro noise [rad/s]"},
      {"trot", "--gyro-bias", "sensors.noise.gyro_bias", "gyro bias [rad/s]"},
      {"trot", "--torque-noise", "sensors.noise.torque", "torque noise [N m]"},
      {"trot", "--encoder-counts", "sensors.encoder_counts", "counts per motor rev"},
      {"trot", "--joint-friction", "robot.joint_friction", "plant joint friction (true/false)"},
      {"trot", "--contact-stiffness", "contact.stiffness", "plant contact stiffness [N/m]"},
      {"trot", "--max-steps", "integrator.max_steps", "CVODE steps per sample before giving up"},
      {"trot", "--seed", "seed", "sensor noise seed"},
      // compare-observers
      {"compare-observers", "--duration", "duration", "simulated time per run [s]"},
  };
  return table;
}

const CliOption* find_cli_option(std::string_view command, std::string_view name) {
  for (const auto& o : cli_option_table())
    if (o.command == command && o.name == name) return &o;
  return nullptr;
}

namespace {

// A token that YAML reads as the same plain scalar (numbers, words, .nan, -1e3).
bool plain_token(const std::string& s) {
  if (s.empty()) return false;
  for (const char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '+' || c == '-'))
      return false;
  return s[0] != '-' || (s.size() > 1 && s[1] != '-');
}

std::string yaml_scalar(const std::string& s) {
  if (plain_token(s)) return s;
  std::string q = "\"";
  for (const unsigned char c : s) {
    if (c == '"' || c == '\\') {
      q += '\\';
      q += static_cast<char>(c);
    } else if (c < 0x20 || c == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", c);
      q += buf;
    } else {
      q += static_cast<char>(c);
    }
  }
  return q + "\"";
}

struct KeyTree {
  std::string value;  // a leaf when children is empty
  std::map<std::string, KeyTree> children;
};

void insert(KeyTree& root, const std::string& path, const std::string& scalar) {
  KeyTree* t = &root;
  std::size_t start = 0;
  for (;;) {
    const std::size_t dot = path.find('.', start);
    t = &t->children[path.substr(start, dot == std::string::npos ? std::string::npos : dot - start)];
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  t->value = scalar;
}

void emit(const KeyTree& t, int indent, std::string& out) {
  for (const auto& [k, child] : t.children) {
    out += std::string(static_cast<std::size_t>(indent), ' ') + k + ":";
    if (child.children.empty()) {
      out += " " + child.value + "\n";
    } else {
      out += "\n";
      emit(child, indent + 2, out);
    }
  }
}

std::string describe_stat(const struct stat& st) {
  if (S_ISCHR(st.st_mode)) return "a character device";
  if (S_ISBLK(st.st_mode)) return "a block device";
  if (S_ISFIFO(st.st_mode)) return "a FIFO (named pipe)";
  if (S_ISSOCK(st.st_mode)) return "a socket";
  if (S_ISDIR(st.st_mode)) return "a directory";
  if (S_ISLNK(st.st_mode)) return "a symbolic link";
  if (S_ISREG(st.st_mode)) return "";
  return "not a regular file";
}

}  // namespace

std::string legs_option_yaml(std::string_view option, const std::string& text) {
  if (text.empty())  // the grammar's empty map is "no overrides"; an option must say something
    throw UsageError(std::string(option) + ": empty leg map (expected " +
                     std::string(model::kLegMapGrammar) + "), got ''");
  model::LegMapConfig legs;
  try {
    legs = model::parse_leg_map(text);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string(option) + ": " + e.what());
  }
  std::map<std::string_view, std::string> out_legs;  // sorted by leg name: one spelling per map
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const std::string& foot = legs.foot_links[static_cast<std::size_t>(leg)];
    const auto& joints = legs.joints[static_cast<std::size_t>(leg)];
    if (foot.empty() && joints[0].empty()) continue;
    std::string y = "{";
    if (!foot.empty()) y += "foot: " + yaml_scalar(foot);
    if (!joints[0].empty()) {
      y += foot.empty() ? "joints: [" : ", joints: [";
      for (std::size_t k = 0; k < 3; ++k) {
        if (k > 0) y += ", ";
        y += yaml_scalar(joints[k]);
      }
      y += "]";
    }
    out_legs[model::kLegNames[leg]] = y + "}";
  }
  std::string out = "{";
  for (const auto& [leg, y] : out_legs) {
    if (out.size() > 1) out += ", ";
    out += leg;
    out += ": ";
    out += y;
  }
  return out + "}";
}

std::string cli_scenario_yaml(std::string_view command, const std::map<std::string, std::string>& given,
                              const std::map<std::string, std::string>& implied) {
  KeyTree root;
  insert(root, "name", std::string(command));  // never empty: a document is a map
  for (const auto& [key, scalar] : implied) insert(root, key, scalar);
  for (const auto& [name, text] : given) {
    const CliOption* o = find_cli_option(command, name);
    if (!o) throw UsageError(name + ": not an option of " + std::string(command));
    std::string v = o->flag ? (text == "false" ? "false" : "true") : text;
    if (o->key == "estimator.backend" && v == "inprocess") v = "in_process";
    insert(root, std::string(o->key),
           o->key == "robot.legs" ? legs_option_yaml(name + " (" + std::string(o->key) + ")", v)
                                  : yaml_scalar(v));
  }
  std::string out;
  emit(root, 0, out);
  return out;
}

ScenarioFile cli_scenario(std::string_view command, const std::map<std::string, std::string>& given,
                          const std::map<std::string, std::string>& implied) {
  const std::string text = cli_scenario_yaml(command, given, implied);
  try {
    ScenarioFile sf = parse_scenario(text, "command-line");
    sf.name = sf.config.name = std::string(command);
    return sf;
  } catch (const ScenarioError& e) {
    // The option whose key is the error's key, else one whose key the error's key starts with;
    // a section-level check (the error's key is a prefix, e.g. robot: the URDF loaded with the
    // leg map) names every option of that section given, not the first of them.
    const CliOption* best = nullptr;
    std::vector<const CliOption*> in_section;
    for (const auto& [name, text_] : given) {
      const CliOption* o = find_cli_option(command, name);
      const std::string k(o->key);
      if (e.key() == k || e.key().rfind(k + ".", 0) == 0) {
        if (!best || e.key() == k) best = o;
      } else if (k.rfind(e.key() + ".", 0) == 0) {
        in_section.push_back(o);
      }
    }
    if (!best && in_section.size() == 1) best = in_section.front();
    if (best)
      throw UsageError(std::string(best->name) + " (" + std::string(best->key) + "): " + e.message());
    if (!in_section.empty()) {
      std::string names;
      for (const CliOption* o : in_section) {
        if (!names.empty()) names += ", ";
        names += o->name;
      }
      throw UsageError(names + " (" + e.key() + "): " + e.message());
    }
    throw UsageError("the options of " + std::string(command) + ": " +
                     (e.key().empty() ? "" : e.key() + ": ") + e.message());
  }
}

namespace {

// The keys footfall stand reads (cli_options.hpp).
constexpr std::string_view kStandKeys =
    "duration, dt, seed, initial_clearance, fall_height, terrain.*, contact.*, integrator.*, "
    "sensors.*, robot.urdf, robot.legs, robot.default_foot_radius, robot.balance_inertia, "
    "robot.joint_friction, robot.nominal_joints, robot.extra_joints.*";

bool key_in(const std::string& key, std::string_view section) {  // section or below it
  return key == section ||
         (key.size() > section.size() && key.compare(0, section.size(), section) == 0 &&
          key[section.size()] == '.');
}

bool stand_uses(const std::string& key) {
  for (const std::string_view k : {"duration", "dt", "seed", "initial_clearance", "fall_height"})
    if (key == k) return true;
  for (const std::string_view k :
       {"terrain", "contact", "integrator", "sensors", "robot.urdf", "robot.legs",
        "robot.default_foot_radius", "robot.balance_inertia", "robot.joint_friction",
        "robot.rotors", "robot.actuator",
        "robot.joint_limit_scale", "robot.nominal_joints", "robot.extra_joints"})
    if (key_in(key, k)) return true;
  return false;
}

}  // namespace

ScenarioOverrides parse_set_options(const std::vector<std::string>& args) {
  ScenarioOverrides out;
  for (const std::string& kv : args) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos || eq == 0)
      throw UsageError("--set: expected KEY=VALUE (a dotted scenario key), got '" + kv + "'");
    out.emplace_back(kv.substr(0, eq), kv.substr(eq + 1));
  }
  return out;
}

StandConfig cli_stand_config(const std::map<std::string, std::string>& given,
                             const ScenarioOverrides& sets) {
  const std::map<std::string, std::string> implied = {{"settle", "0"}};
  for (const auto& [key, value] : sets)
    if (!stand_uses(key))
      throw UsageError("--set " + key + ": not a key the stand uses (it uses " +
                       std::string(kStandKeys) + ")");
  // The options alone first: a bad option is named as such.
  SimulationConfig c = cli_scenario("stand", given, implied).config;
  if (!sets.empty()) {
    try {
      c = parse_scenario(cli_scenario_yaml("stand", given, implied), "command-line", ".", sets)
              .config;
    } catch (const ScenarioError& e) {
      for (const auto& [key, value] : sets)
        if (key_in(e.key(), key) || key_in(key, e.key()))
          throw UsageError("--set " + key + ": " + (e.key() == key ? "" : e.key() + ": ") +
                           e.message());
      throw UsageError("--set: " + std::string(e.what()));
    }
  }
  std::vector<std::string> keys;
  keys.reserve(given.size() + sets.size());
  for (const auto& [name, text] : given) keys.emplace_back(find_cli_option("stand", name)->key);
  for (const auto& [key, value] : sets) keys.push_back(key);
  const auto has = [&](std::string_view section) {
    for (const std::string& k : keys)
      if (key_in(k, section)) return true;
    return false;
  };
  StandConfig stand;
  if (has("duration")) stand.duration = c.duration;
  if (has("dt")) stand.dt = c.dt;
  if (has("initial_clearance")) stand.drop_height = c.initial_clearance;
  if (has("fall_height")) stand.fall_height = c.fall_height;
  if (has("robot.urdf")) stand.urdf = c.urdf;
  if (has("robot.legs") || has("robot.default_foot_radius") || has("robot.balance_inertia"))
    stand.legs = c.legs;
  if (has("robot.joint_friction")) stand.plant.joint_friction = c.plant.joint_friction;
  if (has("robot.rotors")) stand.plant.rotors = c.plant.rotors;
  if (has("robot.actuator")) stand.plant.actuator = c.plant.actuator;
  if (has("robot.joint_limit_scale")) stand.plant.joint_limit_scale = c.plant.joint_limit_scale;
  if (has("robot.nominal_joints")) stand.nominal_joints = c.nominal_joints;
  if (has("robot.extra_joints")) stand.extra_joints = c.extra_joints;
  if (has("integrator")) stand.plant.integrator = c.plant.integrator;
  if (has("contact")) stand.plant.contact = c.plant.contact;
  stand.contact_stiffness_given = has("contact.stiffness");
  stand.plant.encoder_counts_given = c.plant.encoder_counts_given;  // 0 is "not given"
  if (has("terrain")) stand.terrain = c.terrain;
  // sensors.dt = dt. Only when given: c's sensors also hold the loop's torque noise derived
  // from another robot (apply_robot_defaults), which the stand has never used.
  if (has("sensors") || has("seed") || has("dt")) stand.plant.sensors = c.plant.sensors;
  return stand;
}

double cli_number(std::string_view option, const std::string& text, double lo, double hi,
                  std::string_view unit) {
  // Appended piecewise: GCC 12's -Wrestrict misfires on chained string + here.
  std::string range = "must be a finite number in [";
  range += fmt("%.10g", lo);
  range += ", ";
  range += fmt("%.10g", hi);
  range += "]";
  if (!unit.empty()) {
    range += ' ';
    range += unit;
  }
  double v = 0;
  const char* end = text.data() + text.size();
  const auto r = std::from_chars(text.data(), end, v);
  if (text.empty() || r.ec != std::errc() || r.ptr != end || !std::isfinite(v) || v < lo || v > hi)
    throw UsageError(std::string(option) + ": " + range + ", got '" + text + "'");
  return v;
}

long long cli_integer(std::string_view option, const std::string& text, long long lo, long long hi) {
  long long v = 0;
  const char* end = text.data() + text.size();
  const auto r = std::from_chars(text.data(), end, v);
  if (text.empty() || r.ec != std::errc() || r.ptr != end || v < lo || v > hi)
    throw UsageError(std::string(option) + ": must be an integer in [" + std::to_string(lo) + ", " +
                     std::to_string(hi) + "], got '" + text + "'");
  return v;
}

void check_output_file(std::string_view option, const std::string& path) {
  if (path.empty()) throw UsageError(std::string(option) + ": empty path");
  const std::string why = output_path_problem(path);
  if (!why.empty())
    throw UsageError(std::string(option) + ": refusing to write '" + path + "': it is " + why +
                     " (footfall writes only new files or replaces regular files)");
  // Its directory must exist now: else the run would go to its end and fail only there.
  std::filesystem::path dir = std::filesystem::path(path).parent_path();
  if (dir.empty()) dir = ".";
  std::error_code ec;
  const auto st = std::filesystem::status(dir, ec);
  if (!std::filesystem::is_directory(st))
    throw UsageError(std::string(option) + ": cannot write '" + path + "': '" + dir.string() +
                     (std::filesystem::exists(st) ? "' is not a directory" : "' does not exist"));
}

void check_not_an_input(std::string_view option, const std::string& output,
                        const std::vector<std::pair<std::string, std::string>>& inputs) {
  for (const auto& [name, input] : inputs) {
    if (input.empty()) continue;
    std::error_code ec;
    if (!std::filesystem::equivalent(output, input, ec) || ec) continue;
    std::string m(option);
    m += ": '";
    m += output;
    m += "' is also the input ";
    m += name;
    m += " ('";
    m += input;
    m += "'): footfall would replace it";
    throw UsageError(m);
  }
}

void check_output_dir(std::string_view option, const std::string& path) {
  if (path.empty()) return;
  struct stat st;
  if (::stat(path.c_str(), &st) != 0) {
    if (errno == ENOENT) return;  // created when needed
    throw UsageError(std::string(option) + ": cannot create output directory '" + path + "': " +
                     std::strerror(errno));
  }
  if (!S_ISDIR(st.st_mode))
    throw UsageError(std::string(option) + ": '" + path + "' is " + describe_stat(st) +
                     (S_ISREG(st.st_mode) ? "a regular file" : "") + ", not a directory");
}

void check_input_file(std::string_view option, const std::string& path) {
  struct stat st;
  if (::stat(path.c_str(), &st) != 0)
    throw UsageError(std::string(option) + ": cannot read '" + path + "': " + std::strerror(errno));
  if (!S_ISREG(st.st_mode))
    throw UsageError(std::string(option) + ": '" + path + "' is " + describe_stat(st) +
                     ", not a regular file");
}

void check_input_dir(std::string_view option, const std::string& path) {
  struct stat st;
  if (::stat(path.c_str(), &st) != 0)
    throw UsageError(std::string(option) + ": cannot read '" + path + "': " + std::strerror(errno));
  if (!S_ISDIR(st.st_mode))
    throw UsageError(std::string(option) + ": '" + path + "' is " + describe_stat(st) +
                     (S_ISREG(st.st_mode) ? "a regular file" : "") + ", not a directory");
}

}  // namespace footfall::scenarios
