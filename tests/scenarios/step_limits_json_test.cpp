// The run JSON's integrator diagnostics (suite_json.cpp: integrator.bdf_order_samples and
// integrator.limiting, from model::IntegratorStats and model::named_step_limits): every sample
// counted once in each, the components named as the plant names them, and the resume reader
// (result_from_run_json) giving back what was written.
#include <gtest/gtest.h>

#include <string>

#include "footfall/model/plant.hpp"
#include "footfall/scenarios/json.hpp"
#include "footfall/scenarios/scenario_file.hpp"
#include "footfall/scenarios/simulation.hpp"
#include "footfall/scenarios/suite.hpp"

namespace fsc = footfall::scenarios;

TEST(StepLimitsJson, EverySampleCountedOnceAndReadBackAsWritten) {
  const fsc::SimulationConfig cfg =
      fsc::parse_scenario("name: t\nduration: 0.6\nsettle: 0\n", "step_limits_json").config;
  fsc::RunReport run;
  run.result = fsc::run_simulation(cfg);
  const long samples = static_cast<long>(run.result.trace.size()) - 1;  // advances after t = 0
  ASSERT_EQ(samples, 600);
  const std::string text = fsc::run_json(run);
  const fsc::Json in = fsc::Json::parse(text).at("integrator");
  long by_order = 0, by_component = 0, previous = samples;
  for (const fsc::Json& n : in.at("bdf_order_samples").items()) by_order += long(n.as_number());
  const auto& limiting = in.at("limiting").items();
  ASSERT_FALSE(limiting.empty());
  for (const fsc::Json& l : limiting) {
    const long n = long(l.at("samples").as_number());
    EXPECT_GT(n, 0);
    EXPECT_LE(n, previous) << "most samples first";
    previous = n;
    by_component += n;
    const std::string c = l.at("component").as_string();
    const bool joint = c.size() > 5 && (c.ends_with(" rate") || c.ends_with(" angle"));
    EXPECT_TRUE(joint || c.starts_with("trunk ")) << c;
  }
  EXPECT_EQ(by_order, samples);
  EXPECT_EQ(by_component, samples);

  const fsc::SimulationResult back = fsc::result_from_run_json(text);
  EXPECT_EQ(back.integrator.bdf_order, run.result.integrator.bdf_order);
  EXPECT_EQ(back.step_limits, run.result.step_limits);
}
