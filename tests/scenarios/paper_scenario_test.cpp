// The paper scenario is defined once, in scenarios/suite/paper_flat_trot.yaml (the paper's
// Section V-A study: "a slow, long period trotting gait with zero forward velocity and turn
// rate"), and the main job, the observer comparison and the suite all run that file.
#include <gtest/gtest.h>

#include <filesystem>

#include "footfall/scenarios/compare_observers.hpp"
#include "footfall/scenarios/scenario_file.hpp"
#include "footfall/scenarios/suite.hpp"

namespace fsc = footfall::scenarios;
namespace fc = footfall::control;

TEST(PaperScenario, TheFileLoadsAndIsTheSlowTrotInPlace) {
  const std::string path = fsc::paper_scenario_path();
  // In the shipped suite directory: `footfall suite` (and the main job's suite) runs it.
  EXPECT_EQ(std::filesystem::path(path).parent_path(), std::filesystem::path(fsc::default_suite_dir()));
  ASSERT_TRUE(std::filesystem::exists(path)) << path;
  const fsc::ScenarioFile sf = fsc::load_scenario_file(path);
  EXPECT_EQ(sf.name, "paper_flat_trot");
  ASSERT_EQ(sf.modes.size(), 2u);  // timed and event
  const fsc::SimulationConfig& c = sf.config;
  EXPECT_EQ(c.controller.gait.period_s, 0.8);  // slow, long period
  EXPECT_EQ(c.controller.gait.duty, 0.5);
  EXPECT_EQ(c.controller.gait.offsets, (fc::GaitParams::make(fc::GaitType::kTrot).offsets));
  EXPECT_EQ(c.command.v_forward, 0.0);  // zero forward velocity and turn rate
  EXPECT_EQ(c.command.v_lateral, 0.0);
  EXPECT_EQ(c.command.yaw_rate, 0.0);
  // The tuned covariances of Section V-A (the fmincon result).
  EXPECT_EQ(c.estimator.contact.fusion.var_w, 0.998);
  EXPECT_EQ(c.estimator.contact.fusion.var_v1, 0.841);
  EXPECT_EQ(c.estimator.contact.fusion.var_v2, 0.930);
}

TEST(PaperScenario, MainJobAndObserverComparisonUseTheFile) {
  const fsc::ScenarioFile sf = fsc::load_scenario_file(fsc::paper_scenario_path());
  for (const fc::ControlMode mode : {fc::ControlMode::kTimed, fc::ControlMode::kEventBased}) {
    const fsc::SimulationConfig want = sf.config_for(mode);
    const fsc::SimulationConfig got = fsc::paper_scenario_config(mode);  // the main job's runs
    EXPECT_EQ(got.name, want.name);
    EXPECT_EQ(got.controller.mode, mode);
    EXPECT_EQ(got.controller.gait.period_s, want.controller.gait.period_s);
    EXPECT_EQ(got.controller.gait.t0_s, want.controller.gait.t0_s);
    EXPECT_EQ(got.duration, want.duration);
    EXPECT_EQ(got.settle, want.settle);
    EXPECT_EQ(got.plant.sensors.seed, want.plant.sensors.seed);
  }
  // The comparison's base: the same file (timed), its own duration only when asked.
  const fsc::SimulationConfig base = fsc::observer_comparison_base();
  EXPECT_EQ(base.controller.gait.period_s, sf.config.controller.gait.period_s);
  EXPECT_EQ(base.controller.gait.t0_s, sf.config.controller.gait.t0_s);
  EXPECT_EQ(base.duration, sf.config.duration);
  EXPECT_EQ(base.controller.mode, fc::ControlMode::kTimed);
  EXPECT_EQ(base.estimator.observer.cutoff_hz, sf.config.estimator.observer.cutoff_hz);
  EXPECT_EQ(fsc::observer_comparison_base(2.5).duration, 2.5);
}
