// `plant: {backend: fmi2 | fmi3}`: the master loop with the plant inside the plant FMU
// (footfall_plant.fmu / footfall_plant_fmi3.fmu, loaded by footfall's importer through
// fmu::FmuPlant) and the estimator inside the estimator FMU gives the same run, bit for bit,
// as everything in process.
//
// The outside fact checked: the FMI co-simulation convention for a unit without direct
// feedthrough (FMI 2.0.x section 4.2.1, FMI 3.0 section 4.2.1 "fmi3DoStep"): inputs set at
// the communication point t are held over (t, t + h], outputs read after doStep(t, h) are the
// unit's at t + h. The in-process loop steps model::SampledPlant with exactly that contract
// (sampled_plant.hpp); if the master read the FMU's outputs a step early or late, or set the
// torques of the wrong step, the trot's trajectory would change within a few samples and the
// traces below would differ.
//
// Compared bit for bit: the whole written trace (every column, %.17g; the trailer, which
// names the build and the plant, apart), the estimator's sensor-level input of every sample
// (every signal the plant's sensors give, f_B included) and the integrator's counters.
// Timed trot 1.5 s with the Kalman trunk state (accelerometer in use) on both FMI versions;
// event-based trot with the truth-plus-noise trunk state (the accelerometer's dynamics off in
// both plants); a robot from another URDF, copied into the FMU's resources.
// Integrator settings off their defaults (each is a parameter of the plant FMU): the FMU run
// equals the in-process run with the same settings, and differs from it with the defaults (so
// the settings really reach the FMU's integrator).
// A terrain other than flat (rough ground plus a step, boxes) goes to the FMU as a terrain file
// (model/terrain_text.hpp) in its resources/: the run is bit-identical too, so the file gives
// the FMU the very terrain of the in-process run.
// Refusals: an arm, an unknown backend name - each with a message naming the key.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "footfall/model/robot_description.hpp"
#include "footfall/scenarios/scenario_file.hpp"
#include "footfall/scenarios/simulation.hpp"
#include "test_util.hpp"

namespace fsc = footfall::scenarios;
namespace fc = footfall::control;

namespace {

fsc::SimulationConfig trot(double duration) { return fsc::test::short_trot(duration); }

using footfall::scenarios::test::trace_rows;
std::string trailer(const std::string& trace) {
  return trace.substr(trace.rfind("# footfall-trace:"));
}

bool same_inputs(const footfall::fmu::SensorSample& a, const footfall::fmu::SensorSample& b) {
  // Eigen's == compares exactly (no NaN is expected in these runs).
  return a.quat_WB == b.quat_WB && a.w_B == b.w_B && a.p_WB == b.p_WB && a.v_WB == b.v_WB &&
         a.f_B == b.f_B && a.q_joint == b.q_joint && a.qd_joint == b.qd_joint &&
         a.tau_joint == b.tau_joint && a.s_phi == b.s_phi && a.phi == b.phi;
}

// Runs `cfg` in process and with the plant in the FMU of `plant` and the estimator on
// `estimator` (the FMI 3 estimator FMU unless told), and compares the runs.
void expect_identical(fsc::SimulationConfig cfg, fsc::PlantBackend plant, const std::string& tag,
                      fsc::EstimatorBackend estimator = fsc::EstimatorBackend::kFmi3) {
  cfg.name = tag + "_in_process";
  const fsc::SimulationResult a = fsc::run_simulation(cfg);
  cfg.name = tag + "_fmu";
  cfg.plant_backend = plant;
  cfg.estimator_backend = estimator;
  const fsc::SimulationResult b = fsc::run_simulation(cfg);
  ASSERT_TRUE(a.complete) << a.stop_reason;
  ASSERT_TRUE(b.complete) << b.stop_reason;
  EXPECT_FALSE(a.locomotion.fell);
  EXPECT_EQ(a.plant, fsc::PlantBackend::kInProcess);
  EXPECT_EQ(b.plant, plant);
  EXPECT_EQ(b.plant_fmu, fsc::default_plant_fmu_path(plant == fsc::PlantBackend::kFmi3 ? 3 : 2));
  const std::string ta = fsc::test::trace_text(a, tag + "_a");
  const std::string tb = fsc::test::trace_text(b, tag + "_b");
  ASSERT_GT(ta.size(), 100000u);
  EXPECT_TRUE(trace_rows(ta) == trace_rows(tb)) << tag << ": the traces differ";
  EXPECT_EQ(trailer(ta).find(" plant="), std::string::npos);
  EXPECT_NE(trailer(tb).find(" plant=" + std::string(fsc::plant_backend_name(plant))),
            std::string::npos)
      << trailer(tb);
  ASSERT_EQ(a.estimator_inputs.size(), b.estimator_inputs.size());
  for (std::size_t k = 0; k < a.estimator_inputs.size(); ++k)
    ASSERT_TRUE(same_inputs(a.estimator_inputs[k], b.estimator_inputs[k])) << tag << " k " << k;
  EXPECT_EQ(a.true_contact, b.true_contact);
  EXPECT_EQ(a.integrator.steps, b.integrator.steps);
  EXPECT_EQ(a.integrator.rhs_evals, b.integrator.rhs_evals);
  EXPECT_EQ(a.integrator.jac_evals, b.integrator.jac_evals);
  EXPECT_EQ(a.integrator.error_test_fails, b.integrator.error_test_fails);
  EXPECT_EQ(a.integrator.nonlinear_fails, b.integrator.nonlinear_fails);
  EXPECT_GT(a.integrator.steps, 0);
}

}  // namespace

TEST(PlantFmuInTheLoop, TimedTrotIsBitIdenticalFmi3) {
  expect_identical(trot(1.5), fsc::PlantBackend::kFmi3, "timed_fmi3");
}

TEST(PlantFmuInTheLoop, TimedTrotIsBitIdenticalFmi2) {
  expect_identical(trot(1.5), fsc::PlantBackend::kFmi2, "timed_fmi2");
}

// The whole loop of FMUs: the plant FMU, the estimator FMU and a third-party controller FMU
// (tests/fmu/joint_pd: a joint PD holding the stand) against the in-process plant and
// estimator with the same controller FMU.
TEST(PlantFmuInTheLoop, PlantEstimatorAndControllerFmusAreBitIdentical) {
  fsc::SimulationConfig cfg = trot(1.0);
  cfg.controller_backend = fsc::ControllerBackend::kExternalFmu;
  cfg.controller_fmu_path = FOOTFALL_JOINT_PD_FMU3;
  expect_identical(cfg, fsc::PlantBackend::kFmi3, "three_fmus");
}

fsc::SimulationConfig off_default_integrator(fsc::SimulationConfig cfg) {
  cfg.plant.integrator.analytic_jacobian = false;
  cfg.plant.integrator.lsetup_max_steps = 7;
  cfg.plant.integrator.dgamma_lsetup = 0.2;
  cfg.plant.integrator.jac_max_steps = 13;
  cfg.plant.integrator.max_step = 5e-4;
  cfg.plant.integrator.max_steps = 5000;
  cfg.plant.integrator.project_quaternion = false;
  return cfg;
}

TEST(PlantFmuInTheLoop, IntegratorSettingsOffTheirDefaultsAreBitIdentical) {
  const fsc::SimulationConfig cfg = off_default_integrator(trot(0.8));
  expect_identical(cfg, fsc::PlantBackend::kFmi3, "integrator_fmi3");
  // The check can fail: the FMU with the default integrator is another run.
  fsc::SimulationConfig in_process = cfg, fmu_default = trot(0.8);
  in_process.name = "integrator_in_process";
  fmu_default.name = "integrator_fmu_default";
  fmu_default.plant_backend = fsc::PlantBackend::kFmi3;
  const fsc::SimulationResult a = fsc::run_simulation(in_process);
  const fsc::SimulationResult b = fsc::run_simulation(fmu_default);
  ASSERT_TRUE(a.complete && b.complete);
  EXPECT_NE(a.integrator.rhs_evals, b.integrator.rhs_evals);
  EXPECT_FALSE(trace_rows(fsc::test::trace_text(a, "integrator_a")) ==
               trace_rows(fsc::test::trace_text(b, "integrator_b")));
}

TEST(PlantFmuInTheLoop, EventTrotWithTruthNoiseTrunkStateIsBitIdentical) {
  fsc::SimulationConfig cfg = trot(1.2);
  cfg.controller.mode = fc::ControlMode::kEventBased;
  cfg.trunk_state = fsc::TrunkStateSource::kTruthNoise;  // a_WB off in both plants
  expect_identical(cfg, fsc::PlantBackend::kFmi3, "event_fmi3");
}

// A URDF other than the embedded one: copied into the FMU's resources/ folder. The scenario
// file's plant key, with the robot's derived stance (robot_defaults.hpp); the estimator in
// process.
TEST(PlantFmuInTheLoop, AnotherRobotsUrdfIsCopiedIntoTheFmu) {
  const std::string urdf =
      std::string(FOOTFALL_SOURCE_DIR) + "/tests/model/urdf/unitree_style_12kg.urdf";
  const std::string text = "name: small\nduration: 0.6\nsettle: 0.2\nrobot: {urdf: " + urdf +
                           "}\ncommand: {v_forward: 0.3}\n";
  fsc::SimulationConfig cfg = fsc::parse_scenario(text, "small.yaml").config;
  const fsc::ScenarioFile fmu =
      fsc::parse_scenario(text + "plant: {backend: fmi3}\n", "small_fmu.yaml");
  EXPECT_EQ(fmu.config.plant_backend, fsc::PlantBackend::kFmi3);
  cfg.record_estimator_inputs = true;
  expect_identical(cfg, fsc::PlantBackend::kFmi3, "unitree_fmi3",
                   fsc::EstimatorBackend::kInProcess);
}

// Another robot that loads only with its leg map: the ANYbotics-style test robot with its
// feet renamed out of every naming family the loader knows (paw_1 .. paw_4) and their
// collision spheres removed, so both robot.legs and robot.default_foot_radius (0.03 m, the
// spheres' radius) must reach the FMU: without the map it cannot find a foot, without the
// radius its feet are 0.02 m and the trace differs. The master hands the map to the FMU's
// robot.legs as text (model/leg_map_text.hpp); the run is the in-process one, bit for bit.
TEST(PlantFmuInTheLoop, ALegMapAndFootRadiusReachTheFmu) {
  namespace ft = fsc::test;
  std::string urdf = ft::slurp(std::string(FOOTFALL_SOURCE_DIR) +
                               "/tests/model/urdf/anybotics_style_80kg.urdf");
  const auto replace_all = [&urdf](const std::string& from, const std::string& to) {
    int n = 0;
    for (std::size_t at = urdf.find(from); at != std::string::npos; at = urdf.find(from, at + to.size()), ++n)
      urdf.replace(at, from.size(), to);
    return n;
  };
  ASSERT_EQ(replace_all("<collision><origin xyz=\"0 0 0\"/><geometry><sphere radius=\"0.03\"/></geometry></collision>", ""), 4);
  for (const auto& [from, to] : {std::pair{"RF_FOOT", "paw_1"}, std::pair{"LF_FOOT", "paw_2"},
                                 std::pair{"RH_FOOT", "paw_3"}, std::pair{"LH_FOOT", "paw_4"}})
    ASSERT_GT(replace_all(from, to), 0) << from;
  const ft::fsys::path dir = ft::fresh_dir("paws");
  {
    std::ofstream(dir / "paws.urdf", std::ios::binary) << urdf;
  }
  const std::string robot = "robot: {urdf: " + (dir / "paws.urdf").string();
  const std::string rest = "}\nname: paws\nduration: 0.6\nsettle: 0.2\ncommand: {v_forward: 0.5}\n";
  EXPECT_THROW((void)fsc::parse_scenario(robot + rest, "paws.yaml"), fsc::ScenarioError);
  fsc::SimulationConfig cfg =
      fsc::parse_scenario(robot + ", default_foot_radius: 0.03, legs: {FR: {foot: paw_1}, FL: {foot: paw_2}, "
                                  "RR: {foot: paw_3}, RL: {foot: paw_4}}" + rest,
                          "paws.yaml")
          .config;
  cfg.record_estimator_inputs = true;
  expect_identical(cfg, fsc::PlantBackend::kFmi2, "paws_fmi2", fsc::EstimatorBackend::kInProcess);
  // And the estimator FMU too: the master copies the URDF into its resources/ and sets its
  // robot.legs and robot.default_foot_radius (FmuEstimator::use_robot); its observers and
  // contact models then run on this robot, bit for bit as in process.
  expect_identical(cfg, fsc::PlantBackend::kFmi3, "paws_fmi3_both", fsc::EstimatorBackend::kFmi3);
  ft::fsys::remove_all(dir);
}

// robot.balance_inertia reaches both FMUs: the embedded Cheetah 3 with its FR thigh's inertia
// replaced by one whose principal moments break the triangle inequality (0.001, 0.002, 0.004
// kg m^2) is refused without it; with it, the plant FMU and the estimator FMU balance the thigh
// as the in-process plant and estimator do, bit for bit.
TEST(PlantFmuInTheLoop, BalanceInertiaReachesTheFmus) {
  namespace ft = fsc::test;
  std::string urdf = ft::slurp(footfall::model::embedded_cheetah3_urdf());
  const std::string thigh =
      R"(<inertia ixx="0.00902243416" ixy="0.000389191727" ixz="-0.00129126649" iyy="0.00832522233" iyz="0.00323960233" izz="0.00217054361"/>)";
  const std::size_t at = urdf.find(thigh);
  ASSERT_NE(at, std::string::npos);
  urdf.replace(at, thigh.size(), R"(<inertia ixx="0.001" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.004"/>)");
  const ft::fsys::path dir = ft::fresh_dir("balance");
  {
    std::ofstream(dir / "thigh.urdf", std::ios::binary) << urdf;
  }
  const std::string robot = "robot: {urdf: " + (dir / "thigh.urdf").string();
  const std::string rest = "}\nname: thigh\nduration: 0.6\nsettle: 0.2\ncommand: {v_forward: 0.5}\n";
  try {
    (void)fsc::parse_scenario(robot + rest, "thigh.yaml");
    ADD_FAILURE() << "the unbalanced thigh loaded";
  } catch (const fsc::ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("robot.balance_inertia: true"), std::string::npos)
        << e.what();
  }
  fsc::SimulationConfig cfg =
      fsc::parse_scenario(robot + ", balance_inertia: true" + rest, "thigh.yaml").config;
  cfg.record_estimator_inputs = true;
  expect_identical(cfg, fsc::PlantBackend::kFmi2, "thigh_fmi2", fsc::EstimatorBackend::kInProcess);
  expect_identical(cfg, fsc::PlantBackend::kFmi3, "thigh_fmi3_both", fsc::EstimatorBackend::kFmi3);
  ft::fsys::remove_all(dir);
}

// Encoders with other gear ratios (sensors.gear_ratio, one per joint role): a coarser or finer
// count changes every joint angle the controller reads; the FMU's parameter gives the same run.
TEST(PlantFmuInTheLoop, GearRatiosOffTheDefaultsAreBitIdentical) {
  fsc::SimulationConfig cfg = trot(0.6);
  const auto& gear = footfall::model::plant_vector_parameters()[0];
  gear.set(cfg.plant, 0, 6.0);
  gear.set(cfg.plant, 1, 9.1);
  gear.set(cfg.plant, 2, 10.5);
  expect_identical(cfg, fsc::PlantBackend::kFmi3, "gears_fmi3");
}

TEST(PlantFmuInTheLoop, RoughGroundWithAStepIsBitIdentical) {
  fsc::SimulationConfig cfg = trot(1.2);
  footfall::model::RoughParams rough;
  rough.amplitude = 0.005;
  rough.seed = 7;
  footfall::model::StepParams step;
  step.x_edge = 0.25;
  step.height_after = 0.03;
  cfg.terrain.params = footfall::model::CompositeParams{
      {footfall::model::TerrainSpec{rough}, footfall::model::TerrainSpec{step}}};
  expect_identical(cfg, fsc::PlantBackend::kFmi3, "rough_step_fmi3");
}

TEST(PlantFmuInTheLoop, BoxesAreBitIdenticalFmi2) {
  fsc::SimulationConfig cfg = trot(1.0);
  footfall::model::BoxesParams boxes;
  boxes.blocks = {{0.2, 0.6, -0.5, 0.5, 0.02}};
  cfg.terrain.params = boxes;
  expect_identical(cfg, fsc::PlantBackend::kFmi2, "boxes_fmi2");
}

TEST(PlantFmuInTheLoop, RefusesWhatTheFmuCannotRunNamingTheKey) {
  const auto message = [](const fsc::SimulationConfig& cfg) -> std::string {
    try {
      fsc::run_simulation(cfg);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "(no error)";
  };
  // An arm on the trunk: the FMU has the 12 leg joints only.
  const std::string arm =
      std::string(FOOTFALL_SOURCE_DIR) + "/tests/model/urdf/arm_on_trunk_14kg.urdf";
  fsc::SimulationConfig with_arm =
      fsc::parse_scenario("name: arm\nduration: 0.1\nsettle: 0\nrobot: {urdf: " + arm + "}\n",
                          "arm.yaml")
          .config;
  with_arm.plant_backend = fsc::PlantBackend::kFmi3;
  const std::string m3 = message(with_arm);
  EXPECT_NE(m3.find("outside the legs"), std::string::npos) << m3;
  EXPECT_NE(m3.find("plant: {backend: in_process}"), std::string::npos) << m3;
  try {  // the scenario file refuses it at load time
    fsc::parse_scenario(
        "name: arm\nduration: 0.1\nsettle: 0\nrobot: {urdf: " + arm + "}\nplant: {backend: fmi3}\n",
        "arm.yaml");
    ADD_FAILURE() << "an arm accepted with the FMU plant";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("plant.backend"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("outside the legs"), std::string::npos) << e.what();
  }

  // Gear ratios that differ between legs (only C++ can say this): the FMU takes one per role.
  fsc::SimulationConfig legs_differ = trot(0.5);
  legs_differ.plant.sensors.gear_ratio[4] = 5.0;
  legs_differ.plant_backend = fsc::PlantBackend::kFmi2;
  const std::string mg = message(legs_differ);
  EXPECT_NE(mg.find("gear ratios differ"), std::string::npos) << mg;

  // The scenario key: an unknown backend.
  try {
    fsc::parse_scenario("name: x\nduration: 0.1\nsettle: 0\nplant: {backend: fmi4}\n", "x.yaml");
    ADD_FAILURE() << "backend fmi4 accepted";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("plant.backend"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("in_process, fmi2, fmi3"), std::string::npos) << e.what();
  }
}
