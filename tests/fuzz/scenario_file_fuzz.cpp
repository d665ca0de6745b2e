// libFuzzer target: the scenario-file parser (YAML text -> ScenarioFile), everything short of
// running a simulation. parse_scenario() reads the text strictly and runs the config's own
// checks (terrain, gait, controller, estimator, sensors; the robot section loads the URDF and
// leg map). The only acceptable failure is a ScenarioError whose message names the source;
// any other exception, a crash, a sanitizer report, a hang or unbounded memory is a bug.
//
// Relative robot.urdf / estimator.fmu paths resolve against tests/model/data, so inputs can
// reach the bad-robot files there (the dictionary names them).
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <typeinfo>

#include "footfall/scenarios/scenario_file.hpp"

namespace fsc = footfall::scenarios;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string kSource = "fuzz.yaml";
  static const std::string kBaseDir = std::string(FOOTFALL_SOURCE_DIR) + "/tests/model/data";
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const fsc::ScenarioFile sf = fsc::parse_scenario(text, kSource, kBaseDir);
    // A loaded file is usable: its per-mode configs and expectations can be formed.
    for (const auto mode : sf.modes) {
      (void)sf.config_for(mode);
      (void)sf.expectations_for(mode);
    }
  } catch (const fsc::ScenarioError& e) {
    const std::string what = e.what();
    static const bool verbose = std::getenv("FOOTFALL_FUZZ_VERBOSE") != nullptr;
    if (verbose) std::fprintf(stderr, "ScenarioError: %s\n", what.c_str());
    if (what.rfind(kSource, 0) != 0) {
      std::fprintf(stderr, "ScenarioError without the source name: %s\n", what.c_str());
      std::abort();
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "unexpected exception %s (not a ScenarioError): %s\n", typeid(e).name(),
                 e.what());
    std::abort();
  } catch (...) {
    std::fprintf(stderr, "unexpected non-std exception\n");
    std::abort();
  }
  return 0;
}
