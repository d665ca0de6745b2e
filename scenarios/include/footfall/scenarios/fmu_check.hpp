// Up-front checks of an FMU file named in a scenario (estimator.fmu), so that a wrong file is
// an input error at load time, not a failed run: it must be a regular file, a zip archive
// holding modelDescription.xml, and its fmiVersion (2.0 or 3.x, read by the importer's own
// parser, footfall/fmu/importer.hpp) must be the one of the chosen backend.
#pragma once

#include <string>

#include "footfall/fmu/importer.hpp"

namespace footfall::scenarios {

// "" when `path` is a regular file, a zip archive with a modelDescription.xml the importer
// parses (then in `md`); otherwise why not (as below). Nothing is unpacked or loaded.
std::string read_fmu_description(const std::string& path, fmu::ModelDescription& md);

// "" when `path` is an FMU of FMI version `fmi_version` (2 or 3); otherwise why not, e.g.
//   "not a zip archive (an FMU is a zip file)"
//   "is an FMI 3 FMU (fmiVersion 3.0), but backend fmi2 needs an FMI 2 FMU"
std::string fmu_file_problem(const std::string& path, int fmi_version);

}  // namespace footfall::scenarios
