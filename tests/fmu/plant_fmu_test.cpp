// The plant FMUs (footfall_plant.fmu, FMI 2.0; footfall_plant_fmi3.fmu, FMI 3.0), loaded by
// footfall's importer from the assembled archives:
//   * they are the in-process plant unit (model::SampledPlant) behind the FMI boundary: driven
//     by a joint PD on their own encoder outputs, every output equals the unit's bit for bit;
//   * physics, an outside fact: the robot held in its stand comes to rest with the feet's true
//     vertical forces summing to m g (static equilibrium; m from the URDF's masses);
//   * FMU state: fmiGetFMUState / SetFMUState and the serialized form continue bit for bit
//     (CVODE's history is replayed: plant_snapshot_test shows a naive restart diverges);
//   * the integrator parameters reach CVODE: each one off its default gives the in-process unit
//     with the same IntegratorConfig field bit for bit, and another run than the default unit
//     (integrator_max_steps = 1: both fail at the same sample, which the default does not);
//   * keep_state_history = false: the same outputs, getFMUState refused naming the parameter;
//     on, the serialized state grows by the history's 14 doubles per doStep (+- the sensors'
//     random engines' text);
//   * bad parameters are refused at exitInitializationMode with a message naming them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <numbers>
#include <numeric>
#include <string>
#include <utility>
#include <vector>

#include "fmu_test_util.hpp"
#include "footfall/fmu/importer.hpp"
#include "footfall/model/robot_description.hpp"
#include "footfall/model/sampled_plant.hpp"
#include "footfall/model/terrain.hpp"

namespace footfall::fmu {
namespace {

const char* plant_path(int version) {
  return version == 2 ? FOOTFALL_PLANT_FMU2_PATH : FOOTFALL_PLANT_FMU3_PATH;
}

// Value references of one row (FMI 2: its element vrs; FMI 3: the row's vr) and its size.
struct Row {
  std::vector<std::uint32_t> vrs;
  std::size_t n = 0;
};
Row row(const FmuInstance& fmu, const std::string& name, std::size_t n) {
  Row r;
  r.n = n == 0 ? 1 : n;
  if (fmu.fmi_version() == 3 || n == 0) {
    r.vrs.push_back(fmu.vr(name));
  } else {  // FMI 2: the row's scalars "name[i]" / "name[i,j]", in table (flat) order
    for (const ModelVariable& v : fmu.fmu().description().variables)
      if (v.name.rfind(name + "[", 0) == 0) r.vrs.push_back(v.vr);
    EXPECT_EQ(r.vrs.size(), n) << name;
  }
  return r;
}
std::vector<double> get(FmuInstance& fmu, const Row& r) {
  std::vector<double> x(r.n);
  fmu.check(fmu.get_float64(r.vrs.data(), r.vrs.size(), x.data(), x.size()), "get");
  return x;
}
void set(FmuInstance& fmu, const Row& r, const std::vector<double>& x) {
  fmu.check(fmu.set_float64(r.vrs.data(), r.vrs.size(), x.data(), x.size()), "set");
}

// Every Float64 output of the FMU, in table order.
struct Outputs {
  std::vector<Row> rows;
  explicit Outputs(const FmuInstance& fmu) {
    std::vector<std::string> seen;
    for (const ModelVariable& v : fmu.fmu().description().variables) {
      if (v.causality != "output" || (v.type != "Float64" && v.type != "Real")) continue;
      const std::string base = v.name.substr(0, v.name.find('['));
      if (std::find(seen.begin(), seen.end(), base) != seen.end()) continue;
      seen.push_back(base);
      std::size_t n = v.elements();
      if (fmu.fmi_version() == 2) {
        n = 0;
        for (const ModelVariable& w : fmu.fmu().description().variables)
          n += w.name.rfind(base + "[", 0) == 0 ? 1 : 0;
      }
      rows.push_back(row(fmu, base, n == 1 && v.name == base ? 0 : n));
    }
  }
  std::vector<double> read(FmuInstance& fmu) const {
    std::vector<double> all;
    for (const Row& r : rows) {
      const std::vector<double> x = get(fmu, r);
      all.insert(all.end(), x.begin(), x.end());
    }
    return all;
  }
};

const Eigen::VectorXd kStand =
    (Eigen::VectorXd(12) << 0, -0.8, 1.6, 0, -0.8, 1.6, 0, -0.8, 1.6, 0, -0.8, 1.6).finished();

std::vector<double> pd(const std::vector<double>& q, const std::vector<double>& qd) {
  std::vector<double> tau(12);
  for (int j = 0; j < 12; ++j) tau[j] = 300.0 * (kStand[j] - q[j]) - 8.0 * qd[j];
  return tau;
}

std::unique_ptr<FmuInstance> start(std::shared_ptr<const Fmu> fmu) {
  auto inst = std::make_unique<FmuInstance>(std::move(fmu), "plant");
  inst->check(inst->enter_initialization(0.0), "enter_initialization");
  inst->check(inst->exit_initialization(), "exit_initialization");
  return inst;
}

// One sample of the stand PD on the FMU's own encoders: tau_joint = pd(q_joint, qd_joint), then
// doStep(k h, h), h the default sample period (any instance of the same FMU: same rows).
struct PdStep {
  static constexpr double kH = 1e-3;
  Row q, qd, tau;
  explicit PdStep(const FmuInstance& fmu)
      : q(row(fmu, "q_joint", 12)), qd(row(fmu, "qd_joint", 12)), tau(row(fmu, "tau_joint", 12)) {}
  void operator()(FmuInstance& x, int k) const {
    set(x, tau, pd(get(x, q), get(x, qd)));
    x.check(x.do_step(k * kH, kH), "do_step");
  }
};

class PlantFmu : public ::testing::TestWithParam<int> {};

TEST_P(PlantFmu, IsTheInProcessPlantUnitBitForBit) {
  auto fmu = std::make_shared<const Fmu>(plant_path(GetParam()));
  auto inst = start(fmu);
  const Row q = row(*inst, "q_joint", 12), qd = row(*inst, "qd_joint", 12),
            tau = row(*inst, "tau_joint", 12), tau_m = row(*inst, "tau_measured", 12),
            quat = row(*inst, "quat_WB", 4), f_B = row(*inst, "f_B", 3),
            p_true = row(*inst, "true_p_WB", 3), f_true = row(*inst, "true_f_W", 12);
  // The unit the FMU wraps, with the FMU's default parameters (its table's starts).
  const auto terrain = model::make_terrain(model::TerrainSpec{});
  model::ModelOptions options;
  options.joint_friction = true;
  const model::RobotModel robot(model::load_quadruped(model::embedded_cheetah3_urdf()), options,
                                terrain, model::ContactParams{});
  const Eigen::VectorXd q0 =
      robot.standing_q(kStand, *terrain, 0.001);
  model::SampledPlant unit(robot, q0, Eigen::VectorXd::Zero(robot.nu()), model::IntegratorConfig{},
                           model::SensorParams{});
  const double h = 1e-3;
  for (int k = 0; k <= 300; ++k) {
    const model::PlantSample& s = unit.sample();
    const std::vector<double> qk = get(*inst, q), qdk = get(*inst, qd);
    for (int j = 0; j < 12; ++j) {
      ASSERT_TRUE(test::bits_equal(qk[j], s.measured.q[j])) << "k " << k << " q " << j;
      ASSERT_TRUE(test::bits_equal(qdk[j], s.measured.qd[j])) << "k " << k << " qd " << j;
      ASSERT_TRUE(test::bits_equal(get(*inst, tau_m)[j], s.measured.tau[j])) << "k " << k;
    }
    const std::vector<double> qu = get(*inst, quat), fb = get(*inst, f_B), pt = get(*inst, p_true),
                              ft = get(*inst, f_true);
    ASSERT_TRUE(test::bits_equal(qu[0], s.measured.quat_WB.w()) &&
                test::bits_equal(qu[3], s.measured.quat_WB.z()))
        << "k " << k;
    for (int i = 0; i < 3; ++i) {
      ASSERT_TRUE(test::bits_equal(fb[i], s.measured.f_B[i])) << "k " << k;
      ASSERT_TRUE(test::bits_equal(pt[i], s.truth.p_WB[i])) << "k " << k;
    }
    for (int leg = 0; leg < 4; ++leg)
      for (int i = 0; i < 3; ++i)
        ASSERT_TRUE(test::bits_equal(ft[3 * leg + i], s.contacts[leg].f_W[i])) << "k " << k;
    const std::vector<double> u = pd(qk, qdk);
    set(*inst, tau, u);
    inst->check(inst->do_step(k * h, h), "do_step");
    unit.step(Eigen::Map<const Eigen::VectorXd>(u.data(), 12));
  }
}

TEST_P(PlantFmu, HeldInItsStandTheFeetCarryTheRobotsWeight) {
  auto fmu = std::make_shared<const Fmu>(plant_path(GetParam()));
  auto inst = start(fmu);
  const PdStep step(*inst);
  const Row f_true = row(*inst, "true_f_W", 12), v_true = row(*inst, "true_v_WB", 3);
  double fz_sum = 0;
  int n = 0;
  std::vector<double> v;
  for (int k = 0; k < 3000; ++k) {
    step(*inst, k);
    if (k >= 2000) {
      const std::vector<double> f = get(*inst, f_true);
      fz_sum += f[2] + f[5] + f[8] + f[11];
      ++n;
    }
    v = get(*inst, v_true);
  }
  const double m = model::load_quadruped(model::embedded_cheetah3_urdf()).total_mass();
  // Over the last second the vertical momentum changes by m dv_z with |dv_z| < 1 mm/s (a
  // residual fore-aft sway of ~2 mm/s decays): the mean force equals m g to 1e-4 relative
  // (measured 7.5e-5); 5e-4 leaves room for that and the solver's rounding.
  EXPECT_NEAR(fz_sum / n, m * 9.81, 5e-4 * m * 9.81) << "mean of the feet's vertical forces";
  EXPECT_LT(std::hypot(v[0], v[1], v[2]), 2e-3) << "the trunk is nearly at rest";
}

TEST_P(PlantFmu, SavedStatesContinueBitForBit) {
  auto fmu = std::make_shared<const Fmu>(plant_path(GetParam()));
  auto inst = start(fmu);
  const Outputs outputs(*inst);
  const PdStep step(*inst);
  for (int k = 0; k < 100; ++k) step(*inst, k);
  void* state = nullptr;
  inst->check(inst->get_state(&state), "get_state");
  std::vector<std::uint8_t> bytes;
  inst->check(inst->serialize_state(state, bytes), "serialize");
  std::vector<std::vector<double>> original;
  for (int k = 100; k < 200; ++k) {
    step(*inst, k);
    original.push_back(outputs.read(*inst));
  }
  inst->check(inst->set_state(state), "set_state");  // rollback
  for (int k = 100; k < 200; ++k) {
    step(*inst, k);
    ASSERT_EQ(outputs.read(*inst), original[static_cast<std::size_t>(k - 100)])
        << "rollback, k " << k;
  }
  auto other = start(fmu);  // another instance, from the serialized bytes
  void* copy = nullptr;
  other->check(other->deserialize_state(bytes, &copy), "deserialize");
  other->check(other->set_state(copy), "set_state");
  for (int k = 100; k < 200; ++k) {
    step(*other, k);
    ASSERT_EQ(outputs.read(*other), original[static_cast<std::size_t>(k - 100)]) << "copy, k " << k;
  }
  inst->check(inst->free_state(&state), "free_state");
  other->check(other->free_state(&copy), "free_state");
}

// One integrator setting off its default, through the FMU's parameter and in the unit.
struct IntegratorCase {
  std::string name;  // the FMU's parameter
  double value;      // Float64, Int32 or Boolean (0 / 1)
  void (*apply)(model::IntegratorConfig&);
};

std::unique_ptr<FmuInstance> start_with(std::shared_ptr<const Fmu> fmu, const IntegratorCase& c) {
  auto inst = std::make_unique<FmuInstance>(std::move(fmu), "plant");
  inst->check(inst->enter_initialization(0.0), "enter_initialization");
  const std::uint32_t vr = inst->vr(c.name);
  const ModelVariable* v = inst->fmu().description().find(c.name);
  EXPECT_NE(v, nullptr) << c.name;
  if (v->type == "Float64" || v->type == "Real") {
    inst->check(inst->set_float64(&vr, 1, &c.value, 1), c.name);
  } else if (v->type == "Boolean") {
    const bool b = c.value != 0.0;
    inst->check(inst->set_bool(&vr, 1, &b, 1), c.name);
  } else {
    const auto i = static_cast<std::int32_t>(c.value);
    inst->check(inst->set_int32(&vr, 1, &i, 1), c.name);
  }
  inst->check(inst->exit_initialization(), "exit_initialization");
  return inst;
}

// The PD-driven run of `samples` samples: the ground truth and counters of every sample, and
// the sample at which the step failed (-1: none).
struct Trace {
  std::vector<std::vector<double>> truth;
  int failed_at = -1;
};
Trace run_unit(const model::IntegratorConfig& config, int samples) {
  const auto terrain = model::make_terrain(model::TerrainSpec{});
  model::ModelOptions options;
  options.joint_friction = true;
  const model::RobotModel robot(model::load_quadruped(model::embedded_cheetah3_urdf()), options,
                                terrain, model::ContactParams{});
  const Eigen::VectorXd q0 =
      robot.standing_q(kStand, *terrain, 0.001);
  model::SampledPlant unit(robot, q0, Eigen::VectorXd::Zero(robot.nu()), config,
                           model::SensorParams{});
  Trace r;
  for (int k = 0; k <= samples; ++k) {
    const model::PlantSample& s = unit.sample();
    const model::IntegratorStats st = unit.plant().stats();
    std::vector<double> x(s.truth.q.data(), s.truth.q.data() + 12);
    x.insert(x.end(), s.truth.qd.data(), s.truth.qd.data() + 12);
    x.insert(x.end(), s.truth.p_WB.data(), s.truth.p_WB.data() + 3);
    for (const long c :
         {st.steps, st.rhs_evals, st.jac_evals, st.error_test_fails, st.nonlinear_fails})
      x.push_back(static_cast<double>(c));
    r.truth.push_back(x);
    if (k == samples) break;
    const std::vector<double> u =
        pd(std::vector<double>(s.measured.q.data(), s.measured.q.data() + 12),
           std::vector<double>(s.measured.qd.data(), s.measured.qd.data() + 12));
    try {
      unit.step(Eigen::Map<const Eigen::VectorXd>(u.data(), 12));
    } catch (const model::IntegrationError&) {
      r.failed_at = k;
      break;
    }
  }
  return r;
}
Trace run_fmu(FmuInstance& inst, int samples) {
  const Row q = row(inst, "q_joint", 12), qd = row(inst, "qd_joint", 12),
            tau = row(inst, "tau_joint", 12), tq = row(inst, "true_q_joint", 12),
            tqd = row(inst, "true_qd_joint", 12), tp = row(inst, "true_p_WB", 3),
            stats = row(inst, "integrator_stats", 5);
  Trace r;
  const double h = 1e-3;
  for (int k = 0; k <= samples; ++k) {
    std::vector<double> x = get(inst, tq);
    for (const Row* rw : {&tqd, &tp, &stats}) {
      const std::vector<double> y = get(inst, *rw);
      x.insert(x.end(), y.begin(), y.end());
    }
    r.truth.push_back(x);
    if (k == samples) break;
    set(inst, tau, pd(get(inst, q), get(inst, qd)));
    if (inst.do_step(k * h, h) != kFmiOk) {
      r.failed_at = k;
      break;
    }
  }
  return r;
}

TEST_P(PlantFmu, EachIntegratorParameterReachesCvode) {
  auto fmu = std::make_shared<const Fmu>(plant_path(GetParam()));
  constexpr int kSamples = 200;
  const Trace reference = run_unit(model::IntegratorConfig{}, kSamples);
  ASSERT_EQ(reference.failed_at, -1);
  const std::vector<IntegratorCase> cases = {
      {"integrator.max_steps", 1, [](model::IntegratorConfig& c) { c.max_steps = 1; }},
      {"integrator.max_step", 2e-4, [](model::IntegratorConfig& c) { c.max_step = 2e-4; }},
      {"integrator.project_quaternion", 0,
       [](model::IntegratorConfig& c) { c.project_quaternion = false; }},
      {"integrator.analytic_jacobian", 0,
       [](model::IntegratorConfig& c) { c.analytic_jacobian = false; }},
      {"integrator.lsetup_max_steps", 3,
       [](model::IntegratorConfig& c) { c.lsetup_max_steps = 3; }},
      {"integrator.dgamma_lsetup", 0.01,
       [](model::IntegratorConfig& c) { c.dgamma_lsetup = 0.01; }},
      {"integrator.jac_max_steps", 5, [](model::IntegratorConfig& c) { c.jac_max_steps = 5; }},
  };
  for (const IntegratorCase& c : cases) {
    model::IntegratorConfig config;
    c.apply(config);
    const Trace unit = run_unit(config, kSamples);
    auto inst = start_with(fmu, c);
    const Trace fmu_run = run_fmu(*inst, kSamples);
    EXPECT_EQ(fmu_run.failed_at, unit.failed_at) << c.name;
    ASSERT_EQ(fmu_run.truth.size(), unit.truth.size()) << c.name;
    for (std::size_t k = 0; k < unit.truth.size(); ++k) {
      ASSERT_EQ(fmu_run.truth[k].size(), unit.truth[k].size());
      for (std::size_t i = 0; i < unit.truth[k].size(); ++i)
        ASSERT_TRUE(test::bits_equal(fmu_run.truth[k][i], unit.truth[k][i]))
            << c.name << " k " << k << " element " << i;
    }
    EXPECT_NE(unit.truth, reference.truth) << c.name << " changes nothing: a vacuous check";
  }
}

TEST_P(PlantFmu, WithoutStateHistoryStatesAreRefusedNamingTheParameter) {
  auto fmu = std::make_shared<const Fmu>(plant_path(GetParam()));
  std::string messages;
  FmuInstance off(fmu, "plant", [&messages](const LogRecord& r) { messages += r.message + "\n"; });
  off.check(off.enter_initialization(0.0), "enter_initialization");
  const std::uint32_t vr = off.vr("keep_state_history");
  const bool no = false;
  off.check(off.set_bool(&vr, 1, &no, 1), "keep_state_history");
  off.check(off.exit_initialization(), "exit_initialization");
  auto on = start(fmu);
  const Outputs outputs(off);
  const PdStep step(off);
  const auto state_size = [&on]() {  // the serialized state of `on` now [bytes]
    void* state = nullptr;
    on->check(on->get_state(&state), "get_state");
    std::vector<std::uint8_t> bytes;
    on->check(on->serialize_state(state, bytes), "serialize");
    on->check(on->free_state(&state), "free_state");
    return bytes.size();
  };
  std::size_t size_20 = 0;
  for (int k = 0; k < 60; ++k) {
    step(off, k), step(*on, k);
    ASSERT_EQ(outputs.read(off), outputs.read(*on)) << "k " << k;
    if (k == 19) {
      size_20 = state_size();
      void* state = nullptr;
      EXPECT_EQ(off.get_state(&state), kFmiError);
      EXPECT_NE(messages.find("keep_state_history = false"), std::string::npos) << messages;
    }
  }
  // 40 more doSteps: 40 x (1 + 12 + 1) doubles of history (exactly: plant_history_test), and
  // the sensors' two random engines, saved as text (sensors.cpp), whose lengths vary by a few
  // bytes.
  const double growth = static_cast<double>(state_size()) - static_cast<double>(size_20);
  EXPECT_NEAR(growth, 40.0 * 14.0 * sizeof(double), 64.0);
}

TEST_P(PlantFmu, BadParametersAreRefusedByName) {
  auto fmu = std::make_shared<const Fmu>(plant_path(GetParam()));
  // One instance per bad value: `set` sets it, exitInitializationMode fails, and the log
  // holds `expect` (the parameter's name).
  const auto refused = [&fmu](const std::string& name, const auto& set, const std::string& expect) {
    std::string messages;
    FmuInstance inst(fmu, "plant",
                     [&messages](const LogRecord& r) { messages += r.message + "\n"; });
    ASSERT_EQ(inst.enter_initialization(0.0), kFmiOk);
    const std::uint32_t vr = inst.vr(name);
    ASSERT_EQ(set(inst, vr), kFmiOk);
    EXPECT_EQ(inst.exit_initialization(), kFmiError) << name;
    EXPECT_NE(messages.find(expect), std::string::npos) << messages;
  };
  for (const auto& [name, value] :
       std::vector<std::pair<std::string, double>>{{"contact.stiffness", -1.0},
                                                   {"sample_period", 0.0},
                                                   {"contact.friction_coefficient", 11.0},
                                                   {"integrator.max_step", -1e-3},
                                                   {"integrator.dgamma_lsetup", 0.0}})
    refused(
        name,
        [v = value](FmuInstance& in, std::uint32_t vr) { return in.set_float64(&vr, 1, &v, 1); },
        "parameter " + name);
  for (const auto& [name, value] :
       std::vector<std::pair<std::string, std::int32_t>>{{"integrator.max_steps", 0},
                                                         {"integrator.lsetup_max_steps", -1},
                                                         {"integrator.jac_max_steps", 0}})
    refused(
        name,
        [v = value](FmuInstance& in, std::uint32_t vr) { return in.set_int32(&vr, 1, &v, 1); },
        "parameter " + name + " = " + std::to_string(value) + " is invalid: must be a whole number in [1");
  // robot.rotors is the table's choice, 0 exact or 1 lumped (not an integer code: 2 was lumped
  // before the parameter table and is refused now, naming the choices).
  refused(
      "robot.rotors",
      [](FmuInstance& in, std::uint32_t vr) {
        const std::int32_t two = 2;
        return in.set_int32(&vr, 1, &two, 1);
      },
      "parameter robot.rotors = 2 is invalid: must be 0 (exact) or 1 (lumped)");
  const char* bad = "../outside.urdf";
  refused(
      "urdf", [bad](FmuInstance& in, std::uint32_t vr) { return in.set_string(&vr, 1, &bad, 1); },
      "urdf");
  // The terrain file: outside resources/, missing, or not a terrain file (the URDF).
  for (const char* terrain : {"../outside.txt", "missing_terrain.txt", "cheetah3.urdf"})
    refused(
        "terrain",
        [terrain](FmuInstance& in, std::uint32_t vr) { return in.set_string(&vr, 1, &terrain, 1); },
        "parameter terrain = '" + std::string(terrain) + "'");
  // The leg map: bad grammar (the message of --legs), a foot link the URDF does not have (the
  // loader's message names it), and a foot radius outside (0, 1] m.
  for (const auto& [legs, expect] : std::vector<std::pair<const char*, std::string>>{
           {"XX=a", "parameter robot.legs: unknown leg 'XX'"},
           {"FR=no_such_link", "no_such_link"}})
    refused(
        "robot.legs",
        [legs = legs](FmuInstance& in, std::uint32_t vr) { return in.set_string(&vr, 1, &legs, 1); },
        expect);
  refused(
      "robot.default_foot_radius",
      [](FmuInstance& in, std::uint32_t vr) {
        const double zero = 0.0;
        return in.set_float64(&vr, 1, &zero, 1);
      },
      "parameter robot.default_foot_radius = 0 is invalid: must be in (0, 1]");
  // A vector: FMI 3 sets the array, FMI 2 its scalar element sensors.gear_ratio[1].
  refused(
      GetParam() == 3 ? "sensors.gear_ratio" : "sensors.gear_ratio[1]",
      [](FmuInstance& in, std::uint32_t vr) {
        const double gear[3] = {7.667, 0.0, 8.846};
        return in.fmu().fmi_version() == 3 ? in.set_float64(&vr, 1, gear, 3) : in.set_float64(&vr, 1, &gear[1], 1);
      },
      "parameter sensors.gear_ratio[1] = 0 is invalid: must be in (0, 1000]");
}

// A robot whose URDF states its encoders and other gear ratios (tests/model/urdf/
// odri_style_3kg.urdf: <footfall:encoder counts_per_motor_rev="20000"/>, <mechanicalReduction>
// 9), copied into the FMU's resources/. The FMU derives its encoders as footfall's loop does
// (robot_defaults.cpp: the URDF's stated counts unless set; the leg joints' gear ratios stay
// SensorParams', Cheetah 3's, whatever the URDF: tests/scenarios/robot_test.cpp):
//   * encoder_counts = 0 (the default): every q_joint[j] is a whole multiple of the quantum
//     2 pi / (20000 N_j), N_j = 7.667 (abad, hip) or 8.846 (knee), and within half a quantum of
//     true_q_joint[j] (rounded to the nearest count); on the grid of 4096 counts or of N = 9
//     the hip and knee angles (2e4 - 5e4 counts) would be off it by multiples of 1/256 or
//     1/9000 of a count;
//   * q_joint, qd_joint, tau_measured, f_B and true_q_joint equal the in-process unit's built
//     with those SensorParams, bit for bit, over 200 samples of a PD-held stand;
//   * encoder_counts = 4096 set explicitly overrides the URDF: q_joint on the 4096 grid.
std::unique_ptr<FmuInstance> start_with_urdf(std::shared_ptr<const Fmu> fmu, const char* urdf,
                                             std::int32_t encoder_counts) {
  auto inst = std::make_unique<FmuInstance>(std::move(fmu), "plant");
  inst->check(inst->enter_initialization(0.0), "enter_initialization");
  const std::uint32_t u = inst->vr("urdf"), c = inst->vr("sensors.encoder_counts");
  inst->check(inst->set_string(&u, 1, &urdf, 1), "urdf");
  inst->check(inst->set_int32(&c, 1, &encoder_counts, 1), "sensors.encoder_counts");
  inst->check(inst->exit_initialization(), "exit_initialization");
  return inst;
}

// |q / quantum - round(q / quantum)|, the largest over the joints [counts].
double off_grid(const std::vector<double>& q, const std::vector<double>& quantum) {
  double worst = 0;
  for (std::size_t j = 0; j < q.size(); ++j) {
    const double n = q[j] / quantum[j];
    worst = std::max(worst, std::abs(n - std::round(n)));
  }
  return worst;
}

// A start outside the URDF's joint limits is refused, naming the joint: the default
// stand_joints (Cheetah 3's knees at +1.6 rad) against the ANYbotics-style robot's front knees,
// limited to [-2.6, 0.1] rad (X knees), would meet the limit spring at full stiffness (an
// outside fmusim run saw ~20 kN at the feet and the trunk thrown 0.6 m up).
TEST_P(PlantFmu, AStartOutsideTheJointLimitsIsRefused) {
  auto fmu = std::make_shared<const Fmu>(plant_path(GetParam()));
  std::filesystem::copy_file(
      std::filesystem::path(FOOTFALL_SOURCE_DIR) / "tests/model/urdf/anybotics_style_80kg.urdf",
      std::filesystem::path(fmu->resources_dir()) / "anymal.urdf",
      std::filesystem::copy_options::overwrite_existing);
  std::string messages;
  FmuInstance inst(fmu, "plant", [&messages](const LogRecord& r) { messages += r.message + "\n"; });
  ASSERT_EQ(inst.enter_initialization(0.0), kFmiOk);
  const char* urdf = "anymal.urdf";
  const std::uint32_t u = inst.vr("urdf");
  ASSERT_EQ(inst.set_string(&u, 1, &urdf, 1), kFmiOk);
  EXPECT_EQ(inst.exit_initialization(), kFmiError);
  EXPECT_NE(messages.find("parameter stand_joints: leg joint 2 (RF_KFE) = 1.6 rad is outside its limits [-2.6, 0.1] rad"),
            std::string::npos)
      << messages;
}

TEST_P(PlantFmu, AnotherRobotsEncodersFollowItsUrdfAsInTheLoop) {
  auto fmu = std::make_shared<const Fmu>(plant_path(GetParam()));
  const std::filesystem::path src =
      std::filesystem::path(FOOTFALL_SOURCE_DIR) / "tests/model/urdf/odri_style_3kg.urdf";
  std::filesystem::copy_file(src, std::filesystem::path(fmu->resources_dir()) / "odri.urdf",
                             std::filesystem::copy_options::overwrite_existing);
  const model::RobotDescription description = model::load_quadruped(src.string());
  ASSERT_EQ(model::stated_encoder_counts(description), 20000);
  int transmissions = 0;
  for (const model::BodyDesc& b : description.bodies)  // the Solo's 9:1, not Cheetah 3's
    if (b.transmission) {
      EXPECT_EQ(b.transmission->gear_ratio, 9.0) << b.name;
      ++transmissions;
    }
  ASSERT_EQ(transmissions, 12);
  std::vector<double> quantum(12), quantum_4096(12);
  for (int j = 0; j < 12; ++j) {
    const double gear = j % 3 == 2 ? 8.846 : 7.667;  // MIT's Cheetah 3 figures (sensors.hpp)
    quantum[j] = 2.0 * std::numbers::pi / (20000.0 * gear);
    quantum_4096[j] = 2.0 * std::numbers::pi / (4096.0 * gear);
  }

  // The in-process unit with the loop's encoder rule; everything else the FMU's defaults.
  const auto terrain = model::make_terrain(model::TerrainSpec{});
  model::ModelOptions options;
  options.joint_friction = true;
  const model::RobotModel robot(description, options, terrain, model::ContactParams{});
  const double foot_radius = (*description.legs)[0].foot_radius;  // its 0.016 m spheres
  ASSERT_EQ(foot_radius, 0.016);
  const Eigen::VectorXd q0 = robot.standing_q(kStand, *terrain, 0.001);
  model::SensorParams sensors;
  sensors.encoder_counts_per_motor_rev = model::stated_encoder_counts(description);
  model::SampledPlant unit(robot, q0, Eigen::VectorXd::Zero(robot.nu()), model::IntegratorConfig{},
                           sensors);

  auto inst = start_with_urdf(fmu, "odri.urdf", 0);
  // Sample 0 is the documented start: at rest, the lowest foot sphere (the URDF's radius, which
  // the contact uses) initial_clearance = 1 mm above the ground, no foot in the ground.
  const std::vector<double> p_WF = get(*inst, row(*inst, "true_p_WF", 12)),
                            pen = get(*inst, row(*inst, "true_penetration", 4));
  double lowest = INFINITY;
  for (int leg = 0; leg < 4; ++leg) lowest = std::min(lowest, p_WF[static_cast<std::size_t>(3 * leg + 2)]);
  EXPECT_NEAR(lowest - foot_radius, 0.001, 1e-12);
  for (double d : pen) EXPECT_EQ(d, 0.0);
  const Row q = row(*inst, "q_joint", 12), qd = row(*inst, "qd_joint", 12),
            tau = row(*inst, "tau_joint", 12), q_true = row(*inst, "true_q_joint", 12),
            tau_m = row(*inst, "tau_measured", 12), f_B = row(*inst, "f_B", 3);
  const double h = 1e-3;
  double worst = 0, worst_4096 = 0, worst_rounding = 0, moved = 0;  // moved: [quanta]
  std::vector<double> q_start;
  for (int k = 0; k <= 200; ++k) {
    const model::PlantSample& s = unit.sample();
    const std::vector<double> qk = get(*inst, q), qdk = get(*inst, qd), qt = get(*inst, q_true),
                              tm = get(*inst, tau_m), fb = get(*inst, f_B);
    for (int i = 0; i < 3; ++i) ASSERT_TRUE(test::bits_equal(fb[i], s.measured.f_B[i])) << k;
    for (int j = 0; j < 12; ++j) {
      ASSERT_TRUE(test::bits_equal(qk[j], s.measured.q[j])) << "k " << k << " q " << j;
      ASSERT_TRUE(test::bits_equal(tm[j], s.measured.tau[j])) << "k " << k << " tau " << j;
      ASSERT_TRUE(test::bits_equal(qdk[j], s.measured.qd[j])) << "k " << k << " qd " << j;
      ASSERT_TRUE(test::bits_equal(qt[j], s.truth.q[j])) << "k " << k << " true q " << j;
      worst_rounding = std::max(worst_rounding, std::abs(qk[j] - qt[j]) / quantum[j]);
    }
    if (k == 0) q_start = qt;
    for (int j = 0; j < 12; ++j) moved = std::max(moved, std::abs(qt[j] - q_start[j]) / quantum[j]);
    worst = std::max(worst, off_grid(qk, quantum));
    worst_4096 = std::max(worst_4096, off_grid(qk, quantum_4096));
    // A PD for the 3 kg robot (about Cheetah 3's 300 N m/rad, 8 N m s/rad x the mass ratio).
    std::vector<double> u(12);
    for (int j = 0; j < 12; ++j) u[j] = 20.0 * (kStand[j] - qk[j]) - 0.5 * qdk[j];
    set(*inst, tau, u);
    inst->check(inst->do_step(k * h, h), "do_step");
    unit.step(Eigen::Map<const Eigen::VectorXd>(u.data(), 12));
  }
  // 2e4 - 5e4 counts: a whole number to 1e-11 (the division's rounding); 1e-6 leaves room.
  EXPECT_LT(worst, 1e-6) << "q_joint is not on the 20000-count grid";
  EXPECT_LE(worst_rounding, 0.5 + 1e-6) << "not rounded to the nearest count";
  EXPECT_GT(worst_4096, 1e-3) << "the 4096 grid would pass too: a vacuous check";
  EXPECT_GT(moved, 100.0) << "the joints stayed within a few counts: the run checks little";

  // An explicit encoder_counts overrides the URDF's.
  auto set_4096 = start_with_urdf(fmu, "odri.urdf", 4096);
  EXPECT_LT(off_grid(get(*set_4096, q), quantum_4096), 1e-6);
  EXPECT_GT(off_grid(get(*set_4096, q), quantum), 1e-3);
}

// encoder_counts: 0 (the URDF's) and 1 .. 2^30 are accepted; a negative value or one above 2^30
// is refused at exitInitializationMode with Error naming the parameter and its rule.
TEST_P(PlantFmu, EncoderCountsOutsideItsRuleAreRefusedByName) {
  auto fmu = std::make_shared<const Fmu>(plant_path(GetParam()));
  for (const std::int32_t counts : {-1, 0, 1, 1 << 30, (1 << 30) + 1}) {
    std::string messages;
    FmuInstance inst(fmu, "plant",
                     [&messages](const LogRecord& r) { messages += r.message + "\n"; });
    ASSERT_EQ(inst.enter_initialization(0.0), kFmiOk);
    const std::uint32_t vr = inst.vr("sensors.encoder_counts");
    ASSERT_EQ(inst.set_int32(&vr, 1, &counts, 1), kFmiOk);
    const bool valid = counts >= 0 && counts <= (1 << 30);
    EXPECT_EQ(inst.exit_initialization(), valid ? kFmiOk : kFmiError) << counts;
    if (valid) continue;
    EXPECT_NE(messages.find("parameter sensors.encoder_counts = " + std::to_string(counts) +
                            " is invalid: must be a whole number in [0, 1073741824]"),
              std::string::npos)
        << messages;
  }
}

// The generic slave's refusals, on the plant: each refused call returns Error with a message
// and changes nothing (the run then continues exactly as one that never made those calls).
TEST_P(PlantFmu, RefusedCallsAndCorruptStatesChangeNothing) {
  auto fmu = std::make_shared<const Fmu>(plant_path(GetParam()));
  std::string messages;
  auto a = std::make_unique<FmuInstance>(
      fmu, "plant", [&messages](const LogRecord& r) { messages += r.message + "\n"; });
  EXPECT_EQ(a->do_step(0.0, 1e-3), kFmiError);  // before initialization
  a->check(a->enter_initialization(0.0), "enter_initialization");
  a->check(a->exit_initialization(), "exit_initialization");
  auto b = start(fmu);  // the reference: never refused anything
  const Outputs outputs(*a);
  const PdStep step(*a);
  const Row &q = step.q, &tau = step.tau;
  const double h = PdStep::kH;
  for (int k = 0; k < 20; ++k) step(*a, k), step(*b, k);
  void* state = nullptr;
  a->check(a->get_state(&state), "get_state");
  std::vector<std::uint8_t> bytes;
  a->check(a->serialize_state(state, bytes), "serialize");
  messages.clear();
  EXPECT_EQ(a->do_step(20 * h, 2 * h), kFmiError);  // another step size
  EXPECT_EQ(a->do_step(21 * h, h), kFmiError);      // another time
  const std::vector<double> nan(12, std::nan(""));
  EXPECT_EQ(a->set_float64(tau.vrs.data(), tau.vrs.size(), nan.data(), 12), kFmiError);
  const double one = 1.0;
  EXPECT_EQ(a->set_float64(q.vrs.data(), 1, &one, 1), kFmiError);  // an output
  std::vector<std::uint8_t> corrupt = bytes;
  corrupt[corrupt.size() / 2] ^= 0x10;
  void* bad = nullptr;
  EXPECT_EQ(a->deserialize_state(corrupt, &bad), kFmiError);
  std::vector<std::uint8_t> cut(bytes.begin(), bytes.end() - 8);
  EXPECT_EQ(a->deserialize_state(cut, &bad), kFmiError);
  for (const char* what : {"step size", "not finite", "output", "hash", "truncated"})
    EXPECT_NE(messages.find(what), std::string::npos) << what << " not in:\n" << messages;
  for (int k = 20; k < 60; ++k) {
    step(*a, k), step(*b, k);
    ASSERT_EQ(outputs.read(*a), outputs.read(*b)) << "k " << k;
  }
  a->check(a->free_state(&state), "free_state");
}

INSTANTIATE_TEST_SUITE_P(Fmi, PlantFmu, ::testing::Values(2, 3),
                         [](const auto& info) { return "Fmi" + std::to_string(info.param); });

}  // namespace
}  // namespace footfall::fmu
