// The robot of an FMU's URDF parameter (and the plant FMU's terrain file): a file name relative to the unzipped resources/
// folder, loaded as a quadruped whose only joints are the 12 leg joints (the FMUs' joint
// inputs and outputs are the legs'; a robot with an arm is refused with a message).
// Parsed once per distinct file contents for all instances of the library (see robot_files.cpp).
#pragma once

#include <string>

#include "footfall/model/robot_description.hpp"
#include "footfall/model/terrain_text.hpp"

namespace footfall::fmu {

// Throws std::invalid_argument for a path that is absolute or leaves resources/ ("parameter
// urdf = '...' must be ...") or when no resource folder is known; model::ModelError for a file
// that does not load (load_quadruped's message) or has joints outside the legs.
// `legs` is the leg map (model/leg_map_text.hpp; the plant FMU's robot.legs).
model::RobotDescription load_leg_robot(const std::string& resource_dir, const std::string& urdf,
                                       const model::LegMapConfig& legs = {});

// The leg map of the FMUs' robot.legs text (model/leg_map_text.hpp) with their
// robot.default_foot_radius; std::invalid_argument naming the parameter for bad text or a
// radius outside (0, 0.2] m (the scenario key's range).
model::LegMapConfig leg_map_parameters(const std::string& legs, double default_foot_radius,
                                       bool balance_inertia);

// The terrain of the plant FMU's `terrain` parameter: a terrain file (model/terrain_text.hpp)
// relative to resources/. Throws std::invalid_argument naming the parameter (path, unreadable
// file, syntax); make_terrain checks the values.
model::TerrainSpec load_terrain_file(const std::string& resource_dir, const std::string& name);

}  // namespace footfall::fmu
