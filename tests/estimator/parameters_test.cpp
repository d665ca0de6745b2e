// The estimator's parameter table (estimator/parameters.hpp) against the structs it describes:
// each row reads and writes its own member and no other, its default is the struct's, the
// validate() messages name the row, and the ranges are those the rows state.
#include "footfall/estimator/parameters.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <stdexcept>
#include <string>

#include "../support/param_values.hpp"

namespace fe = footfall::estimator;

using footfall::testing::expect_rows_own_their_members;

TEST(ParameterTable, NamesAreUniqueAndEachRowOwnsOneMember) {
  std::set<std::string> names;
  expect_rows_own_their_members(fe::estimator_parameters(), names);
  expect_rows_own_their_members(fe::state_estimator_parameters(), names);
}

TEST(ParameterTable, KalmanFilterRowsAreCheckedByName) {
  EXPECT_NO_THROW(fe::validate(fe::StateEstimatorParams{}));
  for (const fe::StateParamDef& p : fe::state_estimator_parameters()) {
    EXPECT_TRUE(fe::allowed(p, fe::default_value(p))) << p.name;
    if (p.kind == fe::ParamKind::kBoolean) continue;
    fe::StateEstimatorParams e;
    p.set(e, p.range.hi_open ? p.range.hi : std::nextafter(p.range.hi, INFINITY));
    try {
      fe::validate(e);
      ADD_FAILURE() << p.name << " above its range accepted";
    } catch (const std::invalid_argument& ex) {
      EXPECT_NE(std::string(ex.what()).find("parameter " + std::string(p.name) + " = "), std::string::npos)
          << ex.what();
    }
  }
}

TEST(ParameterTable, DefaultsAreValidAndEveryRowIsChecked) {
  EXPECT_FALSE(fe::find_problem(fe::EstimatorParams{}).has_value());
  EXPECT_NO_THROW(fe::validate(fe::EstimatorParams{}));
  for (const fe::ParamDef& p : fe::estimator_parameters()) {
    EXPECT_TRUE(fe::allowed(p, fe::default_value(p))) << p.name;
    if (p.kind == fe::ParamKind::kBoolean) continue;  // a bool member cannot hold a bad value
    // Just outside the range (or not a choice / not 0 or 1): refused, naming the row.
    double bad = std::nan("");
    if (p.kind == fe::ParamKind::kChoice) bad = static_cast<double>(p.choices.size());
    else if (std::isfinite(p.range.hi)) bad = p.range.hi_open ? p.range.hi : std::nextafter(p.range.hi, INFINITY);
    if (p.kind == fe::ParamKind::kInteger) bad = p.range.hi + 1.0;
    fe::EstimatorParams e;
    p.set(e, bad);
    try {
      fe::validate(e);
      ADD_FAILURE() << p.name << " = " << bad << " accepted";
    } catch (const std::invalid_argument& ex) {
      const std::string msg = ex.what();
      EXPECT_NE(msg.find("parameter " + std::string(p.name) + " = "), std::string::npos) << msg;
      EXPECT_NE(msg.find(fe::rule_text(p)), std::string::npos) << msg;
    }
  }
}

// The rules across rows (parameters.hpp), at their closed-form limits.
TEST(ParameterTable, CrossRowRules) {
  fe::EstimatorParams e;
  e.observer.dt = 1e-3;
  e.observer.cutoff_hz = 499.999;
  EXPECT_FALSE(fe::find_problem(e).has_value());
  e.observer.cutoff_hz = 500.0;  // 0.5 / dt: Nyquist
  ASSERT_TRUE(fe::find_problem(e).has_value());
  EXPECT_EQ(fe::find_problem(e)->param->name, "cutoff_hz");
  e.observer.kind = fe::ObserverKind::kIntegral;
  e.observer.cutoff_hz = 159.0;  // 1 / (2 pi dt) = 159.1549 Hz
  EXPECT_FALSE(fe::find_problem(e).has_value());
  e.observer.cutoff_hz = 159.2;
  EXPECT_EQ(fe::find_problem(e)->param->name, "cutoff_hz");
  e = {};
  e.hysteresis.on_level = 0.3;  // the default off_level 0.4 is now above it
  ASSERT_TRUE(fe::find_problem(e).has_value());
  EXPECT_EQ(fe::find_problem(e)->param->name, "hysteresis.off_level");
  EXPECT_EQ(fe::find_problem(e)->rule, "<= hysteresis.on_level = 0.3");
  e.hysteresis.off_level = 0.3;
  EXPECT_FALSE(fe::find_problem(e).has_value());
}
