#include "robot_files.hpp"

#include <deque>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "footfall/model/leg_map_text.hpp"
#include "slave.hpp"

namespace footfall::fmu {
namespace {

// The contents of a (regular, not huge) file, or nullopt.
std::optional<std::string> read_small_file(const std::string& path) {
  constexpr std::uintmax_t kMaxBytes = 8u << 20;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec) ||
      std::filesystem::file_size(path, ec) > kMaxBytes || ec)
    return std::nullopt;
  std::ifstream f(path, std::ios::binary);
  if (!f) return std::nullopt;
  std::ostringstream os;
  os << f.rdbuf();
  if (!f.good() && !f.eof()) return std::nullopt;
  return std::move(os).str();
}

// The robot of a URDF file, parsed once per distinct file contents for all instances of this
// library (the only other process-wide data besides the handle registry, handles.hpp):
// parsing is most of ExitInitializationMode's cost, and importers often instantiate an FMU
// many times (a parameter sweep, one instance per run). The file is read on every call and
// parsed again whenever its contents (or the leg map) differ from every cached parse, so the
// result is always that of load_quadruped(path, legs) now. A file that cannot be read is left to load_quadruped (and
// its error message).
// The FMU's 12 joint inputs are the legs'; a robot with joints outside them (an arm) would need
// their angles, rates and torques too.
model::RobotDescription legs_only(model::RobotDescription robot) {
  if (!robot.extra_joints.empty())
    throw model::ModelError(robot.source + ": " + std::to_string(robot.extra_joints.size()) +
                            " revolute joints outside the legs (first '" +
                            robot.extra_joints.front().name +
                            "'): the FMU has 12 joint inputs (the legs'); run such a robot "
                            "with the in-process estimator");
  return robot;
}

model::RobotDescription load_robot(const std::string& path, const model::LegMapConfig& legs) {
  struct Entry {
    std::string path, text;
    model::LegMapConfig legs;
    model::RobotDescription robot;
  };
  static std::mutex mutex;
  static std::deque<Entry> cache;  // most recent first
  constexpr std::size_t kEntries = 4;
  const std::optional<std::string> text = read_small_file(path);
  if (!text) return legs_only(model::load_quadruped(path, legs));
  {
    std::lock_guard<std::mutex> lock(mutex);
    for (const Entry& e : cache) {
      if (e.path == path && e.text == *text && e.legs == legs) return e.robot;
    }
  }
  model::RobotDescription robot = legs_only(model::load_quadruped(path, legs));
  if (read_small_file(path) == text) {  // unchanged while parsing: cache it
    std::lock_guard<std::mutex> lock(mutex);
    cache.push_front({path, *text, legs, robot});
    if (cache.size() > kEntries) cache.pop_back();
  }
  return robot;
}

}  // namespace

model::RobotDescription load_leg_robot(const std::string& resource_dir, const std::string& urdf,
                                       const model::LegMapConfig& legs) {
  if (!safe_relative_path(urdf)) {
    throw std::invalid_argument("parameter urdf = '" + urdf +
                                "' must be a relative path inside resources/ (no '..')");
  }
  if (resource_dir.empty()) {
    throw std::invalid_argument("no resource location was given and none could be found");
  }
  return load_robot((std::filesystem::path(resource_dir) / urdf).string(), legs);
}

static_assert(model::kMaxFootRadius == 1.0,
              "fmi_table.hpp's robot.default_foot_radius description states (0, 1]");

model::LegMapConfig leg_map_parameters(const std::string& legs, double default_foot_radius,
                                       bool balance_inertia) {
  // The loader's bound (model::kMaxFootRadius), checked here to name the FMU parameter.
  if (!(default_foot_radius > 0.0 && default_foot_radius <= model::kMaxFootRadius))
    throw std::invalid_argument("parameter robot.default_foot_radius = " + fmt_double(default_foot_radius) +
                                " is invalid: must be in (0, " + fmt_double(model::kMaxFootRadius) + "]");
  model::LegMapConfig base;
  base.default_foot_radius = default_foot_radius;
  base.balance_inertia = balance_inertia;
  try {
    return model::parse_leg_map(legs, base);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("parameter robot.legs: " + std::string(e.what()));
  }
}

model::TerrainSpec load_terrain_file(const std::string& resource_dir, const std::string& name) {
  if (!safe_relative_path(name))
    throw std::invalid_argument("parameter terrain = '" + name +
                                "' must be a relative path inside resources/ (no '..')");
  if (resource_dir.empty())
    throw std::invalid_argument("no resource location was given and none could be found");
  const std::string path = (std::filesystem::path(resource_dir) / name).string();
  const std::optional<std::string> text = read_small_file(path);
  if (!text)
    throw std::invalid_argument("parameter terrain = '" + name +
                                "': cannot read the file (a regular file of at most 8 MiB in "
                                "resources/)");
  try {
    return model::parse_terrain_text(*text);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("parameter terrain = '" + name + "': " + e.what());
  }
}

}  // namespace footfall::fmu
