// Scenario files: one YAML file (yaml-cpp) per scenario, mapped onto a SimulationConfig plus
// the run modes (timed and/or event-based) and the expected metrics with their tolerances.
// The schema (every key, type, unit, default and range) is documented in scenarios/README.md.
//
// Strict: an unknown key, a duplicate key, a value of the wrong type or out of its range is a
// ScenarioError whose message names the file, the line and column, and the key path, e.g.
//   scenarios/suite/x.yaml:12:5: estimator.cutoff_hz: must be in (0, 500) Hz, got 900
// Checks that the parameter structs' own validate() (and make_terrain, load_quadruped) make
// on the assembled config are run at load time too, their messages prefixed with the file
// (and the section's line where one applies). Loading never runs or writes anything.
//
// Limits (a ScenarioError beyond them; they bound the loader's time and memory whatever the
// input, YAML aliases included, and are far above any real scenario):
//   kMaxScenarioBytes      1 MiB of text per file (the shipped files are under 3 KB)
//   kMaxScenarioKeyLength  128 characters per map key
//   kMaxScenarioTerrains   64 terrain maps per file, composite parts included (an alias can
//                          repeat a composite; each repetition counts)
//   kMaxScenarioBlocks     1024 blocks per `boxes` terrain
// YAML nesting is bounded by yaml-cpp itself (depth 2000, a "YAML syntax" error), composites
// by 8 levels. A `robot.urdf` file is checked by load_quadruped (its limits are in
// footfall/model/robot_description.hpp).
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "footfall/control/locomotion.hpp"
#include "footfall/scenarios/simulation.hpp"

namespace footfall::scenarios {

inline constexpr std::size_t kMaxScenarioBytes = 1u << 20;
inline constexpr std::size_t kMaxScenarioKeyLength = 128;
inline constexpr int kMaxScenarioTerrains = 64;
inline constexpr std::size_t kMaxScenarioBlocks = 1024;
// `name:` (and the file stem when no name is given): 1..kMaxScenarioNameLength characters of
// A-Z a-z 0-9 . _ -, the first a letter or digit (outputs are named <name>.<mode>.json).
inline constexpr std::size_t kMaxScenarioNameLength = 100;
// The smallest `dt`: 10 us (100x the 1 kHz the estimator is designed for; 600 s at this dt is
// 6e7 samples).
inline constexpr double kMinScenarioDt = 1e-5;
// "" when `name` is a valid scenario name; otherwise why not.
std::string scenario_name_problem(const std::string& name);

class ScenarioError : public std::runtime_error {
 public:
  // line, column: 1-based; 0 = unknown (then only "file: " prefixes the message).
  ScenarioError(std::string file, int line, int column, std::string key, std::string message);
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  int column() const { return column_; }
  const std::string& key() const { return key_; }      // dotted path, "" for the whole file
  const std::string& message() const { return message_; }  // without the location prefix

 private:
  std::string file_, key_, message_;
  int line_ = 0, column_ = 0;
};

// ---------------------------------------------------------------------------------------------
// Expected metrics. Each metric of a run (see metric_table()) may get a lower bound
// (`<name>_min`) and/or an upper bound (`<name>_max`) in the file's `expect:` section.

struct MetricInfo {
  std::string_view name;         // e.g. "accuracy", "touchdown_delay_mean_ms"
  std::string_view unit;         // "" for dimensionless
  std::string_view description;  // one line, for the README and messages
  std::function<double(const SimulationResult&)> value;  // NaN when undefined for the run
};
// All metrics, in table order.
const std::vector<MetricInfo>& metric_table();
const MetricInfo* find_metric(std::string_view name);

struct Bound {
  std::string metric;  // MetricInfo::name
  bool is_min = true;  // true: value >= limit; false: value <= limit
  double limit = 0;
  int line = 0;        // where the bound was given (for the report)
};

struct Expectations {
  std::vector<Bound> bounds;  // checked in this order
};

// The outcome of one bound on one run.
struct Check {
  Bound bound;
  double value = 0;  // NaN: metric undefined (counts as a failure)
  bool passed = false;
};
std::vector<Check> check_expectations(const Expectations& expect, const SimulationResult& r);
// "accuracy = 0.9512 < min 0.97" style text.
std::string describe_check(const Check& check);

// ---------------------------------------------------------------------------------------------

struct ScenarioFile {
  std::string path;         // as given to load_scenario_file
  std::string name;         // `name:` (default: the file's stem)
  std::string description;
  SimulationConfig config;  // config.controller.mode is the first of `modes`
  std::vector<control::ControlMode> modes;  // 1 or 2 distinct modes, file order
  Expectations expect_common;               // `expect:` keys outside `timed:` / `event:`
  Expectations expect_timed, expect_event;  // `expect.timed`, `expect.event` (added to common)
  // Keys set on top of the file's text (`run --set`, `run --legs`), in order; part of the
  // resume key.
  std::vector<std::pair<std::string, std::string>> overrides;

  // The config of one run: `config` with controller.mode = mode and name "<name>/<mode>".
  SimulationConfig config_for(control::ControlMode mode) const;
  Expectations expectations_for(control::ControlMode mode) const;
};

// "timed" / "event".
std::string_view mode_key(control::ControlMode mode);
// A number as scenario messages print it (%.10g).
std::string format_number(double v);

// The one YAML document of `text` (yaml-cpp): throws YAML::Exception on a syntax error, and
// ScenarioError(source, line, column) if a second document follows. The second document is
// looked for with one more bounded parser pass: YAML::LoadAll loops forever on some malformed
// input (found by fuzzing the scenario parser).
YAML::Node load_single_document(const std::string& text, const std::string& source,
                                const std::string& what);  // "a scenario file", ...

// A dotted key and its value as YAML text (`estimator.cutoff_hz`, `30`; `robot.legs`,
// `{FR: {foot: RF_FOOT}}`), set on a file's document before it is validated.
using ScenarioOverrides = std::vector<std::pair<std::string, std::string>>;

// Sets the dotted key in a YAML map (maps created as needed); `value` is YAML text, so numbers
// keep their exact text and `[1, 2]` style values stay sequences. Throws YAML::Exception when
// the value is not YAML.
void set_yaml_key(const YAML::Node& root, const std::string& key, const std::string& value);

// The estimator's parameter table (estimator/parameters.hpp) as a Markdown table: name, type,
// unit, default, range, meaning (`footfall parameters`; scenarios/README.md shows it).
std::string estimator_parameters_markdown();
// The plant's table (model/plant_parameters.hpp), keys from the file's root, the same columns.
std::string plant_parameters_markdown();
// The controller's table (control/parameters.hpp), keys under `controller:`, the same columns.
std::string controller_parameters_markdown();

// Reads and validates a file. Relative `robot.urdf` paths are resolved against the file's
// directory. `overrides` are set on the document first (their keys are checked like the
// file's; a message about one names the key, with no line). Throws ScenarioError (every
// problem with the file, including a missing file).
ScenarioFile load_scenario_file(const std::string& path, const ScenarioOverrides& overrides = {});

// The same from text; `source` names it in messages, `base_dir` resolves relative paths.
ScenarioFile parse_scenario(const std::string& text, const std::string& source,
                            const std::string& base_dir = ".",
                            const ScenarioOverrides& overrides = {});

}  // namespace footfall::scenarios
