// A terrain (TerrainSpec, terrain.hpp) as a small text file: how footfall's master hands a
// scenario's terrain to the plant FMU (the file goes into the FMU's resources/ folder, named
// by the FMU's `terrain` parameter), and a format a user can write by hand for the FMU.
//
// Format (version 1): whitespace-separated tokens, '#' starts a comment to the end of the
// line. The first two tokens are `footfall-terrain 1`; then one terrain:
//   flat HEIGHT
//   step X_EDGE HEIGHT_BEFORE HEIGHT_AFTER SMOOTHING_WIDTH
//   slope NX NY NZ HEIGHT_AT_ORIGIN
//   rough AMPLITUDE CORRELATION_LENGTH SEED NUM_WAVES MEAN_HEIGHT
//   boxes BASE_HEIGHT EDGE_WIDTH N  then N times: block X_MIN X_MAX Y_MIN Y_MAX TOP
//   composite N  then N terrains
// with the fields of terrain.hpp's parameter structs, in metres (NX NY NZ: the slope's upward
// normal); SEED and NUM_WAVES (and N) are whole numbers. Nothing may follow the terrain.
// terrain_text writes every number with 17 significant digits, so parse_terrain_text
// returns a spec equal to the one written, field for field (and so the same terrain, bit for
// bit). parse_terrain_text checks the syntax (a message names the token and its position);
// make_terrain checks the values.
#pragma once

#include <string>
#include <string_view>

#include "footfall/model/terrain.hpp"

namespace footfall::model {

std::string terrain_text(const TerrainSpec& spec);

// Throws std::invalid_argument("terrain file: token K ('...'): expected ...") on a syntax error
// (nesting of composites is limited to 16 levels, blocks and parts to 10000 each).
TerrainSpec parse_terrain_text(std::string_view text);

}  // namespace footfall::model
