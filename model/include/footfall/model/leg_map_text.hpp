// A leg map (LegMapConfig, robot_description.hpp: which URDF names make up each leg) as one
// line of text: the grammar of the command line's --legs and of the plant FMU's robot.legs
// parameter, so both say the same thing the same way.
//
// Grammar: comma-separated items LEG=FOOT or LEG=FOOT:ABAD:HIP:KNEE, LEG one of FR FL RR RL
// (each at most once), FOOT the foot link's URDF name, ABAD HIP KNEE the three joints' names.
// FOOT may be empty in the four-name form (the foot is then found below the knee, as without
// an override). The empty text is the empty map (every leg by the loader's defaults).
//   FR=RF_FOOT,FL=LF_FOOT,RR=RH_FOOT,RL=LH_FOOT
//   RL=b,FR=a:j1:j2:j3
// Names cannot hold ',', ':' or '=' (the separators); the URDF's are checked when the robot is
// loaded, not here. default_foot_radius is not part of the text.
#pragma once

#include <string>
#include <string_view>

#include "footfall/model/robot_description.hpp"

namespace footfall::model {

// What the grammar is, for messages.
inline constexpr std::string_view kLegMapGrammar =
    "LEG=FOOT[:ABAD:HIP:KNEE],... with LEG one of FR FL RR RL, e.g. "
    "FR=RF_FOOT,FL=LF_FOOT,RR=RH_FOOT,RL=LH_FOOT";

// The overrides `text` names, on top of `base` (its default_foot_radius is kept). Throws
// std::invalid_argument("<why> (expected LEG=FOOT[:ABAD:HIP:KNEE],... ...), got '<text>'").
LegMapConfig parse_leg_map(std::string_view text, const LegMapConfig& base = {});

// The text of `legs`' overrides, legs in the order FR, FL, RR, RL: parse_leg_map of it gives
// `legs` back. "" when there are none. Throws std::invalid_argument naming a name that holds a
// separator, or a leg with joints overridden but not all three.
std::string leg_map_text(const LegMapConfig& legs);

// Some leg has an override (the foot radius is not looked at).
bool has_leg_overrides(const LegMapConfig& legs);

}  // namespace footfall::model
