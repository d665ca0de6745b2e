#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "footfall/control/gait.hpp"

namespace footfall::control {
namespace {

// Exact binary fractions of the period keep the phases exact.
TEST(Gait, TrotPhasesAndOffsets) {
  const GaitScheduler s(GaitParams::make(GaitType::kTrot, 1.0));  // T = 0.5, duty 0.5
  // t = t0 + 0.125: phi = 0.25. FR/RL (offset 0) in stance, subphase 0.5; FL/RR (offset 0.5)
  // at phase 0.75 -> swing, subphase 0.5.
  GaitState g = s.evaluate(1.125);
  EXPECT_DOUBLE_EQ(g.phi, 0.25);
  EXPECT_TRUE(g.legs[0].s_phi);
  EXPECT_TRUE(g.legs[3].s_phi);
  EXPECT_FALSE(g.legs[1].s_phi);
  EXPECT_FALSE(g.legs[2].s_phi);
  EXPECT_DOUBLE_EQ(g.legs[0].subphase, 0.5);
  EXPECT_DOUBLE_EQ(g.legs[1].phase, 0.75);
  EXPECT_DOUBLE_EQ(g.legs[1].subphase, 0.5);
  EXPECT_DOUBLE_EQ(g.legs[0].time_left_s, 0.125);
  EXPECT_DOUBLE_EQ(g.legs[1].time_left_s, 0.125);
  EXPECT_DOUBLE_EQ(g.legs[0].stance_duration_s, 0.25);
  EXPECT_DOUBLE_EQ(g.legs[0].swing_duration_s, 0.25);
  // One period later: identical.
  const GaitState g2 = s.evaluate(1.625);
  for (int i = 0; i < kNumLegs; ++i) {
    EXPECT_EQ(g2.legs[i].s_phi, g.legs[i].s_phi);
    EXPECT_DOUBLE_EQ(g2.legs[i].subphase, g.legs[i].subphase);
  }
  // Switch points: phi = 0.5 exactly -> FR lifts off (swing subphase 0), FL touches down.
  g = s.evaluate(1.25);
  EXPECT_FALSE(g.legs[0].s_phi);
  EXPECT_DOUBLE_EQ(g.legs[0].subphase, 0.0);
  EXPECT_TRUE(g.legs[1].s_phi);
  EXPECT_DOUBLE_EQ(g.legs[1].subphase, 0.0);
}

TEST(Gait, BeforeStartStands) {
  const GaitScheduler s(GaitParams::make(GaitType::kTrot, 1.0));
  const GaitState g = s.evaluate(0.5);
  for (const auto& leg : g.legs) {
    EXPECT_TRUE(leg.s_phi);
    EXPECT_EQ(leg.subphase, 0.0);
  }
}

TEST(Gait, StandIsAlwaysStance) {
  const GaitScheduler s(GaitParams::make(GaitType::kStand));
  for (double t : {0.0, 0.125, 0.3, 7.0}) {
    const GaitState g = s.evaluate(t);
    for (const auto& leg : g.legs) EXPECT_TRUE(leg.s_phi);
  }
  EXPECT_DOUBLE_EQ(s.evaluate(0.125).legs[0].subphase, 0.25);  // subphase = phase
}

struct Expect {
  double t;
  std::array<bool, kNumLegs> s_phi;
  std::array<double, kNumLegs> subphase;
};

void check(const GaitScheduler& s, const Expect& e) {
  const GaitState g = s.evaluate(e.t);
  for (int i = 0; i < kNumLegs; ++i) {
    EXPECT_EQ(g.legs[i].s_phi, e.s_phi[i]) << "t " << e.t << " leg " << i;
    EXPECT_NEAR(g.legs[i].subphase, e.subphase[i], 1e-12) << "t " << e.t << " leg " << i;
  }
}

TEST(Gait, Pace) {
  const GaitScheduler s(GaitParams::make(GaitType::kPace));  // T 0.5, duty 0.5, (0, .5, 0, .5)
  // phi = 0.25: FR, RR stance at 0.5; FL, RL swing at 0.5.
  check(s, {0.125, {true, false, true, false}, {0.5, 0.5, 0.5, 0.5}});
  // phi = 0.625: FR, RR swing at 0.25; FL, RL stance (phase 0.125) at 0.25.
  check(s, {0.3125, {false, true, false, true}, {0.25, 0.25, 0.25, 0.25}});
}

TEST(Gait, Bound) {
  const GaitScheduler s(GaitParams::make(GaitType::kBound));  // T 0.4, duty 0.4, (0,0,.5,.5)
  // t = 0.1: phi 0.25. Front phase 0.25 < 0.4 -> stance 0.625; hind phase 0.75 -> swing
  // (0.75 - 0.4) / 0.6.
  check(s, {0.1, {true, true, false, false}, {0.625, 0.625, 0.35 / 0.6, 0.35 / 0.6}});
}

TEST(Gait, Walk) {
  const GaitScheduler s(GaitParams::make(GaitType::kWalk));  // T 0.8, duty .75, (0,.5,.25,.75)
  // t = 0.1: phi 0.125. Phases FR .125, FL .625, RR .375, RL .875 (RL in swing).
  check(s, {0.1, {true, true, true, false}, {0.125 / 0.75, 0.625 / 0.75, 0.375 / 0.75, 0.5}});
  // The lateral sequence: each leg swings for a quarter, one after the other.
  int swinging_max = 0;
  for (int k = 0; k < 800; ++k) {
    const GaitState g = s.evaluate(k * 1e-3);
    int n = 0;
    for (const auto& leg : g.legs) n += leg.s_phi ? 0 : 1;
    swinging_max = std::max(swinging_max, n);
  }
  EXPECT_EQ(swinging_max, 1);
}

TEST(Gait, ValidationNamesTheParameter) {
  auto msg = [](GaitParams p) {
    try {
      p.validate();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  GaitParams p;
  p.period_s = 0;
  EXPECT_NE(msg(p).find("period_s"), std::string::npos);
  p = {};
  p.duty = 0;
  EXPECT_NE(msg(p).find("duty"), std::string::npos);
  p = {};
  p.offsets[2] = 1.0;
  EXPECT_NE(msg(p).find("offsets[2]"), std::string::npos);
  p = {};
  p.t0_s = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(msg(p).find("t0_s"), std::string::npos);
  EXPECT_THROW(GaitScheduler{p}, std::invalid_argument);
}

TEST(Gait, SubphaseStaysBelowOne) {
  const GaitScheduler s(GaitParams::make(GaitType::kTrot));
  for (int k = 0; k < 5000; ++k) {
    const GaitState g = s.evaluate(k * 1e-4);
    for (const auto& leg : g.legs) {
      EXPECT_GE(leg.subphase, 0.0);
      EXPECT_LT(leg.subphase, 1.0);
    }
  }
}

}  // namespace
}  // namespace footfall::control
