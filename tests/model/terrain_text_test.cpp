// The terrain text format (model/terrain_text.hpp): a written terrain reads back as the same
// spec, field for field, so the terrain it builds gives the same height and gradient bit for
// bit (the property the plant FMU's terrain file relies on: tests/scenarios/
// plant_fmu_loop_test.cpp checks a whole run); syntax errors name the token.
#include "footfall/model/terrain_text.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace fm = footfall::model;

namespace {

fm::TerrainSpec every_kind() {
  fm::RoughParams rough;
  rough.amplitude = 0.0123456789012345;
  rough.correlation_length = 0.1 / 3.0;
  rough.seed = 18446744073709551ULL;
  rough.num_waves = 32;
  rough.mean_height = -1e-3;
  fm::StepParams step;
  step.x_edge = 1.0 / 7.0;
  step.height_after = 0.05;
  fm::BoxesParams boxes;
  boxes.base_height = 0.001;
  boxes.blocks = {{0.1, 0.5, -0.3, 0.3, 0.04}, {0.6, 0.9, -0.2, 0.25, 0.1}};
  const fm::SlopeParams slope = fm::SlopeParams::incline_along_x(0.1);
  fm::CompositeParams inner{{fm::TerrainSpec{fm::FlatParams{-0.0}}, fm::TerrainSpec{slope}}};
  return fm::TerrainSpec{fm::CompositeParams{
      {fm::TerrainSpec{rough}, fm::TerrainSpec{step}, fm::TerrainSpec{boxes}, fm::TerrainSpec{inner}}}};
}

}  // namespace

TEST(TerrainText, EveryKindReadsBackBitForBit) {
  const fm::TerrainSpec spec = every_kind();
  const std::string text = fm::terrain_text(spec);
  const fm::TerrainSpec back = fm::parse_terrain_text(text);
  EXPECT_EQ(fm::terrain_text(back), text);
  const auto a = fm::make_terrain(spec);
  const auto b = fm::make_terrain(back);
  for (int i = 0; i < 200; ++i) {
    const double x = -0.5 + 0.0071 * i, y = 0.3 * std::sin(i);
    const fm::TerrainSample sa = a->sample(x, y), sb = b->sample(x, y);
    ASSERT_EQ(sa.height, sb.height) << x << " " << y;
    ASSERT_EQ(sa.gradient, sb.gradient) << x << " " << y;
  }
}

TEST(TerrainText, CommentsAndLayoutAreFree) {
  const fm::TerrainSpec spec = fm::parse_terrain_text(
      "# a hand-written file\nfootfall-terrain 1\nboxes 0 0.02 1 # base, edge, count\n"
      "  block 0 1 -1 1 0.05\n");
  const auto& boxes = std::get<fm::BoxesParams>(spec.params);
  ASSERT_EQ(boxes.blocks.size(), 1u);
  EXPECT_EQ(boxes.blocks[0].top, 0.05);
}

TEST(TerrainText, SyntaxErrorsNameTheToken) {
  const auto message = [](const std::string& text) -> std::string {
    try {
      fm::parse_terrain_text(text);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "(accepted)";
  };
  EXPECT_EQ(message("footfall-terrain 2 flat 0"),
            "terrain file: token 2 ('2'): expected '1'");
  EXPECT_EQ(message("footfall-terrain 1 hill 0"),
            "terrain file: token 3 ('hill'): expected a terrain kind: flat, step, slope, rough, "
            "boxes or composite");
  EXPECT_EQ(message("footfall-terrain 1 flat nan"),
            "terrain file: token 4 ('nan'): expected a finite number");
  EXPECT_EQ(message("footfall-terrain 1 flat 0.1x"),
            "terrain file: token 4 ('0.1x'): expected a finite number");
  EXPECT_EQ(message("footfall-terrain 1 flat 0 flat 1"),
            "terrain file: token 5 ('flat'): expected the end of the file (one terrain per file)");
  EXPECT_EQ(message("footfall-terrain 1 boxes 0 0.02 2 block 0 1 0 1 0.1"),
            "terrain file: token 13 ('end of file'): expected more");
  EXPECT_EQ(message("footfall-terrain 1 rough 0.01 0.2 -1 64 0"),
            "terrain file: token 6 ('-1'): expected a whole number in [0, 9223372036854775807]");
  std::string deep = "footfall-terrain 1 ";
  for (int i = 0; i < 17; ++i) deep += "composite 1 ";
  deep += "flat 0";
  EXPECT_NE(message(deep).find("at most 16 nested composites"), std::string::npos) << message(deep);
}
