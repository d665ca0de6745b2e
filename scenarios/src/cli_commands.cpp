// `footfall run FILE` and `footfall suite [DIR]`, called from scenarios/app/main.cpp.
#include <exception>
#include <filesystem>
#include <iostream>

#include "footfall/model/data_paths.hpp"
#include "footfall/scenarios/suite.hpp"

namespace footfall::scenarios {

std::string default_suite_dir() { return model::data_path("suite", FOOTFALL_SUITE_DIR); }

namespace {

template <class F>
int guarded(const SuiteOptions& options, F&& f) {
  try {
    return f().exit_code;
  } catch (const std::exception& e) {
    (options.err ? *options.err : std::cerr) << "footfall: error: " << e.what() << "\n";
    return kExitFail;
  }
}

}  // namespace

int run_command(const std::string& file, const SuiteOptions& options) {
  return guarded(options, [&] { return run_scenarios({file}, options); });
}

int suite_command(const std::string& dir, const SuiteOptions& options) {
  return guarded(options, [&] { return run_suite(dir.empty() ? default_suite_dir() : dir, options); });
}

}  // namespace footfall::scenarios
