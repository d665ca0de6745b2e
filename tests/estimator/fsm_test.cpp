// Event-based FSM: scripted contact sequences give exact modes and transition times.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <tuple>
#include <stdexcept>
#include <string>
#include <vector>

#include "footfall/estimator/event_fsm.hpp"

namespace fe = footfall::estimator;
using M = fe::LegMode;

namespace {

constexpr double kDt = 1e-3;
double tick_time(int k) { return k * kDt; }

struct Expected {
  int tick;
  M from, to;
};

// Scheduled stance on ticks [100, 200) and [300, 400), swing otherwise.
bool schedule(int k) { return (k >= 100 && k < 200) || (k >= 300 && k < 400); }

struct ScriptRun {
  std::vector<fe::Transition> log;
  std::vector<M> mode;  // leg 0 after each tick
  std::vector<fe::LegFlags> flags;
};

// Scripts leg 0 (the other legs stay in scheduled swing without contact); returns leg 0's
// transitions.
ScriptRun run(const std::function<bool(int)>& s_hat, int ticks = 250, fe::FsmParams params = {},
        const std::function<bool(int)>& s_phi = schedule) {
  fe::EventFsm fsm(params);
  ScriptRun r;
  for (int k = 0; k < ticks; ++k) {
    fsm.update(tick_time(k), {s_phi(k), false, false, false}, {s_hat(k), false, false, false});
    r.mode.push_back(fsm.mode(0));
    r.flags.push_back(fsm.flags(0));
  }
  for (int i = 0; i < fsm.log().size(); ++i) {
    if (fsm.log()[i].leg == 0) r.log.push_back(fsm.log()[i]);
  }
  return r;
}

void expect_log(const ScriptRun& r, const std::vector<Expected>& expected) {
  ASSERT_EQ(r.log.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    SCOPED_TRACE("transition " + std::to_string(i));
    EXPECT_EQ(r.log[i].leg, 0);
    EXPECT_EQ(r.log[i].time_s, tick_time(expected[i].tick));
    EXPECT_EQ(r.log[i].from, expected[i].from)
        << fe::leg_mode_name(r.log[i].from) << " vs " << fe::leg_mode_name(expected[i].from);
    EXPECT_EQ(r.log[i].to, expected[i].to)
        << fe::leg_mode_name(r.log[i].to) << " vs " << fe::leg_mode_name(expected[i].to);
  }
}

bool in(int k, int lo, int hi) { return k >= lo && k <= hi; }  // inclusive

}  // namespace

TEST(EventFsm, OnTimeContactAndLiftOffWithLingeringDetection) {
  // Contact detected exactly at the scheduled touchdown; after the scheduled lift-off the
  // detector still reports contact for 4 ticks, which must not read as an early contact.
  const ScriptRun r = run([](int k) { return in(k, 100, 203) || in(k, 300, 403); }, 450);
  expect_log(r, {{100, M::kSwing, M::kStance},
                 {200, M::kStance, M::kSwing},
                 {300, M::kSwing, M::kStance},
                 {400, M::kStance, M::kSwing}});
  EXPECT_TRUE(r.flags[150].balance_available);
  EXPECT_FALSE(r.flags[150].hold_foot);
  EXPECT_FALSE(r.flags[202].balance_available);
}

TEST(EventFsm, OnTimeContactWithDetectionDelayPassesThroughLateContact) {
  const ScriptRun r = run([](int k) { return in(k, 104, 203); });
  expect_log(r, {{100, M::kSwing, M::kLateContact},
                 {104, M::kLateContact, M::kStance},
                 {200, M::kStance, M::kSwing}});
}

TEST(EventFsm, EarlyContactHoldsThenJoinsBalanceAfterDelay) {
  const ScriptRun r = run([](int k) { return in(k, 80, 203); });  // t_delay = 10 ticks
  expect_log(r, {{80, M::kSwing, M::kEarlyContact},
                 {90, M::kEarlyContact, M::kStance},
                 {200, M::kStance, M::kSwing}});
  for (int k = 80; k < 90; ++k) {
    EXPECT_TRUE(r.flags[k].hold_foot) << k;
    EXPECT_FALSE(r.flags[k].balance_available) << k;
  }
  EXPECT_TRUE(r.flags[90].balance_available);
  EXPECT_TRUE(r.flags[199].balance_available);
  EXPECT_FALSE(r.flags[79].hold_foot);
}

TEST(EventFsm, EarlyContactJustBeforeTouchdownJoinsWhenTheScheduleCatchesUp) {
  const ScriptRun r = run([](int k) { return in(k, 95, 203); });
  expect_log(r, {{95, M::kSwing, M::kEarlyContact},
                 {100, M::kEarlyContact, M::kStance},
                 {200, M::kStance, M::kSwing}});
}

TEST(EventFsm, FleetingEarlyContactResumesSwing) {
  const ScriptRun r = run([](int k) { return in(k, 60, 64) || in(k, 100, 203); });
  expect_log(r, {{60, M::kSwing, M::kEarlyContact},
                 {65, M::kEarlyContact, M::kSwing},
                 {100, M::kSwing, M::kStance},
                 {200, M::kStance, M::kSwing}});
}

TEST(EventFsm, ConfirmedEarlyContactLostBeforeScheduledStanceResumesSwing) {
  const ScriptRun r = run([](int k) { return in(k, 70, 84); }, 450);
  expect_log(r, {{70, M::kSwing, M::kEarlyContact},
                 {80, M::kEarlyContact, M::kStance},
                 {85, M::kStance, M::kSwing},
                 {100, M::kSwing, M::kLateContact},
                 {200, M::kLateContact, M::kSwing},
                 {300, M::kSwing, M::kLateContact},
                 {400, M::kLateContact, M::kSwing}});
}

TEST(EventFsm, LateContactKeepsExtendingUntilContact) {
  const ScriptRun r = run([](int k) { return in(k, 130, 203); });
  expect_log(r, {{100, M::kSwing, M::kLateContact},
                 {130, M::kLateContact, M::kStance},
                 {200, M::kStance, M::kSwing}});
  for (int k = 100; k < 130; ++k) {
    EXPECT_TRUE(r.flags[k].extend_to_ground) << k;
    EXPECT_FALSE(r.flags[k].balance_available) << k;
  }
  EXPECT_FALSE(r.flags[130].extend_to_ground);
  EXPECT_TRUE(r.flags[130].balance_available);
}

TEST(EventFsm, LateContactTimesOutAndLiftOffFollowsTheSchedule) {
  fe::FsmParams p;
  p.search_timeout_s = 0.05;
  const ScriptRun r = run([](int k) { return in(k, 300, 403); }, 450, p);
  expect_log(r, {{100, M::kSwing, M::kLateContact},
                 {150, M::kLateContact, M::kContactTimeout},
                 {200, M::kContactTimeout, M::kSwing},
                 {300, M::kSwing, M::kStance},
                 {400, M::kStance, M::kSwing}});
  EXPECT_TRUE(r.flags[170].hold_foot);
  EXPECT_FALSE(r.flags[170].extend_to_ground);
  EXPECT_FALSE(r.flags[170].balance_available);
}

TEST(EventFsm, BounceLeavesAndRejoinsBalance) {
  const ScriptRun r = run([](int k) { return in(k, 100, 109) || in(k, 115, 203); });
  expect_log(r, {{100, M::kSwing, M::kStance},
                 {110, M::kStance, M::kContactLost},
                 {115, M::kContactLost, M::kStance},
                 {200, M::kStance, M::kSwing}});
  for (int k = 110; k < 115; ++k) {
    EXPECT_FALSE(r.flags[k].balance_available) << k;
    EXPECT_TRUE(r.flags[k].extend_to_ground) << k;
  }
}

TEST(EventFsm, SlipForTheRestOfStanceEndsAtScheduledLiftOff) {
  const ScriptRun r = run([](int k) { return in(k, 100, 149); }, 450);
  expect_log(r, {{100, M::kSwing, M::kStance},
                 {150, M::kStance, M::kContactLost},
                 {200, M::kContactLost, M::kSwing},
                 {300, M::kSwing, M::kLateContact},
                 {400, M::kLateContact, M::kSwing}});
  fe::FsmParams p;
  p.search_timeout_s = 0.03;
  const ScriptRun rt = run([](int k) { return in(k, 100, 149); }, 250, p);
  expect_log(rt, {{100, M::kSwing, M::kStance},
                  {150, M::kStance, M::kContactLost},
                  {180, M::kContactLost, M::kContactTimeout},
                  {200, M::kContactTimeout, M::kSwing}});
}

TEST(EventFsm, StartInStance) {
  fe::FsmParams p;
  p.start_in_stance = true;
  const ScriptRun r = run([](int k) { return k < 53; }, 100, p, [](int k) { return k < 50; });
  ASSERT_EQ(r.mode[0], M::kStance);
  expect_log(r, {{50, M::kStance, M::kSwing}});
}

TEST(EventFsm, LegsAreIndependentAndLoggedWithTheirIndex) {
  fe::EventFsm fsm;
  for (int k = 0; k < 250; ++k) {
    const bool sp = schedule(k);
    // leg 0 on time, leg 1 early at 80, leg 2 late at 120, leg 3 bounces at 150..154
    fsm.update(tick_time(k), {sp, sp, sp, sp},
               {in(k, 100, 203), in(k, 80, 203), in(k, 120, 203),
                in(k, 100, 149) || in(k, 155, 203)});
  }
  std::vector<std::tuple<int, int, M, M>> got;
  for (int i = 0; i < fsm.log().size(); ++i) {
    const auto& tr = fsm.log()[i];
    got.emplace_back(static_cast<int>(std::lround(tr.time_s / kDt)), tr.leg, tr.from, tr.to);
  }
  const std::vector<std::tuple<int, int, M, M>> expected{
      {80, 1, M::kSwing, M::kEarlyContact},   {90, 1, M::kEarlyContact, M::kStance},
      {100, 0, M::kSwing, M::kStance},        {100, 2, M::kSwing, M::kLateContact},
      {100, 3, M::kSwing, M::kStance},        {120, 2, M::kLateContact, M::kStance},
      {150, 3, M::kStance, M::kContactLost},  {155, 3, M::kContactLost, M::kStance},
      {200, 0, M::kStance, M::kSwing},        {200, 1, M::kStance, M::kSwing},
      {200, 2, M::kStance, M::kSwing},        {200, 3, M::kStance, M::kSwing}};
  EXPECT_EQ(got, expected);
}

TEST(EventFsm, TransitionLogIsABoundedRing) {
  fe::TransitionLog log(3);
  for (int i = 0; i < 5; ++i) log.push({0.1 * i, i % 4, M::kSwing, M::kStance});
  EXPECT_EQ(log.size(), 3);
  EXPECT_EQ(log.total(), 5u);
  EXPECT_EQ(log.dropped(), 2u);
  EXPECT_EQ(log[0].time_s, 0.1 * 2);  // oldest kept
  EXPECT_EQ(log[2].time_s, 0.1 * 4);
  log.clear();
  EXPECT_EQ(log.size(), 0);
}

TEST(EventFsm, SaveLoadRestoresBitIdentically) {
  fe::EventFsm a;
  const auto s_hat = [](int k) { return in(k, 80, 203) || in(k, 320, 350); };
  for (int k = 0; k < 150; ++k) a.update(tick_time(k), {schedule(k), false, false, false},
                                         {s_hat(k), false, false, false});
  std::vector<double> saved;
  fe::StateWriter w(saved);
  a.save_state(w);
  fe::EventFsm b;
  fe::StateReader rd(saved);
  b.load_state(rd);
  EXPECT_TRUE(rd.at_end());
  fe::EventFsm c = a;
  for (int k = 150; k < 450; ++k) {
    const std::array<bool, 4> sp{schedule(k), false, false, false};
    const std::array<bool, 4> sh{s_hat(k), false, false, false};
    a.update(tick_time(k), sp, sh);
    b.update(tick_time(k), sp, sh);
    c.update(tick_time(k), sp, sh);
    ASSERT_EQ(a.mode(0), b.mode(0));
    ASSERT_EQ(a.mode(0), c.mode(0));
  }
  ASSERT_EQ(a.log().size(), b.log().size());
  for (int i = 0; i < a.log().size(); ++i) {
    EXPECT_EQ(a.log()[i].time_s, b.log()[i].time_s);
    EXPECT_EQ(a.log()[i].to, b.log()[i].to);
  }
}

TEST(EventFsm, ParameterValidationNamesParameterAndValue) {
  const auto msg_of = [](const fe::FsmParams& p) {
    try {
      fe::EventFsm f(p);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  fe::FsmParams p;
  p.t_delay_s = -0.1;
  EXPECT_NE(msg_of(p).find("parameter t_delay = -0.1 is invalid: must be in [0, 10] s"), std::string::npos) << msg_of(p);
  p = {};
  p.search_timeout_s = 0.0;
  EXPECT_NE(msg_of(p).find("parameter search_timeout = 0"), std::string::npos) << msg_of(p);
  p = {};
  p.log_capacity = 0;
  EXPECT_NE(msg_of(p).find("parameter log_capacity = 0 is invalid: must be a whole number in [1, 1048576]"), std::string::npos) << msg_of(p);
  EXPECT_EQ(msg_of(fe::FsmParams{}), "");
}

// ---------------------------------------------------------------------------------------------
// The paper's hold rule (Section VI, FsmParams::hold_every_contact): every touchdown of a
// swinging leg holds the foot for t_delay (10 ticks) before balance, early or on time.
namespace {
fe::FsmParams hold_rule() {
  fe::FsmParams p;
  p.hold_every_contact = true;
  return p;
}
}  // namespace

TEST(EventFsmHoldRule, OnTimeContactHoldsForTheDelay) {
  const ScriptRun r = run([](int k) { return in(k, 100, 203); }, 250, hold_rule());
  expect_log(r, {{100, M::kSwing, M::kTouchdown},
                 {110, M::kTouchdown, M::kStance},
                 {200, M::kStance, M::kSwing}});
  for (int k = 100; k < 110; ++k) {
    EXPECT_TRUE(r.flags[k].hold_foot) << k;
    EXPECT_FALSE(r.flags[k].balance_available) << k;
  }
  EXPECT_TRUE(r.flags[110].balance_available);
  EXPECT_EQ(fe::leg_mode_name(M::kTouchdown), "Touchdown");
}

TEST(EventFsmHoldRule, EarlyContactHoldsTheFullDelayAlthoughTheScheduleCatchesUp) {
  // Without the rule this joins at 100 (EarlyContactJustBeforeTouchdown...); with it at 95 + 10.
  const ScriptRun r = run([](int k) { return in(k, 95, 203); }, 250, hold_rule());
  expect_log(r, {{95, M::kSwing, M::kEarlyContact},
                 {105, M::kEarlyContact, M::kStance},
                 {200, M::kStance, M::kSwing}});
  EXPECT_TRUE(r.flags[102].hold_foot);
}

TEST(EventFsmHoldRule, LateContactFoundHoldsForTheDelay) {
  const ScriptRun r = run([](int k) { return in(k, 104, 203); }, 250, hold_rule());
  expect_log(r, {{100, M::kSwing, M::kLateContact},
                 {104, M::kLateContact, M::kTouchdown},
                 {114, M::kTouchdown, M::kStance},
                 {200, M::kStance, M::kSwing}});
}

TEST(EventFsmHoldRule, FleetingContactRestartsTheDelay) {
  const ScriptRun r =
      run([](int k) { return in(k, 100, 103) || in(k, 120, 203); }, 250, hold_rule());
  expect_log(r, {{100, M::kSwing, M::kTouchdown},
                 {104, M::kTouchdown, M::kLateContact},
                 {120, M::kLateContact, M::kTouchdown},
                 {130, M::kTouchdown, M::kStance},
                 {200, M::kStance, M::kSwing}});
}

TEST(EventFsmHoldRule, ScheduledLiftOffEndsTheHold) {
  // Contact found 5 ticks before the scheduled lift-off: the schedule lifts the leg (fell)
  // before t_delay passed; the lingering detection after 200 is not an early contact.
  const ScriptRun r = run([](int k) { return in(k, 195, 249); }, 250, hold_rule());
  expect_log(r, {{100, M::kSwing, M::kLateContact},
                 {195, M::kLateContact, M::kTouchdown},
                 {200, M::kTouchdown, M::kSwing}});
}

TEST(EventFsmHoldRule, StanceLegReDetectingContactBalancesAtOnce) {
  // Not a touchdown from a swing: ContactLost -> Stance immediately, as without the rule.
  const ScriptRun r =
      run([](int k) { return in(k, 100, 150) || in(k, 153, 203); }, 250, hold_rule());
  expect_log(r, {{100, M::kSwing, M::kTouchdown},
                 {110, M::kTouchdown, M::kStance},
                 {151, M::kStance, M::kContactLost},
                 {153, M::kContactLost, M::kStance},
                 {200, M::kStance, M::kSwing}});
}

TEST(EventFsmHoldRule, ZeroDelayBalancesAtOnce) {
  fe::FsmParams p = hold_rule();
  p.t_delay_s = 0.0;
  const ScriptRun r = run([](int k) { return in(k, 100, 203); }, 250, p);
  expect_log(r, {{100, M::kSwing, M::kStance}, {200, M::kStance, M::kSwing}});
}
