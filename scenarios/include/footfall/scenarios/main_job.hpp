// The README's main job on the embedded Cheetah 3 model: a drop-and-stand, the paper-like
// trot (timed and event-based) with the estimator in the loop, the same run through the FMI 3
// FMU (checked byte-identical), and the observer comparison; prints the results table with
// the paper's numbers beside ours and writes results/report.md plus the traces.
#pragma once

#include <string>

namespace footfall::scenarios {

// Returns the process exit code (0: everything ran and the FMU check held).
int run_main_job(const std::string& out_dir);

}  // namespace footfall::scenarios
