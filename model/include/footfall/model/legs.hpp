// Leg indexing shared by the plant, the controller and the scenarios.
#pragma once

#include <array>
#include <string_view>

#include "footfall/estimator/dynamics_terms.hpp"

namespace footfall::model {

using estimator::kNumLegs;
using estimator::leg_dof_start;

// Leg order everywhere (MIT convention): 0 FR, 1 FL, 2 RR (hind right), 3 RL (hind left).
// Joint order within a leg: 0 abad (about body x), 1 hip (about leg y), 2 knee (about leg y).
inline constexpr int kJointsPerLeg = 3;
inline constexpr int kNumJoints = kNumLegs * kJointsPerLeg;
inline constexpr std::array<std::string_view, kNumLegs> kLegNames = {"FR", "FL", "RR", "RL"};
inline constexpr std::array<std::string_view, kJointsPerLeg> kJointRoles = {"abad", "hip", "knee"};

}  // namespace footfall::model
