// The leg-map text (model/leg_map_text.hpp), the grammar of --legs and of the plant FMU's
// robot.legs: a written map reads back as the same LegMapConfig; bad text names what is wrong;
// and the map it gives loads the ANYbotics-style robot (RF/LF/RH/LH feet) exactly as the same
// LegMapConfig built by hand.
#include "footfall/model/leg_map_text.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace fm = footfall::model;

namespace {

std::string message(const std::string& text) {
  try {
    (void)fm::parse_leg_map(text);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(accepted)";
}

}  // namespace

TEST(LegMapText, ReadsBackWhatItWrites) {
  fm::LegMapConfig legs;
  legs.foot_links = {"a", "", "RH_FOOT", ""};
  legs.joints[0] = {"j1", "j2", "j3"};
  legs.joints[3] = {"x", "y", "z"};  // joints without a foot: FOOT empty in the four-name form
  const std::string text = fm::leg_map_text(legs);
  EXPECT_EQ(text, "FR=a:j1:j2:j3,RR=RH_FOOT,RL=:x:y:z");
  EXPECT_EQ(fm::parse_leg_map(text), legs);
  EXPECT_TRUE(fm::has_leg_overrides(legs));
  // No overrides: the empty text, and back.
  EXPECT_EQ(fm::leg_map_text(fm::LegMapConfig{}), "");
  EXPECT_FALSE(fm::has_leg_overrides(fm::parse_leg_map("")));
  // The base's foot radius is kept; items in any order.
  fm::LegMapConfig base;
  base.default_foot_radius = 0.03;
  const fm::LegMapConfig parsed = fm::parse_leg_map("RL=b,FR=a", base);
  EXPECT_EQ(parsed.default_foot_radius, 0.03);
  EXPECT_EQ(parsed.foot_links[0], "a");
  EXPECT_EQ(parsed.foot_links[3], "b");
}

TEST(LegMapText, BadTextNamesWhatIsWrong) {
  for (const auto& [text, needle] : std::vector<std::pair<std::string, std::string>>{
           {"XX=a", "unknown leg 'XX'"},
           {"FR", "'FR' has no '='"},
           {"FR=a,FR=b", "leg FR given twice"},
           {"FR=a:b", "leg FR: give FOOT or FOOT:ABAD:HIP:KNEE"},
           {"FR=", "leg FR: empty name"},
           {"FR=a:j1::j3", "leg FR: empty name"},
           {"FR=a,", "'' has no '='"}}) {
    const std::string m = message(text);
    EXPECT_NE(m.find(needle), std::string::npos) << text << ": " << m;
    EXPECT_NE(m.find("got '" + text + "'"), std::string::npos) << m;
    EXPECT_NE(m.find(fm::kLegMapGrammar), std::string::npos) << m;
  }
  // What the text cannot spell is refused when written, naming the leg and the name.
  fm::LegMapConfig sep;
  sep.foot_links[1] = "a:b";
  EXPECT_THROW((void)fm::leg_map_text(sep), std::invalid_argument);
  fm::LegMapConfig partial;
  partial.joints[2][1] = "hip_only";
  try {
    (void)fm::leg_map_text(partial);
    ADD_FAILURE() << "one joint of three written";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("leg RR"), std::string::npos) << e.what();
  }
}

TEST(LegMapText, TheParsedMapLoadsTheRobotAsTheSameConfigDoes) {
  const std::string urdf = std::string(FOOTFALL_SOURCE_DIR) + "/tests/model/urdf/anybotics_style_80kg.urdf";
  fm::LegMapConfig by_hand;
  by_hand.foot_links = {"RF_FOOT", "LF_FOOT", "RH_FOOT", "LH_FOOT"};
  const fm::RobotDescription a = fm::load_quadruped(urdf, by_hand);
  const fm::RobotDescription b =
      fm::load_quadruped(urdf, fm::parse_leg_map("FR=RF_FOOT,FL=LF_FOOT,RR=RH_FOOT,RL=LH_FOOT"));
  ASSERT_TRUE(a.legs && b.legs);
  for (int leg = 0; leg < fm::kNumLegs; ++leg) {
    EXPECT_EQ((*a.legs)[leg].foot_link, (*b.legs)[leg].foot_link);
    EXPECT_EQ((*a.legs)[leg].body, (*b.legs)[leg].body);
  }
  // A wrong name is the loader's error, naming it.
  EXPECT_THROW((void)fm::load_quadruped(urdf, fm::parse_leg_map("FR=no_such_link")), fm::ModelError);
}
