// Private to the suite's sources (suite.cpp, suite_json.cpp, suite_outputs.cpp): the helpers
// run_scenarios shares with the files it was split into. Not installed, not part of the API.
//  - the suite index (summary.json) as JSON;
//  - the output directory: a run's output stem, atomic text writes, reading a file back,
//    resuming a run from its earlier outputs and removing stale outputs and temporaries.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "footfall/scenarios/suite.hpp"

namespace footfall::scenarios::suite_detail {

// "<scenario>.<mode>": the file name of a run's outputs without the extension.
std::string output_stem(const RunReport& r);

// The suite index: every run with its state, the counts, the determinism check, the exit
// code. `state`: "running" while the suite runs, then "complete" or "interrupted". The caller
// holds the lock the workers publish their runs under (or is alone).
std::string summary_json(const SuiteReport& rep, const std::vector<std::string>& files,
                         std::string_view state);

// Writes `text` to `path` whole or not at all (AtomicFile). Throws on failure.
void write_text(const std::string& path, const std::string& text);

// An earlier complete result of this run with the same key (<stem>.json, and <stem>.csv when
// `need_trace`), read back into r.result; false if there is none (why: a short reason for the
// log).
bool try_resume(RunReport& r, const std::string& stem, bool need_trace, std::string& why);

// Removes a file if it is there (errors ignored).
void remove_file(const std::string& path);
// Temporaries an AtomicFile left for one of `targets` (file names) in `dir` (a killed run).
void remove_stale_temps(const std::string& dir, const std::vector<std::string>& targets);

}  // namespace footfall::scenarios::suite_detail
