// The importer's side of the FMUs' robot.legs parameter (robot_files.hpp parses it inside the
// FMU): the text FmuPlant and FmuEstimator set for a leg map (private to fmu/).
#pragma once

#include <stdexcept>
#include <string>

#include "footfall/fmu/importer.hpp"
#include "footfall/model/leg_map_text.hpp"

namespace footfall::fmu::detail {

// model::leg_map_text(legs); FmuError "<who>: robot.legs: ..." for a map the grammar cannot
// write (a name holding one of its separators).
inline std::string leg_map_parameter_text(const std::string& who,
                                          const model::LegMapConfig& legs) {
  try {
    return model::leg_map_text(legs);
  } catch (const std::invalid_argument& e) {
    throw FmuError(who + ": robot.legs: " + e.what());
  }
}

}  // namespace footfall::fmu::detail
