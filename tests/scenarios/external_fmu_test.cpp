// `estimator: {external_fmu: PATH}`: a third-party contact-estimator FMU in the closed loop
// through the estimator slot (fmu/include/footfall/fmu/slot_estimator.hpp).
//  - the schedule pass-through test FMU (tests/fmu/passthrough): its s_hat column equals the
//    trace's scheduled-contact column at every sample (a fact from outside the FMU), its
//    detection metrics equal the schedule baseline recomputed from the trace's columns, and
//    the outputs it does not have are NaN in the trace;
//  - footfall's own FMI 3 FMU through the slot writes the byte-identical trace of
//    `backend: fmi3` (FmuEstimator), in event mode, where the estimate steers the plant;
//  - the scenario key's refusals name the key and the FMU variable.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "footfall/scenarios/metrics.hpp"
#include "footfall/scenarios/scenario_file.hpp"
#include "footfall/scenarios/simulation.hpp"
#include "footfall/scenarios/suite.hpp"
#include "test_util.hpp"

namespace fsc = footfall::scenarios;

namespace {

const char* const kLegs[] = {"FR", "FL", "RR", "RL"};

using footfall::scenarios::test::Csv;
using footfall::scenarios::test::parse_csv;

fsc::SimulationConfig loop_config(const std::string& name) {
  fsc::SimulationConfig cfg;
  cfg.name = name;
  cfg.duration = 3.0;
  cfg.settle = 0.5;
  cfg.controller.gait.t0_s = 0.1;
  return cfg;
}

fsc::SimulationConfig passthrough_config(int lag, int fmi_version = 3) {
  fsc::SimulationConfig cfg = loop_config("passthrough");
  cfg.estimator_backend = fsc::EstimatorBackend::kExternalFmu;
  cfg.fmu_path = fmi_version == 2 ? FOOTFALL_PASSTHROUGH_FMU2 : FOOTFALL_PASSTHROUGH_FMU3;
  footfall::fmu::SlotParameter p;
  p.name = "lag_samples";
  p.number = lag;
  cfg.fmu_parameters = {p};
  return cfg;
}

std::string scenario_error(const std::string& estimator_yaml, const std::string& extra = "") {
  try {
    fsc::parse_scenario("name: x\nduration: 1\n" + extra + "estimator: " + estimator_yaml + "\n",
                        "x.yaml");
  } catch (const fsc::ScenarioError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

class ExternalFmuVersion : public ::testing::TestWithParam<int> {};

TEST_P(ExternalFmuVersion, PassthroughEstimateIsTheScheduleAndScoresAsTheScheduleBaseline) {
  const fsc::SimulationConfig cfg = passthrough_config(0, GetParam());
  const fsc::SimulationResult r = fsc::run_simulation(cfg);
  ASSERT_TRUE(r.complete) << r.stop_reason;
  ASSERT_FALSE(r.locomotion.fell);
  EXPECT_FALSE(r.estimator_outputs.p_contact);
  EXPECT_FALSE(r.estimator_outputs.mode);
  const Csv csv = parse_csv(fsc::test::trace_text(r, "ext_passthrough"));
  ASSERT_EQ(csv.rows.size(), r.trace.size());
  const int t_col = csv.col("t[s]");
  std::vector<fsc::DetectionMetrics> parts;
  int schedule_edges = 0;
  for (int leg = 0; leg < 4; ++leg) {
    const std::string L = std::string(kLegs[leg]) + "_";
    const int s_col = csv.col(L + "s[0/1]"), phi_col = csv.col(L + "s_phi[0/1]"),
              hat_col = csv.col(L + "s_hat[0/1]");
    std::vector<bool> s, s_phi;
    for (std::size_t k = 0; k < csv.rows.size(); ++k) {
      const std::vector<double>& row = csv.rows[k];
      ASSERT_EQ(row[hat_col], row[phi_col]) << kLegs[leg] << " sample " << k;
      for (const char* na : {"P_contact[-]", "P_phase[-]", "mode[-]", "fz_hat[N]"})
        ASSERT_TRUE(std::isnan(row[csv.col(L + na)])) << na << " sample " << k;
      if (k > 0 && row[phi_col] != csv.rows[k - 1][phi_col]) ++schedule_edges;
      if (row[t_col] >= cfg.settle) {
        s.push_back(row[s_col] != 0.0);
        s_phi.push_back(row[phi_col] != 0.0);
      }
    }
    fsc::DetectionOptions opt = cfg.detection;
    opt.dt = cfg.dt;
    // The schedule baseline: the schedule itself scored as the detection.
    parts.push_back(fsc::detection_metrics(s, s_phi, s_phi, opt));
  }
  EXPECT_GT(schedule_edges, 20);  // 3 s of trot: the schedule switched many times
  const fsc::DetectionMetrics baseline = fsc::combine(parts);
  const fsc::DetectionMetrics& d = r.detection;
  EXPECT_EQ(d.samples, baseline.samples);
  EXPECT_EQ(d.accuracy, baseline.accuracy);
  EXPECT_EQ(d.touchdowns, baseline.touchdowns);
  EXPECT_EQ(d.touchdown_delay.count, baseline.touchdown_delay.count);
  EXPECT_EQ(d.touchdown_delay.mean_s, baseline.touchdown_delay.mean_s);
  EXPECT_EQ(d.liftoff_delay.mean_s, baseline.liftoff_delay.mean_s);
  EXPECT_EQ(d.missed_contacts, baseline.missed_contacts);
  EXPECT_EQ(d.false_detections, baseline.false_detections);
  EXPECT_EQ(d.paper_accuracy, baseline.paper_accuracy);
  EXPECT_GT(d.touchdowns, 10);
  EXPECT_LT(d.accuracy, 1.0);  // the schedule is not the truth: the metrics see a real error
  // The run's JSON summary says which outputs the FMU did not have.
  fsc::RunReport run;
  run.result = r;
  const std::string json = fsc::run_json(run);
  EXPECT_NE(json.find("\"estimator_outputs_not_available\": [\"p_contact\", \"p_phase\", "
                      "\"p_height\", \"p_force\", \"f_hat_W\", \"mode\", \"force_valid\", "
                      "\"estimator_status\"]"),
            std::string::npos)
      << json;
}

INSTANTIATE_TEST_SUITE_P(Fmi, ExternalFmuVersion, ::testing::Values(2, 3),
                         [](const auto& info) { return "fmi" + std::to_string(info.param); });

TEST(ExternalFmu, ParameterSetByNameReachesTheFmu) {
  constexpr int kLag = 7;
  const fsc::SimulationResult r = fsc::run_simulation(passthrough_config(kLag));
  ASSERT_TRUE(r.complete) << r.stop_reason;
  int differs = 0;
  for (std::size_t k = 0; k < r.trace.size(); ++k) {
    const std::size_t from = k >= kLag ? k - kLag : 0;
    for (int leg = 0; leg < 4; ++leg) {
      ASSERT_EQ(r.trace[k].legs[leg].s_hat, r.trace[from].legs[leg].s_phi) << k;
      differs += r.trace[k].legs[leg].s_hat != r.trace[k].legs[leg].s_phi ? 1 : 0;
    }
  }
  EXPECT_GT(differs, 20);  // the lag is visible at the schedule's edges
}

TEST(ExternalFmu, FootfallsFmuThroughTheSlotWritesTheFmi3BackendsTrace) {
  for (const auto mode :
       {footfall::control::ControlMode::kEventBased, footfall::control::ControlMode::kTimed}) {
    fsc::SimulationConfig a = loop_config("fmi3");
    a.duration = 1.2;
    a.controller.mode = mode;
    a.estimator_backend = fsc::EstimatorBackend::kFmi3;
    fsc::SimulationConfig b = a;
    b.name = "slot";
    b.estimator_backend = fsc::EstimatorBackend::kExternalFmu;
    b.fmu_path = fsc::default_fmu_path(3);
    footfall::fmu::SlotParameter stance;  // what the loop sets for its own estimators
    stance.name = "start_in_stance";
    stance.kind = footfall::fmu::SlotParameter::Kind::kBoolean;
    stance.boolean = true;
    b.fmu_parameters = {stance};
    const fsc::SimulationResult ra = fsc::run_simulation(a);
    const fsc::SimulationResult rb = fsc::run_simulation(b);
    ASSERT_FALSE(ra.locomotion.fell);
    int stance_samples = 0;
    for (const fsc::Sample& s : ra.trace) stance_samples += s.legs[0].s_hat ? 1 : 0;
    EXPECT_GT(stance_samples, 100);
    EXPECT_LT(stance_samples, static_cast<int>(ra.trace.size()) - 100);
    EXPECT_EQ(fsc::test::trace_text(ra, "ext_a"), fsc::test::trace_text(rb, "ext_b"));
    fsc::RunReport run;
    run.result = rb;
    EXPECT_NE(fsc::run_json(run).find("\"estimator_outputs_not_available\": []"),
              std::string::npos);
  }
}

TEST(ExternalFmu, ScenarioKeyRefusalsNameTheProblem) {
  const std::string fmu = FOOTFALL_PASSTHROUGH_FMU3;
  const std::string bad_name =
      scenario_error("{external_fmu: " + fmu + ", parameters: {threshold: 30}}");
  EXPECT_NE(bad_name.find("estimator.parameters.threshold"), std::string::npos) << bad_name;
  EXPECT_NE(bad_name.find("the FMU has no parameter 'threshold' (its parameters: lag_samples)"),
            std::string::npos)
      << bad_name;
  const std::string bad_value =
      scenario_error("{external_fmu: " + fmu + ", parameters: {lag_samples: 1.5}}");
  EXPECT_NE(bad_value.find("lag_samples' is Int32: expected an integer"), std::string::npos)
      << bad_value;
  const std::string footfall_key = scenario_error("{external_fmu: " + fmu + ", cutoff_hz: 30}");
  EXPECT_NE(footfall_key.find("estimator.cutoff_hz: not used with external_fmu"), std::string::npos)
      << footfall_key;
  const std::string event =
      scenario_error("{external_fmu: " + fmu + "}", "modes: [timed, event]\n");
  EXPECT_NE(event.find("no output 'mode'"), std::string::npos) << event;
  const std::string missing = scenario_error("{external_fmu: /nonexistent/x.fmu}");
  EXPECT_NE(missing.find("estimator.external_fmu: /nonexistent/x.fmu: cannot access the file"),
            std::string::npos)
      << missing;
  const std::string stray = scenario_error("{parameters: {a: 1}}");
  EXPECT_NE(stray.find("only with estimator.external_fmu"), std::string::npos) << stray;
  // Accepted: the FMU's version comes from its modelDescription, parameters checked.
  const fsc::ScenarioFile ok = fsc::parse_scenario(
      "name: ok\nestimator: {external_fmu: " + fmu + ", parameters: {lag_samples: 2}}\n",
      "ok.yaml");
  EXPECT_EQ(ok.config.estimator_backend, fsc::EstimatorBackend::kExternalFmu);
  ASSERT_EQ(ok.config.fmu_parameters.size(), 1u);
  EXPECT_EQ(ok.config.fmu_parameters[0].number, 2.0);
}
