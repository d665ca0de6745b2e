// footfall tune: the cached replay reproduces the in-loop estimator bit for bit, a full
// InProcessEstimator replay with other parameters matches the cached evaluation bit for bit,
// tuning lowers the paper's cost J on a small case (deterministically), and the parameter
// file round-trips.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <iostream>

#include "footfall/fmu/sensor_estimator.hpp"
#include "footfall/model/robot_description.hpp"
#include "footfall/scenarios/scenario_file.hpp"
#include "footfall/scenarios/simulation.hpp"
#include "footfall/estimator/parameters.hpp"
#include "footfall/scenarios/tune.hpp"

namespace fsc = footfall::scenarios;
namespace fe = footfall::estimator;

namespace {

fsc::SimulationConfig small_config() {
  fsc::SimulationConfig cfg;
  cfg.name = "tune_small";
  cfg.duration = 2.0;
  cfg.settle = 0.5;
  cfg.controller.mode = footfall::control::ControlMode::kTimed;
  cfg.record_trace = true;
  cfg.record_estimator_inputs = true;
  return cfg;
}

struct Recorded {
  fsc::SimulationConfig cfg = small_config();
  fsc::SimulationResult res = fsc::run_simulation(cfg);
  fsc::TuneRun run = fsc::make_tune_run(cfg, res);
};

const Recorded& recorded() {
  static const Recorded r;
  return r;
}

fsc::TunedParams defaults(const fsc::SimulationConfig& cfg) {
  return {cfg.estimator.contact, cfg.estimator.hysteresis};
}

}  // namespace

TEST(Tune, CachedReplayReproducesInLoopEstimatorBitForBit) {
  const Recorded& r = recorded();
  ASSERT_FALSE(r.res.locomotion.fell);
  ASSERT_EQ(r.res.trace.size(), r.run.samples());
  ASSERT_GT(r.run.samples(), 1500u);
  const fsc::ContactReplay rep = fsc::replay_contact(r.run, defaults(r.cfg));
  for (size_t k = 0; k < r.run.samples(); ++k)
    for (int l = 0; l < fsc::kNumLegs; ++l) {
      ASSERT_EQ(rep.p_contact[k][l], r.res.trace[k].legs[l].p_contact) << "k " << k << " leg " << l;
      ASSERT_EQ(rep.s_hat[k][l], r.res.trace[k].legs[l].s_hat) << "k " << k << " leg " << l;
      ASSERT_EQ(r.run.s_true[k][l], r.res.trace[k].legs[l].s);
    }
  // The metrics of the cached evaluation are the in-loop run's.
  const fsc::ContactEvaluation e = fsc::evaluate_contact({r.run}, defaults(r.cfg));
  EXPECT_EQ(e.detection.accuracy, r.res.detection.accuracy);
  EXPECT_EQ(e.detection.samples, r.res.detection.samples);
  EXPECT_EQ(e.detection.touchdown_delay.mean_s, r.res.detection.touchdown_delay.mean_s);
}

TEST(Tune, FullEstimatorReplayWithOtherParamsMatchesCachedEvaluation) {
  const Recorded& r = recorded();
  fsc::TunedParams p = defaults(r.cfg);
  p.contact.force.mu_fc_N = 25.0;
  p.contact.height.var_zg_m2 = 0.01;
  p.contact.fusion.var_w = 2.0;
  p.contact.phase.var_cbar1 = 0.01;
  p.hysteresis.on_level = 0.55;
  const fsc::ContactReplay rep = fsc::replay_contact(r.run, p);

  fe::EstimatorParams ep = r.cfg.estimator;
  ep.fsm.start_in_stance = true;
  ep.contact = p.contact;
  ep.hysteresis = p.hysteresis;
  footfall::fmu::InProcessEstimator est(
      footfall::model::load_quadruped(footfall::model::embedded_cheetah3_urdf(), r.cfg.legs), ep);
  int differing_from_default = 0;
  for (size_t k = 0; k < r.run.samples(); ++k) {
    const fe::EstimatorOutput& out = est.update(k * r.cfg.dt, r.res.estimator_inputs[k]);
    for (int l = 0; l < fsc::kNumLegs; ++l) {
      ASSERT_EQ(out.legs[l].p_contact, rep.p_contact[k][l]) << "k " << k << " leg " << l;
      ASSERT_EQ(out.legs[l].s_hat, rep.s_hat[k][l]) << "k " << k << " leg " << l;
      differing_from_default += out.legs[l].p_contact != r.res.trace[k].legs[l].p_contact;
    }
  }
  EXPECT_GT(differing_from_default, 1000);  // the parameters did change the output
}

TEST(Tune, LowersTheCostOnASmallCaseDeterministically) {
  const Recorded& r = recorded();
  fsc::TuneOptions o;
  o.max_evals = 60;
  const fsc::TuneResult a = fsc::tune_contact_models({r.run}, defaults(r.cfg), o);
  EXPECT_EQ(a.evaluations, 60);
  EXPECT_LT(a.after.cost, a.before.cost);
  EXPECT_EQ(a.cost_history.size(), 60u);
  EXPECT_EQ(a.cost_history.front(), a.before.cost);  // starts at the given parameters
  // The cost re-evaluated at the result is the reported one.
  EXPECT_EQ(fsc::evaluate_contact({r.run}, a.best, o).cost, a.after.cost);
  const fsc::TuneResult b = fsc::tune_contact_models({r.run}, defaults(r.cfg), o);
  EXPECT_EQ(a.cost_history, b.cost_history);
  EXPECT_EQ(a.after.cost, b.after.cost);
  // Other algorithms and the hysteresis option also never end above the start.
  for (fsc::TuneAlgorithm alg : {fsc::TuneAlgorithm::kBobyqa, fsc::TuneAlgorithm::kNelderMead}) {
    fsc::TuneOptions q = o;
    q.algorithm = alg;
    q.max_evals = 40;
    q.tune_hysteresis = true;
    const fsc::TuneResult c = fsc::tune_contact_models({r.run}, defaults(r.cfg), q);
    EXPECT_LE(c.after.cost, c.before.cost) << fsc::tune_algorithm_name(alg);
  }
}

TEST(Tune, RejectsBadInput) {
  EXPECT_THROW(fsc::tune_contact_models({}, {}), std::invalid_argument);
  fsc::TuneOptions o;
  o.max_evals = 0;
  EXPECT_THROW(fsc::tune_contact_models({recorded().run}, {}, o), std::invalid_argument);
  fsc::SimulationConfig cfg;
  EXPECT_THROW(fsc::make_tune_run(cfg, fsc::SimulationResult{}), std::invalid_argument);
}

TEST(Tune, ParameterFileRoundTrips) {
  fsc::TunedParams p;
  p.contact.phase.mu_c0 = 0.0123456789012345;
  p.contact.phase.var_cbar1 = 0.00321;
  p.contact.height.mu_zg_m = -0.0071;
  p.contact.force.var_fc_N2 = 101.5;
  p.contact.fusion.var_v2 = 0.333;
  p.hysteresis.on_level = 0.45;
  p.hysteresis.off_level = 0.45;
  const auto path = (std::filesystem::temp_directory_path() / "footfall_tune_params.yaml").string();
  fsc::write_tuned_params(p, path, {"test"});
  const fsc::TunedParams q = fsc::read_tuned_params(path);
  EXPECT_EQ(q.contact.phase.mu_c0, p.contact.phase.mu_c0);
  EXPECT_EQ(q.contact.phase.var_cbar1, p.contact.phase.var_cbar1);
  EXPECT_EQ(q.contact.height.mu_zg_m, p.contact.height.mu_zg_m);
  EXPECT_EQ(q.contact.force.var_fc_N2, p.contact.force.var_fc_N2);
  EXPECT_EQ(q.contact.fusion.var_v2, p.contact.fusion.var_v2);
  EXPECT_EQ(q.hysteresis.on_level, 0.45);
  EXPECT_EQ(q.hysteresis.off_level, 0.45);
  // One name per parameter: the tuned file's estimator section, pasted into a scenario file,
  // sets the same values through the scenario reader.
  std::ifstream in(path);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  text = "name: tuned\nduration: 2\nsettle: 1\n" + text;
  const fsc::ScenarioFile sf = fsc::parse_scenario(text, "tuned.yaml");
  EXPECT_EQ(sf.config.estimator.contact.phase.mu_c0, p.contact.phase.mu_c0);
  EXPECT_EQ(sf.config.estimator.contact.fusion.var_v2, p.contact.fusion.var_v2);
  EXPECT_EQ(sf.config.estimator.contact.force.var_fc_N2, p.contact.force.var_fc_N2);
  EXPECT_EQ(sf.config.estimator.hysteresis.off_level, 0.45);
  std::filesystem::remove(path);
}

// Every tuned value is a contact-model row of the estimator's parameter table, searched
// inside the row's valid range (both bounds allowed by the table).
TEST(Tune, SearchSpaceIsInsideTheParameterTable) {
  fsc::TuneOptions o;
  o.tune_means = true;
  const auto space = fsc::tune_parameters(o);
  ASSERT_EQ(space.size(), 15u);
  for (const fsc::TuneParameterInfo& t : space) {
    const footfall::estimator::ParamDef* row = footfall::estimator::find_estimator_parameter(t.name);
    ASSERT_NE(row, nullptr) << t.name;
    EXPECT_TRUE(footfall::estimator::allowed(*row, t.lo)) << t.name;
    EXPECT_TRUE(footfall::estimator::allowed(*row, t.hi)) << t.name;
    EXPECT_LT(t.lo, t.hi) << t.name;
  }
}

// The README's claim that tuning generalizes: with a small budget (60 evaluations on the
// built-in tuning set, runs capped at 2.5 s) the tuned parameters have a lower cost J and no
// lower accuracy than the defaults (the paper's tuned covariances) on the held-out runs, which
// the tuner never saw (the built-in small step and slope of scenarios/suite/).
TEST(Tune, TunedSetBeatsTheDefaultOnHeldOutRuns) {
  fsc::TuneCommandOptions o;
  o.max_duration = 2.5;
  o.tune.max_evals = 60;
  o.closed_loop_check = false;
  o.jobs = 2;
  const fsc::TuneSetsResult r = fsc::tune_sets(o);
  ASSERT_EQ(r.train_runs.size(), 3u);
  ASSERT_EQ(r.hold_runs.size(), 2u);
  EXPECT_LT(r.result.after.cost, r.result.before.cost);
  EXPECT_LT(r.hold_after.cost, r.hold_before.cost)
      << "held-out J " << r.hold_before.cost << " -> " << r.hold_after.cost;
  EXPECT_GE(r.hold_after.detection.accuracy, r.hold_before.detection.accuracy)
      << "held-out accuracy " << r.hold_before.detection.accuracy << " -> "
      << r.hold_after.detection.accuracy;
  std::printf("held-out: J %.5f -> %.5f, accuracy %.3f %% -> %.3f %%\n", r.hold_before.cost,
              r.hold_after.cost, 100 * r.hold_before.detection.accuracy,
              100 * r.hold_after.detection.accuracy);
}
