// `controller: {external_fmu: PATH}`: a third-party controller FMU in the closed loop through
// the controller slot (fmu/include/footfall/fmu/slot_controller.hpp), here the joint PD test
// FMUs (tests/fmu/joint_pd, tau = kp (q_nom - q) - kd qd, Cheetah 3's stand gains):
//  - the embedded Cheetah 3 under the FMU, command zero, 3 s: it does not fall, its trunk stays
//    near its standing height and its four feet carry its weight m g at the end;
//  - the torques in the trace are the PD law applied to the trace's measured q, qd of the same
//    tick (a fact from outside the loop), the FMI 2 and FMI 3 variants write byte-identical
//    traces, and the run's JSON and trace say which controller ran;
//  - a non-finite FMU torque stops the run as a non-finite torque of footfall's controller does;
//  - the scenario key's refusals name the key and the FMU variable.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "footfall/model/robot_description.hpp"
#include "footfall/scenarios/scenario_file.hpp"
#include "footfall/scenarios/simulation.hpp"
#include "footfall/scenarios/suite.hpp"
#include "test_util.hpp"

namespace fsc = footfall::scenarios;
namespace fm = footfall::model;

namespace {

const char* const kLegs[] = {"FR", "FL", "RR", "RL"};
const char* const kRoles[] = {"abad", "hip", "knee"};
constexpr double kKp = 300.0, kKd = 8.0;  // the FMU's start values (joint_pd_model.hpp)
constexpr double kQNom[3] = {0.0, -0.8, 1.6};

using footfall::scenarios::test::Csv;
using footfall::scenarios::test::parse_csv;

fsc::SimulationConfig pd_config(int fmi_version) {
  fsc::SimulationConfig cfg;
  cfg.name = "joint_pd";
  cfg.duration = 3.0;
  cfg.settle = 0.5;
  cfg.controller_backend = fsc::ControllerBackend::kExternalFmu;
  cfg.controller_fmu_path = fmi_version == 2 ? FOOTFALL_JOINT_PD_FMU2 : FOOTFALL_JOINT_PD_FMU3;
  return cfg;
}

footfall::fmu::SlotParameter number(const std::string& name, double v) {
  footfall::fmu::SlotParameter p;
  p.name = name;
  p.number = v;
  return p;
}

std::string scenario_error(const std::string& controller_yaml, const std::string& extra = "") {
  try {
    fsc::parse_scenario("name: x\nduration: 1\n" + extra + "controller: " + controller_yaml + "\n",
                        "x.yaml");
  } catch (const fsc::ScenarioError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

// The stand under the FMU's PD: without a gravity feed-forward the joints sag until the PD
// torque carries the weight (about 3 cm of trunk height at kp = 300 N m/rad); 5 cm bounds it.
// At the end the trunk is at rest, so the feet's normal forces sum to m g; 0.2 % (0.9 N)
// allows the legs' and the trunk's residual accelerations (kd = 8 N m s/rad damps them within
// ~1 s; this build: 445.354 N against m g = 445.327 N).
TEST(ExternalController, JointPdFmuHoldsCheetah3Standing) {
  const fsc::SimulationResult r = fsc::run_simulation(pd_config(3));
  ASSERT_TRUE(r.complete) << r.stop_reason;
  EXPECT_FALSE(r.locomotion.fell);
  EXPECT_EQ(r.locomotion.t_end, 3.0);
  EXPECT_LT(r.locomotion.max_height_dev, 0.05);
  EXPECT_LT(r.locomotion.max_roll_deg, 2.0);
  EXPECT_LT(r.locomotion.max_pitch_deg, 3.0);
  const double mg = fm::load_quadruped(fm::embedded_cheetah3_urdf(), {}).total_mass() * 9.81;
  const fsc::Sample& last = r.trace.back();
  double fz = 0.0;
  for (const fsc::LegSample& l : last.legs) {
    EXPECT_TRUE(l.s);
    EXPECT_GT(l.f_true_W.z(), 0.1 * mg / 4);  // every foot carries part of it
    fz += l.f_true_W.z();
  }
  EXPECT_NEAR(fz, mg, 0.002 * mg);
  EXPECT_EQ(r.controller, fsc::ControllerBackend::kExternalFmu);
  EXPECT_EQ(r.controller_rejected, 0);
}

// The FMU and this test evaluate the same IEEE expression on the same doubles (the trace's
// %.17g round-trips them), so they agree to the last bit unless the compiler contracts one into
// an FMA (it does not on baseline x86-64); 1e-12 N m allows that.
TEST(ExternalController, TraceTorquesAreThePdLawOfTheTracesMeasuredJoints) {
  const fsc::SimulationResult r = fsc::run_simulation(pd_config(2));
  ASSERT_TRUE(r.complete) << r.stop_reason;
  const std::string text = fsc::test::trace_text(r, "pd_law");
  const Csv csv = parse_csv(text);
  ASSERT_EQ(csv.rows.size(), r.trace.size());
  int moving = 0;
  for (int j = 0; j < 12; ++j) {
    const std::string J = std::string(kLegs[j / 3]) + "_" + kRoles[j % 3];
    const int q = csv.col(J + "_q[rad]"), qd = csv.col(J + "_qd[rad/s]"),
              tau = csv.col(J + "_tau[N m]");
    for (std::size_t k = 0; k < csv.rows.size(); ++k) {
      const std::vector<double>& row = csv.rows[k];
      ASSERT_NEAR(row[tau], kKp * (kQNom[j % 3] - row[q]) - kKd * row[qd], 1e-12)
          << J << " sample " << k;
      moving += std::abs(row[qd]) > 0.01 ? 1 : 0;
    }
  }
  EXPECT_GT(moving, 100);  // the law was checked while the joints moved, not only at rest
  // Which controller ran: the trace's trailer, the action columns not available.
  EXPECT_NE(text.find(" outcome=completed controller=external_fmu "), std::string::npos);
  EXPECT_TRUE(std::isnan(csv.rows[10][csv.col("FR_action[-]")]));
  fsc::RunReport run;
  run.result = r;
  const std::string json = fsc::run_json(run);
  EXPECT_NE(json.find("\"controller\": {\"backend\": \"external_fmu\", \"fmu\": \"" +
                      std::string(FOOTFALL_JOINT_PD_FMU2) + "\", \"rejected\": 0}"),
            std::string::npos)
      << json;
}

TEST(ExternalController, Fmi2AndFmi3VariantsWriteTheSameTrace) {
  fsc::SimulationConfig a = pd_config(2), b = pd_config(3);
  a.duration = b.duration = 1.5;
  for (fsc::SimulationConfig* c : {&a, &b})
    c->controller_fmu_parameters = {number("kp", 250.0), number("kd", 6.5),
                                    number("q_nom_knee", 1.5)};
  const fsc::SimulationResult ra = fsc::run_simulation(a), rb = fsc::run_simulation(b);
  ASSERT_TRUE(ra.complete && rb.complete);
  const std::string ta = fsc::test::trace_text(ra, "pd2"), tb = fsc::test::trace_text(rb, "pd3");
  EXPECT_EQ(ta, tb);
  // The parameters reached the FMU: the last sample's torque is the law with them.
  const fsc::ControllerSample& c = ra.controller_trace.back();
  EXPECT_NEAR(c.tau[2], 250.0 * (1.5 - c.q[2]) - 6.5 * c.qd[2], 1e-12);
}

TEST(ExternalController, InProcessRunsSayInProcessAndKeepTheirColumns) {
  fsc::SimulationConfig cfg;
  cfg.duration = 0.05;
  cfg.settle = 0.0;
  const fsc::SimulationResult r = fsc::run_simulation(cfg);
  EXPECT_TRUE(r.controller_trace.empty());
  const std::string text = fsc::test::trace_text(r, "in_process");
  EXPECT_EQ(text.find("controller="), std::string::npos);
  EXPECT_EQ(text.find("_tau[N m]"), std::string::npos);
  fsc::RunReport run;
  run.result = r;
  EXPECT_NE(fsc::run_json(run).find("\"controller\": {\"backend\": \"in_process\""),
            std::string::npos);
}

// kp = q_nom_hip = 1e308: the hip torque overflows to infinity at the first tick. The plant
// refuses it and the run stops there, as for a NaN torque of footfall's controller
// (faults.nan_torque_at_s).
TEST(ExternalController, NonFiniteFmuTorqueStopsTheRunAsTorqueRefused) {
  fsc::SimulationConfig cfg = pd_config(3);
  cfg.duration = 0.5;
  cfg.settle = 0.0;
  cfg.controller_fmu_parameters = {number("kp", 1e308), number("q_nom_hip", 1e308)};
  const fsc::SimulationResult r = fsc::run_simulation(cfg);
  EXPECT_FALSE(r.complete);
  EXPECT_EQ(r.outcome, fsc::RunOutcome::kTorqueRefused);
  EXPECT_EQ(r.stop_time, 0.0);
  EXPECT_NE(r.stop_reason.find("the plant refused the joint torques after the sample at t = 0 s"),
            std::string::npos)
      << r.stop_reason;
  EXPECT_NE(r.stop_reason.find(std::string("(torques from the controller FMU ") +
                               FOOTFALL_JOINT_PD_FMU3 + ")"),
            std::string::npos)
      << r.stop_reason;
}

TEST(ExternalController, ScenarioKeyRefusalsNameTheProblem) {
  const std::string pd = FOOTFALL_JOINT_PD_FMU3;
  // The estimator's pass-through FMU has no tau_joint.
  const std::string no_tau =
      scenario_error(std::string("{external_fmu: ") + FOOTFALL_PASSTHROUGH_FMU3 + "}");
  EXPECT_NE(no_tau.find("controller.external_fmu: "), std::string::npos) << no_tau;
  EXPECT_NE(no_tau.find("the FMU has no output 'tau_joint', which the controller slot requires"),
            std::string::npos)
      << no_tau;
  const std::string bad_name = scenario_error("{external_fmu: " + pd + ", parameters: {kq: 3}}");
  EXPECT_NE(bad_name.find("controller.parameters.kq: the FMU has no parameter 'kq' (its "
                          "parameters: kp, kd, q_nom_abad, q_nom_hip, q_nom_knee)"),
            std::string::npos)
      << bad_name;
  const std::string bad_value =
      scenario_error("{external_fmu: " + pd + ", parameters: {kp: true}}");
  EXPECT_NE(bad_value.find("controller.parameters.kp: expected a number, got 'true'"),
            std::string::npos)
      << bad_value;
  const std::string footfall_key = scenario_error("{external_fmu: " + pd + ", mode: event}");
  EXPECT_NE(footfall_key.find("controller.mode: not used with external_fmu"), std::string::npos)
      << footfall_key;
  const std::string event = scenario_error("{external_fmu: " + pd + "}", "modes: [timed, event]\n");
  EXPECT_NE(event.find("controller.external_fmu: an external controller FMU runs in timed mode"),
            std::string::npos)
      << event;
  const std::string missing = scenario_error("{external_fmu: /nonexistent/c.fmu}");
  EXPECT_NE(missing.find("controller.external_fmu: /nonexistent/c.fmu: cannot access the file"),
            std::string::npos)
      << missing;
  const std::string stray = scenario_error("{parameters: {kp: 1}}");
  EXPECT_NE(stray.find("only with controller.external_fmu"), std::string::npos) << stray;
  // Accepted, the path relative to the scenario file's directory.
  const std::string dir = pd.substr(0, pd.rfind('/'));
  const fsc::ScenarioFile ok = fsc::parse_scenario(
      "name: ok\ncontroller: {external_fmu: joint_pd_fmi3.fmu, parameters: {kd: 5}}\n", "ok.yaml",
      dir);
  EXPECT_EQ(ok.config.controller_backend, fsc::ControllerBackend::kExternalFmu);
  EXPECT_EQ(ok.config.controller_fmu_path, pd);
  ASSERT_EQ(ok.config.controller_fmu_parameters.size(), 1u);
  EXPECT_EQ(ok.config.controller_fmu_parameters[0].number, 5.0);
}

// controller.ports: the slot's ports mapped to the FMU's names, checked at load time against
// the FMU (a bad entry is refused under controller.ports, naming it).
TEST(ExternalController, PortMapIsReadAndCheckedAtLoadTime) {
  const std::string pd = FOOTFALL_JOINT_PD_FMU3;
  const fsc::ScenarioFile ok = fsc::parse_scenario(
      "name: ok\ncontroller: {external_fmu: " + pd + ", ports: {q_joint: qd_joint, qd_joint: q_joint}}\n",
      "ok.yaml");
  const footfall::fmu::SlotPortMap want = {{"q_joint", "qd_joint"}, {"qd_joint", "q_joint"}};
  EXPECT_EQ(ok.config.controller_fmu_ports, want);
  const std::string bad = scenario_error("{external_fmu: " + pd + ", ports: {torques: tau_joint}}");
  EXPECT_NE(bad.find("controller.ports: " + pd + ": port map: 'torques' is not a port of the controller slot"),
            std::string::npos)
      << bad;
  const std::string missing = scenario_error("{external_fmu: " + pd + ", ports: {tau_joint: tau}}");
  EXPECT_NE(missing.find("controller.external_fmu: " + pd +
                         ": the FMU has no output 'tau' (the slot's tau_joint)"),
            std::string::npos)
      << missing;
  const std::string not_text = scenario_error("{external_fmu: " + pd + ", ports: {q_joint: [a]}}");
  EXPECT_NE(not_text.find("controller.ports.q_joint: expected an FMU variable name"), std::string::npos)
      << not_text;
}

// Resuming (suite / sweep --resume) trusts a run whose key matches: the key must cover the
// controller FMU's bytes, so a rebuilt FMU at the same path runs again.
TEST(ExternalController, ResumeKeyCoversTheControllerFmusBytes) {
  const std::filesystem::path dir = footfall::scenarios::test::fresh_dir("ext_ctrl_resume");
  const std::filesystem::path fmu = dir / "pd.fmu";
  std::filesystem::copy_file(FOOTFALL_JOINT_PD_FMU3, fmu);
  std::ofstream(dir / "s.yaml") << "name: s\nduration: 2\nsettle: 1\ncontroller: {external_fmu: pd.fmu}\n";
  const auto key = [&] {
    return fsc::run_resume_key(fsc::load_scenario_file((dir / "s.yaml").string()),
                               footfall::control::ControlMode::kTimed);
  };
  const std::string before = key();
  ASSERT_FALSE(before.empty());
  EXPECT_EQ(key(), before);
  std::ofstream(fmu, std::ios::app) << "x";  // another build of the FMU at the same path
  EXPECT_NE(key(), before);
}

// Finite FMU torques beyond the URDF's effort limits are clipped to them, as footfall's
// controller clips its own, and counted (locomotion.max_clipped_joints).
TEST(ExternalController, FmuTorquesAreClippedToTheEffortLimits) {
  fsc::SimulationConfig cfg = pd_config(3);
  cfg.duration = 0.02;
  cfg.settle = 0.0;
  // 1e4 N m/rad x 1 rad on every hip: 1e4 N m against Cheetah 3's 208.5 N m hip limit.
  cfg.controller_fmu_parameters = {number("kp", 1e4), number("q_nom_hip", -1.8)};
  const fsc::SimulationResult r = fsc::run_simulation(cfg);
  EXPECT_TRUE(r.complete) << r.stop_reason;
  EXPECT_GE(r.locomotion.max_clipped_joints, 4);
}
