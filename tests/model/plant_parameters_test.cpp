// The plant's parameter table (model/plant_parameters.hpp) against the structs it describes:
// each row reads and writes its own member and no other, its default is the model structs'
// own default (ContactParams{}, SensorParams{}, IntegratorConfig{}: the table cannot drift
// from them), the ranges refuse what they exclude by name, and the rule across rows holds.
#include "footfall/model/plant_parameters.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <stdexcept>
#include <string>

#include "../support/param_values.hpp"

namespace fm = footfall::model;
namespace fe = footfall::estimator;

TEST(PlantParameterTable, NamesAreUniqueAndEachRowOwnsOneMember) {
  std::set<std::string> names;
  footfall::testing::expect_rows_own_their_members(fm::plant_parameters(), names);
}

// The defaults are the model structs' own (a row reading the wrong member, or PlantParams
// changing one, fails here): the plant FMU's start values and the scenario defaults are these.
TEST(PlantParameterTable, DefaultsAreTheModelStructs) {
  const fm::PlantParams p;
  const auto get = [&p](const char* name) {
    const fm::PlantParamDef* row = fm::find_plant_parameter(name);
    EXPECT_NE(row, nullptr) << name;
    return row != nullptr ? row->get(p) : NAN;
  };
  EXPECT_EQ(get("contact.stiffness"), fm::ContactParams{}.stiffness);
  EXPECT_EQ(get("contact.slip_velocity"), fm::ContactParams{}.slip_velocity);
  // The foot spheres are the robot's (URDF, else robot.default_foot_radius), not a plant row.
  EXPECT_EQ(fm::find_plant_parameter("contact.foot_radius"), nullptr);
  EXPECT_EQ(get("sensors.noise.torque"), fm::SensorParams{}.tau_noise_std);
  EXPECT_EQ(get("sensors.noise.accel_bias"), fm::SensorParams{}.accel_bias_std);
  EXPECT_EQ(get("sample_period"), fm::SensorParams{}.dt);
  EXPECT_EQ(get("integrator.atol_u"), fm::IntegratorConfig{}.atol_u);
  EXPECT_EQ(get("integrator.max_steps"), static_cast<double>(fm::IntegratorConfig{}.max_steps));
  EXPECT_EQ(get("robot.rotors"), 0.0);            // exact
  EXPECT_EQ(get("sensors.encoder_counts"), 0.0);  // not given: the URDF's, else 4096
  EXPECT_EQ(p.sensors.encoder_counts_per_motor_rev, 4096);
  EXPECT_FALSE(fm::find_problem(p).has_value());
  EXPECT_NO_THROW(fm::validate(p));
}

TEST(PlantParameterTable, EveryRowIsCheckedByName) {
  for (const fm::PlantParamDef& row : fm::plant_parameters()) {
    EXPECT_TRUE(fe::allowed(row, fe::default_value(row))) << row.name;
    // A bool or choice member cannot hold a bad value (the choice's setter maps every index).
    if (row.kind == fe::ParamKind::kBoolean || row.kind == fe::ParamKind::kChoice) continue;
    fm::PlantParams p;
    const double bad = row.kind == fe::ParamKind::kInteger ? row.range.hi + 1.0
                       : std::isfinite(row.range.hi)
                           ? (row.range.hi_open ? row.range.hi : std::nextafter(row.range.hi, INFINITY))
                           : -1.0;
    row.set(p, bad);
    try {
      fm::validate(p);
      ADD_FAILURE() << row.name << " = " << bad << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("parameter " + std::string(row.name) + " = "),
                std::string::npos)
          << e.what();
    }
  }
}

// The joint-rate low-pass must stay below Nyquist of the sample period (sampling theorem:
// a cutoff at or above 0.5 / h cannot be represented on the grid).
TEST(PlantParameterTable, VelocityCutoffIsBelowNyquist) {
  fm::PlantParams p;
  p.sensors.dt = 2e-3;
  p.sensors.velocity_cutoff_hz = 249.0;
  EXPECT_FALSE(fm::find_problem(p).has_value());
  p.sensors.velocity_cutoff_hz = 250.0;
  const auto problem = fm::find_problem(p);
  ASSERT_TRUE(problem.has_value());
  EXPECT_EQ(problem->param->name, "sensors.velocity_cutoff_hz");
  EXPECT_EQ(problem->rule, "< 0.5 / sample_period = 250 Hz (Nyquist)");
}

// sensors.encoder_counts = 0 is "not given"; any other value is given and kept.
TEST(PlantParameterTable, EncoderCountsZeroMeansNotGiven) {
  const fm::PlantParamDef& row = *fm::find_plant_parameter("sensors.encoder_counts");
  fm::PlantParams p;
  row.set(p, 20000);
  EXPECT_TRUE(p.encoder_counts_given);
  EXPECT_EQ(p.sensors.encoder_counts_per_motor_rev, 20000);
  row.set(p, 0);
  EXPECT_FALSE(p.encoder_counts_given);
  EXPECT_EQ(p.sensors.encoder_counts_per_motor_rev, fm::SensorParams{}.encoder_counts_per_motor_rev);
}

// The encoder rule in one place: a given count is kept, else the robot's stated one, else 4096.
TEST(PlantParameterTable, StatedEncoderCountsApplyOnlyWhenNoneWasGiven) {
  fm::PlantParams p;
  p.use_stated_encoder_counts(0);  // the robot states none
  EXPECT_EQ(p.sensors.encoder_counts_per_motor_rev, 4096);
  p.use_stated_encoder_counts(20000);
  EXPECT_EQ(p.sensors.encoder_counts_per_motor_rev, 20000);
  fm::find_plant_parameter("sensors.encoder_counts")->set(p, 8192);
  p.use_stated_encoder_counts(16384);
  EXPECT_EQ(p.sensors.encoder_counts_per_motor_rev, 8192);
}

// sensors.gear_ratio: element i is joint role i (abad, hip, knee) of every leg, as the 12
// per-joint ratios of SensorParams (leg-major); its default is Cheetah 3's; an element outside
// (0, 1000] is refused naming the element.
TEST(PlantParameterTable, GearRatioRowSetsEveryLegsJointRole) {
  const fm::PlantVectorDef& row = fm::plant_vector_parameters()[0];
  ASSERT_EQ(row.name, "sensors.gear_ratio");
  ASSERT_EQ(row.size, 3);
  fm::PlantParams p;
  for (int i = 0; i < 3; ++i) EXPECT_EQ(row.get(p, i), fm::cheetah3_gear_ratios()[static_cast<std::size_t>(i)]);
  row.set(p, 1, 9.1);
  for (int leg = 0; leg < 4; ++leg) {
    EXPECT_EQ(p.sensors.gear_ratio[static_cast<std::size_t>(3 * leg + 1)], 9.1) << leg;
    EXPECT_EQ(p.sensors.gear_ratio[static_cast<std::size_t>(3 * leg)], 7.667) << leg;
    EXPECT_EQ(p.sensors.gear_ratio[static_cast<std::size_t>(3 * leg + 2)], 8.846) << leg;
  }
  EXPECT_TRUE(fm::uniform_gear_ratios(p.sensors));
  p.sensors.gear_ratio[4] = 5.0;  // FL's hip alone: no value of the row says this
  EXPECT_FALSE(fm::uniform_gear_ratios(p.sensors));
  row.set(p, 2, 0.0);
  try {
    fm::validate(p);
    ADD_FAILURE() << "a gear ratio of 0 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("parameter sensors.gear_ratio[2] = 0 is invalid: must be in (0, 1000]"),
              std::string::npos)
        << e.what();
  }
}
