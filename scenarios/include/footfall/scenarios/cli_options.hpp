// The command line's option table and its checks.
//
// Every option of `stand`, `trot` and `compare-observers` that sets a simulation parameter
// names the scenario key it sets (cli_option_table(): option -> dotted key path, e.g.
// `--v` -> `command.v_forward`). The values given are put into a YAML scenario document under
// those keys and parsed by the scenario file parser (parse_scenario), so a command-line value
// gets exactly the checks (type, range, unit, enum, cross-key checks, the config's validate())
// and the message of the same key in a scenario file, with the option named in front:
//   --v (command.v_forward): must be in [-3, 3] m/s, got 100
// Options without a scenario key (--out, --jobs, --kd of stand, the fault options of trot,
// tune's options) get their own explicit checks below (cli_number, cli_integer), with the
// same message shape. Every failure is a UsageError: `footfall` exits 2 before running
// anything.
//
// Output paths (check_output_file, check_output_dir): footfall writes only new files or
// existing regular files (replaced whole, see output.hpp), into directories it may create.
// Anything else at the path -- a device, a FIFO, a socket, a directory, a symbolic link
// (never followed: the link itself would be replaced) -- is refused with the path and what it
// is. Input files (check_input_file) must be regular files (a FIFO would block the reader).
#pragma once

#include <map>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "footfall/scenarios/scenario_file.hpp"
#include "footfall/scenarios/stand.hpp"

namespace footfall::scenarios {

// A bad command line (exit code 2).
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct CliOption {
  std::string_view command;  // "stand", "trot", "compare-observers"
  std::string_view name;     // e.g. "--v"
  std::string_view key;      // scenario key path, e.g. "command.v_forward"
  std::string_view help;     // one line (the key is appended in --help)
  bool flag = false;         // no value: given means `true`
};
// All options that set a scenario key, command by command.
const std::vector<CliOption>& cli_option_table();
const CliOption* find_cli_option(std::string_view command, std::string_view name);

// The scenario document for `given` (option name -> text as typed) of `command`, plus
// `implied` (key path -> YAML scalar text, e.g. {"settle", "0"} for stand). Values that are
// not plain number/word tokens are written double-quoted, so a value can never add YAML
// structure. Throws UsageError for an option not in the table.
std::string cli_scenario_yaml(std::string_view command,
                              const std::map<std::string, std::string>& given,
                              const std::map<std::string, std::string>& implied = {});

// The --legs option (scenario key robot.legs): "LEG=FOOT[:ABAD:HIP:KNEE],..." with LEG one of
// FR FL RR RL and URDF link / joint names, as the YAML flow map the scenario file takes,
// {FL: {foot: LINK, joints: [A, H, K]}, ...} (legs sorted by name, names quoted as needed).
// Throws UsageError naming `option` for anything else.
std::string legs_option_yaml(std::string_view option, const std::string& text);

// cli_scenario_yaml parsed by parse_scenario; a ScenarioError becomes a UsageError naming
// the option (found by the error's key; its closest enclosing key otherwise).
ScenarioFile cli_scenario(std::string_view command, const std::map<std::string, std::string>& given,
                          const std::map<std::string, std::string>& implied = {});

// `footfall stand`'s config from its options (`given`, as cli_scenario) and --set KEY=VALUE
// overrides (`sets`, set on the same document as run's --set: the same checks and messages).
// The stand uses the keys duration, dt, seed, initial_clearance, fall_height, terrain.*,
// contact.*, integrator.*, sensors.*, and of robot.*: urdf, legs, default_foot_radius,
// joint_friction, nominal_joints (3 or 12 angles), extra_joints.* (kp, kd, nominal); any other
// --set key is a UsageError naming it (it would change nothing). A bad value is a UsageError
// naming the --set key ("--set contact.stiffness: must be in ..."). The values override
// StandConfig's defaults and the robot-derived values as the keys do in a scenario file.
StandConfig cli_stand_config(const std::map<std::string, std::string>& given,
                             const ScenarioOverrides& sets = {});
// The --set arguments KEY=VALUE split at the first '='; UsageError for one without a key.
ScenarioOverrides parse_set_options(const std::vector<std::string>& args);

// Explicit checks of options without a scenario key. `text` as typed; the whole text must be
// the number. Throws UsageError "OPTION: must be in [lo, hi] UNIT, got TEXT" (NaN, inf,
// trailing characters, wrong type included).
double cli_number(std::string_view option, const std::string& text, double lo, double hi,
                  std::string_view unit = "");
long long cli_integer(std::string_view option, const std::string& text, long long lo,
                      long long hi);

// Throws UsageError "OPTION: refusing to write 'PATH': it is a FIFO (footfall writes only new
// files or replaces regular files)".
void check_output_file(std::string_view option, const std::string& path);
// An output must not be one of the command's inputs (the same file by std::filesystem::
// equivalent, when both exist): `inputs` are (option or key, path) pairs; empty paths skipped.
void check_not_an_input(std::string_view option, const std::string& output,
                        const std::vector<std::pair<std::string, std::string>>& inputs);
// An output directory: absent (created later) or a directory (a link to one is followed:
// footfall writes inside it, never replaces it). Throws UsageError otherwise.
void check_output_dir(std::string_view option, const std::string& path);
// An input file: exists and is a regular file (links followed). Throws UsageError.
void check_input_file(std::string_view option, const std::string& path);
// An input directory (links followed). Throws UsageError.
void check_input_dir(std::string_view option, const std::string& path);

}  // namespace footfall::scenarios
