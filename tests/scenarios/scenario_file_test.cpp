// Scenario files: schema errors name file, line, column and key; a file maps onto the expected
// SimulationConfig; the shipped suite loads; a bad file means nothing runs and nothing is
// written.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <span>
#include <sstream>
#include <string>

#include "footfall/control/parameters.hpp"
#include "footfall/estimator/parameters.hpp"
#include "footfall/scenarios/json.hpp"
#include "footfall/scenarios/scenario_file.hpp"
#include "footfall/scenarios/simulation.hpp"
#include "footfall/scenarios/suite.hpp"
#include "../support/param_values.hpp"

namespace footfall::scenarios {
namespace {

namespace fc = footfall::control;
namespace fe = footfall::estimator;
namespace fm = footfall::model;

const std::string kData = std::string(FOOTFALL_SOURCE_DIR) + "/tests/scenarios/data/";

// The message of the ScenarioError that parsing `text` throws ("" if none).
std::string error_of(const std::string& text) {
  try {
    (void)parse_scenario(text, "t.yaml");
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

ScenarioError load_error(const std::string& file) {
  try {
    (void)load_scenario_file(kData + file);
  } catch (const ScenarioError& e) {
    return e;
  }
  ADD_FAILURE() << file << " loaded without error";
  return ScenarioError("", 0, 0, "", "");
}

TEST(ScenarioFile, UnknownKeyNamesFileLineAndKey) {
  const ScenarioError e = load_error("bad_unknown_key.yaml");
  EXPECT_EQ(e.line(), 6);
  EXPECT_EQ(e.column(), 3);
  EXPECT_EQ(e.key(), "estimator.cutof_hz");
  const std::string msg = e.what();
  EXPECT_NE(msg.find("bad_unknown_key.yaml:6:3: estimator.cutof_hz: unknown key"),
            std::string::npos) << msg;
  EXPECT_NE(msg.find("did you mean 'cutoff_hz'?"), std::string::npos) << msg;
}

TEST(ScenarioFile, WrongTypeNamesFileLineAndKey) {
  const ScenarioError e = load_error("bad_wrong_type.yaml");
  const std::string msg = e.what();
  EXPECT_NE(msg.find("bad_wrong_type.yaml:6:11: gait.period: expected a number, got 'slow'"),
            std::string::npos) << msg;
}

TEST(ScenarioFile, OutOfRangeNamesFileLineAndKey) {
  const ScenarioError e = load_error("bad_out_of_range.yaml");
  const std::string msg = e.what();
  EXPECT_NE(msg.find("bad_out_of_range.yaml:6:14: estimator.cutoff_hz: must be < 0.5 / sample_period = 500 Hz (Nyquist), "
                     "got 900"),
            std::string::npos) << msg;
}

TEST(ScenarioFile, MoreSchemaErrors) {
  struct Case {
    std::string text, expected;
  };
  const Case cases[] = {
      {"name: a\nname: b\n", "t.yaml:2:1: name: duplicate key (first given on line 1)"},
      {"duration: [1, 2]\n", "t.yaml:1:11: duration: expected a number, got a sequence"},
      {"duration: -1\n", "t.yaml:1:11: duration: must be in (0, 600] s, got -1"},
      {"duration: 2\nsettle: 3\n", "t.yaml:2:9: settle: must be in [0, 2) s, got 3"},
      {"seed: 1.5\n", "t.yaml:1:7: seed: expected an integer, got '1.5'"},
      // YAML 1.1's hex and octal forms are refused (yaml-cpp reads them), and 010 is ten below.
      {"seed: 0x10\n", "t.yaml:1:7: seed: expected an integer, got '0x10' (decimal digits)"},
      {"seed: --5\n", "t.yaml:1:7: seed: expected an integer, got '--5' (decimal digits)"},
      {"modes: [timed, walk]\n", "t.yaml:1:16: modes[1]: must be timed or event, got 'walk'"},
      {"modes: [timed, timed]\n", "modes[1]: mode given twice"},
      {"modes: [timed]\ncontroller: {mode: event}\n", "modes: give either controller.mode or modes"},
      {"terrain: {kind: lava}\n", "terrain.kind: must be one of flat, step, boxes, slope, rough, composite, got 'lava'"},
      {"terrain: {kind: step, hieght_after: 0.1}\n", "terrain.hieght_after: unknown key (did you mean 'height_after'?)"},
      {"terrain:\n  kind: boxes\n  blocks:\n    - {x_min: 1, x_max: 0.5, y_min: 0, y_max: 1, top: 0.1}\n",
       "t.yaml:4:18: terrain.blocks[0].x_max: must be > x_min"},
      {"terrain: {kind: rough, num_waves: 12}\n", "terrain.num_waves: must be a multiple of 8, got 12"},
      {"terrain: {kind: composite, parts: [{kind: flat}, {kind: slope, angle_deg: 70}]}\n",
       "terrain.parts[1].angle_deg: must be in (-60, 60) deg, got 70"},
      {"gait: {offsets: [0, 0.5, 0.5]}\n", "gait.offsets: expected a sequence of 4 numbers"},
      {"estimator: {observer: kalman}\n", "estimator.observer: must be one of continuous, discrete, integral, got 'kalman'"},
      {"estimator: {observer: integral, cutoff_hz: 200}\n", "estimator.cutoff_hz: must be < 1 / (2 pi sample_period) = 159.1549431 Hz (integral observer), got 200"},
      {"estimator: {hysteresis: {on_level: 0.3, off_level: 0.4}}\n", "estimator.hysteresis.off_level: must be <= hysteresis.on_level = 0.3, got 0.4"},
      {"estimator: {hysteresis: {enabled: maybe}}\n", "estimator.hysteresis.enabled: expected true or false, got 'maybe'"},
      {"sensors: {noise: {velocity: -0.1}}\n", "sensors.noise.velocity: must be in [0, 10] m/s, got -0.1"},
      {"controller: {swing: {kp: [1, 2]}}\n", "controller.swing.kp: expected a number or a sequence of 3 numbers, got a sequence of 2"},
      {"robot: {urdf: nowhere.urdf}\n", "robot.urdf: no such file"},
      {"expect: {acuracy_min: 0.9}\n", "expect.acuracy_min: unknown expected metric (did you mean 'accuracy_min'?)"},
      {"expect: {accuracy_min: 1.5}\n", "expect.accuracy_min: must be in [0, 1], got 1.5"},
      {"expect: {falls: 2}\n", "expect.falls: must be 0 or 1, got 2"},
      {"modes: [timed]\nexpect: {event: {falls: 0}}\n", "expect.event: the scenario does not run in event mode"},
      {"duration: 1\nbogus: 3\n", "t.yaml:2:1: bogus: unknown key"},
      {"duration: 1\n  settle: [\n", "t.yaml:"},  // YAML syntax error, with its position
      {"- 1\n- 2\n", "a scenario file must be a map of sections"},
  };
  for (const Case& c : cases) {
    const std::string msg = error_of(c.text);
    EXPECT_NE(msg.find(c.expected), std::string::npos)
        << "input:\n" << c.text << "message: " << msg << "\nexpected to contain: " << c.expected;
  }
  // The known keys are listed once each, although the top level reads `name` and `robot` in
  // two passes.
  const std::string unknown = error_of("duration: 1\nbogus: 3\n");
  for (const char* key : {" name,", " robot,", " duration,"}) {
    const std::size_t first = unknown.find(key);
    EXPECT_NE(first, std::string::npos) << key << ": " << unknown;
    EXPECT_EQ(unknown.find(key, first + 1), std::string::npos) << key << " twice: " << unknown;
  }
  // The parameter structs' own validate() messages are passed on with the file name.
  const std::string msg = error_of("controller: {balance: {fz_min: 100, fz_max: 50}}\n");
  EXPECT_EQ(msg.rfind("t.yaml: ", 0), 0u) << msg;
  EXPECT_NE(msg.find("fz_max"), std::string::npos) << msg;
}

// sensors.gear_ratio, the plant table's vector row: three ratios (abad, hip, knee) for every
// leg, or one for all; each element checked by name.
// A value a --set override put there is refused naming the override, not a file position
// (the override's own text starts at 1:1, which pointed at the file's first line).
TEST(ScenarioFile, AnOverridesRefusalNamesTheOverride) {
  try {
    (void)parse_scenario("name: s1\nduration: 2\n", "t.yaml", ".", {{"duration", "-1"}});
    ADD_FAILURE();
  } catch (const ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()), "t.yaml: duration: must be in (0, 600] s, got -1 (set by --set duration=-1)");
  }
  try {
    (void)parse_scenario("name: s1\n", "t.yaml", ".", {{"estimator", "{cutoff_hz: 900}"}});
    ADD_FAILURE();
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("estimator.cutoff_hz: must be < 0.5 / sample_period = 500 Hz"),
              std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("(set by --set estimator={cutoff_hz: 900})"), std::string::npos)
        << e.what();
  }
  // The file's own errors keep their positions.
  try {
    (void)parse_scenario("name: s1\nduration: -2\n", "t.yaml", ".", {{"seed", "3"}});
    ADD_FAILURE();
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("t.yaml:2:11: duration"), std::string::npos) << e.what();
  }
}

TEST(ScenarioFile, IntegersAreDecimalEvenWithALeadingZero) {
  // yaml-cpp alone reads 010 as octal 8; a scenario's integers are decimal.
  EXPECT_EQ(parse_scenario("seed: 010\n", "t.yaml").config.plant.sensors.seed, 10u);
  EXPECT_EQ(parse_scenario("sensors: {encoder_counts: 0100}\n", "t.yaml")
                .config.plant.sensors.encoder_counts_per_motor_rev,
            100);
}

TEST(ScenarioFile, GearRatioSetsEveryLegsJointRoles) {
  const fm::SensorParams& s =
      parse_scenario("sensors: {gear_ratio: [6, 9.1, 10.5]}\n", "g.yaml").config.plant.sensors;
  for (std::size_t j = 0; j < s.gear_ratio.size(); ++j)
    EXPECT_EQ(s.gear_ratio[j], (std::array<double, 3>{6, 9.1, 10.5})[j % 3]) << j;
  EXPECT_NE(error_of("sensors: {gear_ratio: [0, 9.1, 10.5]}\n").find("sensors.gear_ratio[0]: must be in (0, 1000], got 0"),
            std::string::npos);
  EXPECT_NE(error_of("sensors: {gear_ratio: [6, 9.1]}\n").find("sensors.gear_ratio: expected a number or a sequence of 3"),
            std::string::npos);
}

// contact.foot_radius is refused with the reason: the plant's contact always used the robot's
// foot spheres, so the key only moved the initial pose (into the ground for a 3 cm sphere).
TEST(ScenarioFile, FootRadiusIsTheRobotsNotAContactKey) {
  const std::string m = error_of("contact: {foot_radius: 0.03}\n");
  EXPECT_NE(m.find("contact.foot_radius"), std::string::npos) << m;
  EXPECT_NE(m.find("robot.default_foot_radius"), std::string::npos) << m;
}

TEST(ScenarioFile, ParsesIntoTheExpectedConfig) {
  const std::string text = R"(
name: parse_me
description: a short test scenario
duration: 2.5
settle: 0.5
dt: 0.002
seed: 42
initial_clearance: 0.002
robot: {urdf: embedded, joint_friction: false}
contact: {stiffness: 2.0e5, friction_coefficient: 0.7}
terrain:
  kind: composite
  parts:
    - {kind: rough, amplitude: 0.005, correlation_length: 0.3}
    - {kind: step, x_edge: 0.4, height_after: 0.03, smoothing_width: 0.04}
gait: {type: trot, period: 0.9, duty: 0.6, offsets: [0, 0.5, 0.5, 0], t0: 0.25}
command: {v_forward: 0.1, v_lateral: -0.05, yaw_rate: 0.2, body_height: 0.45}
modes: [event, timed]
controller:
  swing: {apex_height: 0.1, kp: [2000, 2100, 2200], kd: 50}
  event: {extend_speed: 0.5}
  balance: {mu: 0.5}
estimator:
  observer: continuous
  cutoff_hz: 20
  phase: {mu_c0: 0.1, var_c0: 0.04, mu_cbar1: 0.9, var_cbar1: 0.03}
  height: {mean: 0.01, variance: 0.05}
  force: {mean: 35, variance: 30}
  fusion: {var_w: 0.9, var_v1: 0.8, var_v2: 0.7}
  hysteresis: {enabled: false, on_level: 0.45}
  t_delay: 0.02
  search_timeout: 0.2
sensors:
  encoder_counts: 2048
  velocity_cutoff_hz: 100
  noise: {torque: 0.1, velocity: 0.01, gyro_bias: 0}
mismatch: {mass_scale: 1.05, com_offset: [0.01, 0, 0]}
integrator: {rtol: 1.0e-4, atol_q: 1.0e-6, atol_u: 1.0e-3}
detection: {match_window: 0.03}
expect:
  falls: 0
  accuracy_min: 0.9
  event:
    touchdown_delay_mean_max_ms: 10
)";
  const ScenarioFile sf = parse_scenario(text, "parse_me.yaml");
  const SimulationConfig& c = sf.config;
  EXPECT_EQ(sf.name, "parse_me");
  EXPECT_EQ(sf.description, "a short test scenario");
  ASSERT_EQ(sf.modes.size(), 2u);
  EXPECT_EQ(sf.modes[0], fc::ControlMode::kEventBased);
  EXPECT_EQ(sf.modes[1], fc::ControlMode::kTimed);
  EXPECT_EQ(c.duration, 2.5);
  EXPECT_EQ(c.settle, 0.5);
  EXPECT_EQ(c.dt, 0.002);
  EXPECT_EQ(c.plant.sensors.dt, 0.002);
  EXPECT_EQ(c.estimator.observer.dt, 0.002);
  EXPECT_EQ(c.plant.sensors.seed, 42u);
  EXPECT_EQ(c.initial_clearance, 0.002);
  EXPECT_TRUE(c.urdf.empty());
  EXPECT_FALSE(c.plant.joint_friction);
  EXPECT_EQ(c.plant.contact.stiffness, 2.0e5);
  EXPECT_EQ(c.plant.contact.friction_coefficient, 0.7);
  const auto& comp = std::get<fm::CompositeParams>(c.terrain.params);
  ASSERT_EQ(comp.parts.size(), 2u);
  const auto& rough = std::get<fm::RoughParams>(comp.parts[0].params);
  EXPECT_EQ(rough.amplitude, 0.005);
  EXPECT_EQ(rough.seed, 42u);  // defaults to the scenario seed (+ part index)
  const auto& step = std::get<fm::StepParams>(comp.parts[1].params);
  EXPECT_EQ(step.x_edge, 0.4);
  EXPECT_EQ(step.height_after, 0.03);
  EXPECT_EQ(step.smoothing_width, 0.04);
  EXPECT_EQ(c.controller.gait.period_s, 0.9);
  EXPECT_EQ(c.controller.gait.duty, 0.6);
  EXPECT_EQ(c.controller.gait.t0_s, 0.25);
  EXPECT_EQ(c.command.v_forward, 0.1);
  EXPECT_EQ(c.command.v_lateral, -0.05);
  EXPECT_EQ(c.command.yaw_rate, 0.2);
  EXPECT_EQ(c.command.body_height, 0.45);
  EXPECT_EQ(c.controller.swing.apex_height, 0.1);
  EXPECT_EQ(c.controller.swing.gains.kp, Eigen::Vector3d(2000, 2100, 2200));
  EXPECT_EQ(c.controller.swing.gains.kd, Eigen::Vector3d(50, 50, 50));
  EXPECT_EQ(c.controller.event.extend_speed, 0.5);
  EXPECT_EQ(c.controller.balance.mu, 0.5);
  EXPECT_EQ(c.estimator.observer.kind, fe::ObserverKind::kContinuous);
  EXPECT_EQ(c.estimator.observer.cutoff_hz, 20);
  EXPECT_EQ(c.estimator.contact.phase.mu_c0, 0.1);
  EXPECT_EQ(c.estimator.contact.phase.var_c0, 0.04);
  EXPECT_EQ(c.estimator.contact.phase.mu_c1, 1.0);  // default kept
  EXPECT_EQ(c.estimator.contact.phase.mu_cbar1, 0.9);
  EXPECT_EQ(c.estimator.contact.phase.var_cbar1, 0.03);
  EXPECT_EQ(c.estimator.contact.height.mu_zg_m, 0.01);
  EXPECT_EQ(c.estimator.contact.height.var_zg_m2, 0.05);
  EXPECT_EQ(c.estimator.contact.force.mu_fc_N, 35);
  EXPECT_EQ(c.estimator.contact.force.var_fc_N2, 30);
  EXPECT_EQ(c.estimator.contact.fusion.var_w, 0.9);
  EXPECT_EQ(c.estimator.contact.fusion.var_v1, 0.8);
  EXPECT_EQ(c.estimator.contact.fusion.var_v2, 0.7);
  EXPECT_EQ(c.estimator.hysteresis.on_level, 0.45);
  EXPECT_EQ(c.estimator.hysteresis.off_level, 0.45);  // hysteresis off: one threshold
  EXPECT_EQ(c.estimator.fsm.t_delay_s, 0.02);
  EXPECT_EQ(c.estimator.fsm.search_timeout_s, 0.2);
  EXPECT_EQ(c.plant.sensors.encoder_counts_per_motor_rev, 2048);
  EXPECT_EQ(c.plant.sensors.velocity_cutoff_hz, 100);
  EXPECT_EQ(c.plant.sensors.tau_noise_std, 0.1);
  EXPECT_EQ(c.plant.sensors.velocity_noise_std, 0.01);
  EXPECT_EQ(c.plant.sensors.gyro_bias_std, 0.0);
  EXPECT_EQ(c.plant.sensors.gyro_noise_std, fm::SensorParams{}.gyro_noise_std);  // default kept
  EXPECT_EQ(c.mismatch.mass_scale, 1.05);
  EXPECT_EQ(c.mismatch.com_offset_B, Eigen::Vector3d(0.01, 0, 0));
  EXPECT_EQ(c.plant.integrator.rtol, 1.0e-4);
  EXPECT_EQ(c.plant.integrator.atol_q, 1.0e-6);
  EXPECT_EQ(c.plant.integrator.atol_u, 1.0e-3);
  EXPECT_EQ(c.detection.match_window_s, 0.03);
  EXPECT_EQ(c.detection.dt, 0.002);

  const SimulationConfig timed = sf.config_for(fc::ControlMode::kTimed);
  EXPECT_EQ(timed.controller.mode, fc::ControlMode::kTimed);
  EXPECT_EQ(timed.name, "parse_me/timed");
  ASSERT_EQ(sf.expectations_for(fc::ControlMode::kTimed).bounds.size(), 2u);
  const Expectations ev = sf.expectations_for(fc::ControlMode::kEventBased);
  ASSERT_EQ(ev.bounds.size(), 3u);
  EXPECT_EQ(ev.bounds[0].metric, "falls");
  EXPECT_FALSE(ev.bounds[0].is_min);
  EXPECT_EQ(ev.bounds[1].metric, "accuracy");
  EXPECT_TRUE(ev.bounds[1].is_min);
  EXPECT_EQ(ev.bounds[1].limit, 0.9);
  EXPECT_EQ(ev.bounds[2].metric, "touchdown_delay_mean");
  EXPECT_FALSE(ev.bounds[2].is_min);
  EXPECT_EQ(ev.bounds[2].line, 44);  // line of the key in `text`
}

TEST(ScenarioFile, DefaultsAreTheConfigDefaults) {
  const ScenarioFile sf = parse_scenario("duration: 3\n", "dir/my_case.yaml");
  const SimulationConfig d;
  EXPECT_EQ(sf.name, "my_case");  // the file's stem
  ASSERT_EQ(sf.modes.size(), 1u);
  EXPECT_EQ(sf.modes[0], fc::ControlMode::kTimed);
  EXPECT_EQ(sf.config.dt, d.dt);
  EXPECT_EQ(sf.config.settle, d.settle);
  EXPECT_EQ(sf.config.plant.sensors.seed, d.plant.sensors.seed);
  EXPECT_EQ(sf.config.estimator.observer.cutoff_hz, d.estimator.observer.cutoff_hz);
  EXPECT_EQ(sf.config.controller.gait.period_s, d.controller.gait.period_s);
  EXPECT_TRUE(std::holds_alternative<fm::FlatParams>(sf.config.terrain.params));
  EXPECT_TRUE(sf.expect_common.bounds.empty());
}

TEST(ScenarioFile, ChecksCompareMetricsWithBounds) {
  Expectations e;
  e.bounds = {{"accuracy", true, 0.9, 1}, {"touchdown_delay_mean", false, 5.0, 2},
              {"falls", false, 0, 3}};
  SimulationResult r;
  r.detection.accuracy = 0.95;
  r.detection.touchdown_delay.count = 3;
  r.detection.touchdown_delay.mean_s = 0.006;
  const auto checks = check_expectations(e, r);
  ASSERT_EQ(checks.size(), 3u);
  EXPECT_TRUE(checks[0].passed);
  EXPECT_FALSE(checks[1].passed);
  EXPECT_DOUBLE_EQ(checks[1].value, 6.0);
  EXPECT_TRUE(checks[2].passed);
  EXPECT_NE(describe_check(checks[1]).find("> max 5 ms"), std::string::npos)
      << describe_check(checks[1]);
  r.detection.touchdown_delay.count = 0;  // no touchdown matched: undefined, a failure
  EXPECT_FALSE(check_expectations(e, r)[1].passed);
}

TEST(ScenarioFile, ShippedSuiteLoads) {
  const auto files = list_scenario_files(std::string(FOOTFALL_SOURCE_DIR) + "/scenarios/suite");
  EXPECT_GE(files.size(), 9u);
  std::vector<std::string> errors;
  const auto scenarios = load_scenario_files(files, errors);
  for (const auto& e : errors) ADD_FAILURE() << e;
  EXPECT_EQ(scenarios.size(), files.size());
  for (const auto& s : scenarios) {
    EXPECT_FALSE(s.description.empty()) << s.path;
    EXPECT_FALSE(s.expect_common.bounds.empty() && s.expect_timed.bounds.empty()) << s.path;
    EXPECT_LE(s.config.duration, 6.0) << s.path;
  }
}

TEST(ScenarioFile, BadFileMeansNothingRunsAndNothingIsWritten) {
  const auto out = std::filesystem::temp_directory_path() /
                   ("footfall_scn_bad_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
  std::filesystem::remove_all(out);
  SuiteOptions opt;
  opt.out_dir = out.string();
  std::ostringstream table, err;
  opt.out = &table;
  opt.err = &err;
  const SuiteReport rep =
      run_scenarios({kData + "tiny_pass.yaml", kData + "bad_out_of_range.yaml",
                     kData + "bad_unknown_key.yaml"},
                    opt);
  EXPECT_EQ(rep.exit_code, kExitBadInput);
  EXPECT_TRUE(rep.runs.empty());
  ASSERT_EQ(rep.file_errors.size(), 2u);  // every bad file is reported
  EXPECT_NE(err.str().find("bad_out_of_range.yaml:6:14: estimator.cutoff_hz"), std::string::npos)
      << err.str();
  EXPECT_NE(err.str().find("nothing was run"), std::string::npos);
  EXPECT_TRUE(table.str().empty());
  EXPECT_FALSE(std::filesystem::exists(out));
}

// ---------------------------------------------------------------------------------------------
// Hostile files (found by fuzzing tests/fuzz/scenario_file_fuzz.cpp; the inputs are
// kept in tests/fuzz/corpus/scenario_file/). Each is a ScenarioError naming the file, quickly.

TEST(ScenarioFile, AliasedCompositesAreBounded) {
  // Aliases repeat a composite 8 times per level: 8^8 terrain reads before the limit.
  std::string t = "&l0 {kind: flat}";
  for (int level = 1; level <= 8; ++level) {
    std::string parts = t;
    for (int i = 1; i < 8; ++i) parts += ", *l" + std::to_string(level - 1);
    t = "&l" + std::to_string(level) + " {kind: composite, parts: [" + parts + "]}";
  }
  const std::string msg = error_of("terrain: " + t + "\n");
  EXPECT_NE(msg.find("t.yaml:1:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("more than 64 terrains in the file"), std::string::npos) << msg;
  // 64 parts are fine.
  std::string ok = "terrain: {kind: composite, parts: [&f {kind: flat}";
  for (int i = 1; i < 63; ++i) ok += ", *f";
  ok += "]}\n";
  EXPECT_EQ(error_of(ok), "");
}

TEST(ScenarioFile, ManyBlocksAndLongKeysAreRefused) {
  std::string blocks = "terrain: {kind: boxes, blocks: [&b {x_min: 0, x_max: 1, y_min: 0, "
                       "y_max: 1, top: 0.1}";
  for (std::size_t i = 1; i <= kMaxScenarioBlocks; ++i) blocks += ", *b";
  blocks += "]}\n";
  std::string msg = error_of(blocks);
  EXPECT_NE(msg.find("t.yaml:1:32: terrain.blocks: 1025 blocks, more than 1024"),
            std::string::npos) << msg;

  msg = error_of(std::string(200, 'k') + ": 1\n");
  EXPECT_NE(msg.find("t.yaml:1:1: key 'kkkk"), std::string::npos) << msg;
  EXPECT_NE(msg.find("(200 characters) is longer than 128 characters"), std::string::npos) << msg;

  // Long scalars are cut in messages.
  msg = error_of("duration: " + std::string(5000, 'x') + "\n");
  EXPECT_NE(msg.find("expected a number, got 'xxx"), std::string::npos) << msg;
  EXPECT_NE(msg.find("...' (5000 characters)"), std::string::npos) << msg;
  EXPECT_LT(msg.size(), 200u) << msg;
}

TEST(ScenarioFile, HugeMapsAreLinear) {
  // 60000 distinct keys: the duplicate-key check used to compare every pair (1.8e9 string
  // compares); now the file fails at once on its first unknown key.
  std::string text;
  for (int i = 0; i < 60000; ++i) {
    text += 'k';
    text += std::to_string(i);
    text += ": 0\n";
  }
  const auto t0 = std::chrono::steady_clock::now();
  const std::string msg = error_of(text);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_NE(msg.find("t.yaml:1:1: k0: unknown key"), std::string::npos) << msg.substr(0, 200);
  EXPECT_LT(s, 5.0);
  // A duplicate among them is still found, with the first line.
  const std::string dup = error_of(text + "k17: 1\n");
  EXPECT_NE(dup.find("t.yaml:60001:1: k17: duplicate key (first given on line 18)"),
            std::string::npos) << dup.substr(0, 200);
}

TEST(ScenarioFile, SizeLimit) {
  std::string msg = error_of(std::string(kMaxScenarioBytes + 1, '#'));
  EXPECT_NE(msg.find("t.yaml: larger than the limit of 1048576 bytes"), std::string::npos) << msg;
  // A file that never ends (it used to be read until memory ran out) is now refused before it
  // is opened: only regular files are read (issue "Reliability" item 5; the read itself is
  // still bounded to the limit + 1 byte).
  try {
    (void)load_scenario_file("/dev/zero");
    ADD_FAILURE() << "/dev/zero loaded";
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("/dev/zero: not a regular file"), std::string::npos)
        << e.what();
  }
}
}  // namespace
}  // namespace footfall::scenarios

namespace footfall::scenarios {
namespace {

// Found by fuzz_scenario_file: a path the system refuses (ENAMETOOLONG) threw
// std::filesystem::filesystem_error instead of an error naming the key and line.
TEST(ScenarioFile, OverlongRobotPathIsAnInputError) {
  const std::string msg = error_of("robot:\n  urdf: " + std::string(5000, 'a') + ".urdf\n");
  EXPECT_NE(msg.find("t.yaml:2:"), std::string::npos) << msg.substr(0, 200);
  EXPECT_NE(msg.find("robot.urdf"), std::string::npos) << msg.substr(0, 200);
  EXPECT_NE(msg.find("cannot access"), std::string::npos) << msg.substr(0, 200);
}

}  // namespace
}  // namespace footfall::scenarios

namespace footfall::scenarios {
namespace {

TEST(ScenarioFile, DriveAndFrictionCompensationKeys) {
  // Defaults: the faithful plant (exact rotors, actuator on), armature in the estimator, no
  // friction compensation.
  const SimulationConfig d = parse_scenario("duration: 3\n", "d.yaml").config;
  EXPECT_EQ(d.plant.rotors, model::RotorModel::kExact);
  EXPECT_TRUE(d.plant.actuator);
  EXPECT_EQ(d.plant.joint_limit_scale, 1.0);
  EXPECT_EQ(parse_scenario("robot: {joint_limit_scale: 0}\n", "l.yaml").config.plant.joint_limit_scale,
            0.0);
  EXPECT_THROW(parse_scenario("robot: {joint_limit_scale: -1}\n", "l.yaml"), ScenarioError);
  EXPECT_EQ(d.estimator_rotors, model::RotorModel::kArmature);
  EXPECT_FALSE(d.estimator.friction_compensation.enabled);
  const SimulationConfig c =
      parse_scenario("robot: {rotors: lumped, actuator: false}\n"
                     "estimator:\n  rotors: lumped\n"
                     "  friction_compensation: {enabled: true, damping: 0.2, dry: 0.5, "
                     "velocity: 0.1, scale: 0.8}\n",
                     "c.yaml")
          .config;
  EXPECT_EQ(c.plant.rotors, model::RotorModel::kLumped);
  EXPECT_FALSE(c.plant.actuator);
  EXPECT_EQ(c.estimator_rotors, model::RotorModel::kLumped);
  const auto& fc = c.estimator.friction_compensation;
  EXPECT_TRUE(fc.enabled);
  EXPECT_EQ(fc.damping, 0.2);
  EXPECT_EQ(fc.dry, 0.5);
  EXPECT_EQ(fc.velocity, 0.1);
  EXPECT_EQ(fc.scale, 0.8);
  // Bad values name the key.
  std::string msg;
  try {
    (void)parse_scenario("robot: {rotors: armature}\n", "t.yaml");
  } catch (const ScenarioError& e) {
    msg = e.what();
  }
  EXPECT_NE(msg.find("robot.rotors"), std::string::npos) << msg;
  EXPECT_NE(msg.find("must be one of exact, lumped"), std::string::npos) << msg;
  msg.clear();
  try {
    (void)parse_scenario("estimator: {friction_compensation: {scale: 20}}\n", "t.yaml");
  } catch (const ScenarioError& e) {
    msg = e.what();
  }
  EXPECT_NE(msg.find("estimator.friction_compensation.scale"), std::string::npos) << msg;
}

}  // namespace

// The integrator's right-hand side and Newton-matrix reuse keys (model::IntegratorConfig).
TEST(ScenarioFile, IntegratorRhsAndNewtonKeys) {
  using Rhs = model::IntegratorConfig::Rhs;
  const SimulationConfig d = parse_scenario("duration: 3\n", "d.yaml").config;
  EXPECT_EQ(d.plant.integrator.rhs, Rhs::kSimbody);  // Simbody stays the default engine
  const SimulationConfig c =
      parse_scenario("integrator: {rhs: eigen, analytic_jacobian: false, lsetup_max_steps: 5, "
                     "dgamma_lsetup: 0.1, jac_max_steps: 7}\n",
                     "i.yaml")
          .config;
  EXPECT_EQ(c.plant.integrator.rhs, Rhs::kEigen);
  EXPECT_FALSE(c.plant.integrator.analytic_jacobian);
  EXPECT_EQ(c.plant.integrator.lsetup_max_steps, 5);
  EXPECT_EQ(c.plant.integrator.dgamma_lsetup, 0.1);
  EXPECT_EQ(c.plant.integrator.jac_max_steps, 7);
  const std::string e = error_of("integrator: {rhs: mujoco}\n");
  EXPECT_NE(e.find("integrator.rhs"), std::string::npos) << e;
  EXPECT_NE(e.find("simbody, eigen"), std::string::npos) << e;
  EXPECT_NE(error_of("integrator: {jac_max_steps: 0}\n").find("integrator.jac_max_steps"),
            std::string::npos);
  EXPECT_NE(error_of("integrator: {dgamma_lsetup: 0}\n").find("integrator.dgamma_lsetup"),
            std::string::npos);
}

}  // namespace footfall::scenarios

// A malformed flow map that made yaml-cpp's LoadAll loop forever (found by the scenario_file
// fuzz target, kept in tests/fuzz/corpus/scenario_file/loadall_endless_documents.yaml): refused
// at once with a position, as is a real second document.
TEST(ScenarioFile, EndlessDocumentsAreRefusedAtOnce) {
  const std::string text = ", b}\370F\264FFFFFFFFFFFFFFFFFFFFFFFFFFFFFFFFFFFFFFFFFFFFFF\n";
  EXPECT_THROW(footfall::scenarios::parse_scenario(text, "hang.yaml"), footfall::scenarios::ScenarioError);
  try {
    footfall::scenarios::parse_scenario("duration: 1\n---\nduration: 2\n", "two.yaml");
    ADD_FAILURE() << "a second document was accepted";
  } catch (const footfall::scenarios::ScenarioError& e) {
    EXPECT_EQ(e.line(), 2);
    EXPECT_NE(std::string(e.what()).find("holds one YAML document"), std::string::npos) << e.what();
  }
}


namespace footfall::scenarios {
namespace {

namespace fe = footfall::estimator;

// The rules across a table's rows: its find_problem (ADL: the estimator's or the model's); for
// the controller also ControllerParams::validate (fz_min < fz_max and the like).
template <class P>
bool keeps_rules(const P& e) {
  return !find_problem(e);
}
bool keeps_rules(const fc::ControllerParams& e) {
  if (fc::find_problem(e)) return false;
  try {
    e.validate();
  } catch (const std::invalid_argument&) {
    return false;
  }
  return true;
}

// An allowed value of the row, not its default, that also keeps the rules across rows.
template <class P, class G>
std::string other_value_text(const fe::ParamRow<P, G>& p) {
  return fe::value_text(p, footfall::testing::other_value(p, [&p](double v) {
    P e{};
    p.set(e, v);
    return keeps_rules(e);
  }));
}

// Every scenario row of a table is the key `section.<name>` (--set uses the file's reader):
// it sets exactly that row (part(config) is the table's struct); a non-scenario row is refused.
template <class P, class G, class Part>
void expect_rows_are_keys(std::span<const fe::ParamRow<P, G>> rows, const std::string& section, Part part) {
  const std::string text = "name: p\nduration: 2\nsettle: 1\n";
  const SimulationConfig base = parse_scenario(text, "p.yaml").config;
  for (const fe::ParamRow<P, G>& p : rows) {
    const std::string key = section.empty() ? std::string(p.name) : section + "." + std::string(p.name);
    const std::string value = other_value_text(p);
    if (!p.scenario) {
      EXPECT_THROW(parse_scenario(text, "p.yaml", ".", {{key, value}}), ScenarioError) << key;
      continue;
    }
    const SimulationConfig c = parse_scenario(text, "p.yaml", ".", {{key, value}}).config;
    EXPECT_EQ(fe::value_text(p, p.get(part(c))), value) << key;
    EXPECT_NE(p.get(part(c)), p.get(part(base))) << key;
    for (const fe::ParamRow<P, G>& q : rows) {
      if (&q == &p) continue;
      EXPECT_EQ(q.get(part(c)), q.get(part(base))) << key << " also set " << q.name;
    }
  }
}

TEST(ScenarioFile, EveryEstimatorParameterIsTheKeyOfItsName) {
  expect_rows_are_keys(fe::estimator_parameters(), "estimator",
                       [](const SimulationConfig& c) { return c.estimator; });
}

// The Kalman filter's rows are written under sensors: (sensors.state_estimator.<key>).
TEST(ScenarioFile, EveryKalmanFilterParameterIsTheKeyOfItsName) {
  expect_rows_are_keys(fe::state_estimator_parameters(), "sensors",
                       [](const SimulationConfig& c) { return c.state_estimator; });
}

// The controller's rows are keys under controller: (scalars; the vector rows below).
TEST(ScenarioFile, EveryControllerParameterIsTheKeyOfItsName) {
  expect_rows_are_keys(fc::controller_parameters(), "controller",
                       [](const SimulationConfig& c) { return c.controller; });
}

// A vector row is a sequence of 3 numbers; each element is checked against the row's range.
TEST(ScenarioFile, EveryControllerVectorParameterIsTheKeyOfItsName) {
  const std::string text = "name: p\nduration: 2\nsettle: 1\n";
  for (const fc::ControllerVectorDef& row : fc::controller_vector_parameters()) {
    const std::string key = "controller." + std::string(row.name);
    const double lo = row.range.lo, hi = row.range.hi;
    const double v[3] = {lo + 0.25 * (hi - lo), lo + 0.5 * (hi - lo), lo + 0.75 * (hi - lo)};  // exact in %.10g
    // Appended piecewise: GCC 12's -Wrestrict misfires on chained string +.
    std::string value = "[";
    for (int i = 0; i < 3; ++i) {
      value += format_number(v[i]);
      value += i < 2 ? ", " : "]";
    }
    const SimulationConfig c = parse_scenario(text, "p.yaml", ".", {{key, value}}).config;
    for (int i = 0; i < 3; ++i) EXPECT_DOUBLE_EQ(row.get(c.controller, i), v[i]) << key;
    std::string bad = "[";
    bad += format_number(v[0]);
    bad += ", ";
    bad += format_number(hi * 2 + 1);
    bad += ", 0]";
    try {
      parse_scenario(text, "p.yaml", ".", {{key, bad}});
      ADD_FAILURE() << key << " = " << bad << " accepted";
    } catch (const ScenarioError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  }
}

// The plant's rows are keys from the file's root (contact.stiffness, sensors.noise.torque).
TEST(ScenarioFile, EveryPlantParameterIsTheKeyOfItsName) {
  expect_rows_are_keys(fm::plant_parameters(), "", [](const SimulationConfig& c) { return c.plant; });
}

// A run's JSON records every row the estimator and the Kalman filter ran with, by name, with
// the value as a scenario file writes it: a non-default value set by --set comes back.
TEST(ScenarioFile, ARunRecordsItsParametersByName) {
  const std::string text = "name: p\nduration: 0.2\nsettle: 0.1\n";
  const SimulationConfig cfg =
      parse_scenario(text, "p.yaml", ".",
                     {{"estimator.height.variance", "0.05"}, {"estimator.observer", "integral"},
                      {"sensors.state_estimator.accel_bias_states", "false"},
                      {"contact.stiffness", "54321"}, {"controller.swing.touchdown_depth", "0.004"}})
          .config;
  const SimulationResult r = run_simulation(cfg);
  const Json j = Json::parse(r.parameters_json);
  const Json& e = j.at("estimator");
  ASSERT_EQ(e.members().size(), fe::estimator_parameters().size());
  for (const fe::ParamDef& p : fe::estimator_parameters()) ASSERT_NE(e.find(p.name), nullptr) << p.name;
  EXPECT_EQ(e.at("height.variance").as_number(), 0.05);
  EXPECT_EQ(e.at("observer").as_string(), "integral");
  EXPECT_EQ(e.at("start_in_stance").as_bool(), true);  // the loop starts standing
  EXPECT_EQ(e.at("sample_period").as_number(), cfg.dt);
  const Json& ctl = j.at("controller");
  ASSERT_EQ(ctl.members().size(),
            fc::controller_parameters().size() + fc::controller_vector_parameters().size());
  EXPECT_EQ(ctl.at("swing.touchdown_depth").as_number(), 0.004);
  EXPECT_EQ(ctl.at("swing.kp").items().size(), 3u);
  EXPECT_EQ(ctl.at("swing.kp").items()[2].as_number(), cfg.controller.swing.gains.kp.z());
  const Json& pl = j.at("plant");
  ASSERT_EQ(pl.members().size(), fm::plant_parameters().size() + fm::plant_vector_parameters().size());
  EXPECT_EQ(pl.at("contact.stiffness").as_number(), 54321.0);
  EXPECT_EQ(pl.at("sensors.gear_ratio").items().size(), 3u);
  EXPECT_EQ(pl.at("sensors.gear_ratio").items()[2].as_number(), 8.846);
  EXPECT_EQ(pl.at("integrator.rhs").as_string(), "simbody");
  EXPECT_EQ(pl.at("sample_period").as_number(), cfg.dt);
  const Json& k = j.at("state_estimator");
  ASSERT_EQ(k.members().size(), fe::state_estimator_parameters().size());
  EXPECT_EQ(k.at("state_estimator.accel_bias_states").as_bool(), false);
  // truth_noise: no Kalman filter ran.
  SimulationConfig truth = cfg;
  truth.trunk_state = TrunkStateSource::kTruthNoise;
  EXPECT_TRUE(Json::parse(run_simulation(truth).parameters_json).at("state_estimator").is_null());
}

// scenarios/README.md's parameter tables are `footfall parameters` (the tables' text): the
// estimator's and the Kalman filter's block, and the plant's.
TEST(ScenarioFile, ReadmeShowsTheParameterTables) {
  std::ifstream in(std::string(FOOTFALL_SOURCE_DIR) + "/scenarios/README.md");
  const std::string readme((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto block = [&readme](const std::string& tag) {
    const std::string begin = "<!-- footfall parameters" + tag + ": begin -->\n";
    const std::size_t b = readme.find(begin);
    const std::size_t e = readme.find("<!-- footfall parameters" + tag + ": end -->");
    EXPECT_NE(b, std::string::npos) << tag;
    EXPECT_NE(e, std::string::npos) << tag;
    if (b == std::string::npos || e == std::string::npos || e < b) return std::string();
    return readme.substr(b + begin.size(), e - b - begin.size());
  };
  EXPECT_EQ(block(""), estimator_parameters_markdown()) << "regenerate with: footfall parameters";
  EXPECT_EQ(block(" (plant)"), plant_parameters_markdown()) << "regenerate with: footfall parameters";
  EXPECT_EQ(block(" (controller)"), controller_parameters_markdown())
      << "regenerate with: footfall parameters";
}

}  // namespace
}  // namespace footfall::scenarios
