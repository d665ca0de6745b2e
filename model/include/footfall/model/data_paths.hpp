// Where footfall's data files are (the embedded robot, the FMUs, the scenario suite).
//
// An installed footfall keeps them under <prefix>/share/footfall/ (see the top-level
// CMakeLists.txt install rules):
//   urdf/cheetah3.urdf   the embedded Cheetah 3 model
//   fmu/*.fmu            the estimator FMUs (FMI 2.0 and 3.0)
//   suite/*.yaml         the regression suite;  sweeps/*.yaml  the example sweeps
// A program finds that directory from its own location: <dir of /proc/self/exe>/../share/footfall,
// so an installed tree works from any prefix and after being copied elsewhere. A program in the
// build tree (no such directory next to it) uses the source and build paths compiled in.
#pragma once

#include <string>

namespace footfall::model {

// <prefix>/share/footfall of the running executable when it holds urdf/cheetah3.urdf, else "".
const std::string& installed_data_dir();

// installed_data_dir() + "/" + relative when installed, else `build_path`.
std::string data_path(const std::string& relative, const std::string& build_path);

}  // namespace footfall::model
