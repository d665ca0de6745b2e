// The controller slot (footfall/fmu/slot_controller.hpp): the joint PD test FMUs
// (tests/fmu/joint_pd) connect, taking only q_joint and qd_joint; SlotController's torques are
// the PD law tau = kp (q_nom - q) - kd qd of the sample it sent, with the FMU's start values or
// parameters set by name; a non-finite sample is not sent (the FMU keeps the previous one) and
// counted; and the slot refuses an FMU without tau_joint, a tau_joint of another size, an input
// it does not offer and an input of the wrong size, each refusal naming the FMU variable.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "fmu_test_util.hpp"
#include "footfall/fmu/slot_controller.hpp"

namespace footfall::fmu {
namespace {

constexpr double kDt = 1e-3;

const char* joint_pd_path(int version) {
  return version == 2 ? FOOTFALL_JOINT_PD_FMU2 : FOOTFALL_JOINT_PD_FMU3;
}

using test::fmi3_description;

std::string float64(const std::string& name, int vr, const std::string& causality, int n) {
  return "<Float64 name=\"" + name + "\" valueReference=\"" + std::to_string(vr) +
         "\" causality=\"" + causality + "\"><Dimension start=\"" + std::to_string(n) +
         "\"/></Float64>";
}

std::string refusal(const ModelDescription& md) {
  return test::slot_refusal(md, controller_slot());
}

using test::number;

// A sample with distinct joint values (a few degrees around the stand pose, rates of a few
// rad/s) at tick k.
ControllerSlotSample sample(int k) {
  ControllerSlotSample s;
  for (int j = 0; j < 12; ++j) {
    s.q_joint[j] = 0.1 * std::sin(0.37 * j + 0.01 * k) + (j % 3 == 1 ? -0.8 : j % 3 == 2 ? 1.6 : 0);
    s.qd_joint[j] = 2.0 * std::cos(0.53 * j + 0.02 * k);
  }
  return s;
}

TEST(ControllerSlotConnection, JointPdFmusTakeTheJointsAndGiveTheTorques) {
  for (const int version : {2, 3}) {
    const Fmu fmu(joint_pd_path(version));
    const SlotConnection c = connect_slot(fmu.description(), controller_slot(), {});
    EXPECT_TRUE(c.takes("q_joint")) << version;
    EXPECT_TRUE(c.takes("qd_joint")) << version;
    for (const char* other : {"quat_WB", "p_WB", "s_hat", "mode", "s_phi", "v_forward"})
      EXPECT_FALSE(c.takes(other)) << version << " " << other;
    EXPECT_EQ(c.in_f64_index.size(), 24u);
    EXPECT_TRUE(c.in_bool_index.empty());
    EXPECT_TRUE(c.in_i32_index.empty());
    ASSERT_EQ(c.outputs.size(), 1u);
    EXPECT_TRUE(c.outputs[0].present);
    EXPECT_EQ(c.outputs[0].vrs.size(), version == 2 ? 12u : 1u);
  }
}

// The PD law evaluated here, from the sample sent, in the FMU's order of operations: the FMU
// and this test compile the same IEEE expression, so it agrees to the last bit unless the
// compiler contracts one of them into an FMA (not on baseline x86-64); 1e-12 N m allows that.
TEST(SlotController, TorquesAreThePdLawOfTheSampleSent) {
  for (const int version : {2, 3}) {
    for (const bool set : {false, true}) {
      const double kp = set ? 120.5 : 300.0, kd = set ? 3.25 : 8.0;
      const double q_nom[3] = {set ? 0.05 : 0.0, set ? -0.7 : -0.8, set ? 1.4 : 1.6};
      std::vector<SlotParameter> params;
      if (set)
        params = {number("kp", kp), number("kd", kd), number("q_nom_abad", q_nom[0]),
                  number("q_nom_hip", q_nom[1]), number("q_nom_knee", q_nom[2])};
      SlotController ctrl(joint_pd_path(version), kDt, params);
      for (int k = 0; k < 20; ++k) {
        const ControllerSlotSample s = sample(k);
        const SlotController::Torques& tau = ctrl.update(k * kDt, s);
        for (int j = 0; j < 12; ++j)
          ASSERT_NEAR(tau[j], kp * (q_nom[j % 3] - s.q_joint[j]) - kd * s.qd_joint[j], 1e-12)
              << "FMI " << version << " set " << set << " tick " << k << " joint " << j;
      }
      EXPECT_EQ(ctrl.rejected(), 0);
    }
  }
}

TEST(SlotController, NonFiniteSampleIsNotSentAndCounted) {
  SlotController ctrl(joint_pd_path(3), kDt);
  const SlotController::Torques tau0 = ctrl.update(0.0, sample(0));
  ControllerSlotSample bad = sample(1);
  bad.qd_joint[4] = std::numeric_limits<double>::quiet_NaN();
  const SlotController::Torques tau1 = ctrl.update(kDt, bad);
  EXPECT_EQ(ctrl.rejected(), 1);
  EXPECT_TRUE(tau1 == tau0) << "the FMU keeps the previous sample's inputs";
  // A NaN in a port the FMU does not take is not its business.
  ControllerSlotSample other = sample(2);
  other.p_WB.x() = std::numeric_limits<double>::quiet_NaN();
  ctrl.update(2 * kDt, other);
  EXPECT_EQ(ctrl.rejected(), 1);
}

TEST(SlotController, SampleTimesMustFollowTheStep) {
  SlotController ctrl(joint_pd_path(2), kDt);
  ctrl.update(0.0, sample(0));
  EXPECT_THROW(ctrl.update(2 * kDt, sample(2)), FmuError);
}

TEST(ControllerSlotConnection, RefusalsNameThePort) {
  const std::string q = float64("q_joint", 1, "input", 12);
  const std::string none = refusal(fmi3_description(q));
  EXPECT_NE(none.find("the FMU has no output 'tau_joint', which the controller slot requires: "
                      "tau_joint (Float64[12])"),
            std::string::npos)
      << none;
  const std::string size = refusal(fmi3_description(q + float64("tau_joint", 2, "output", 4)));
  EXPECT_NE(size.find("FMU output 'tau_joint' has 4 element(s), the slot reads tau_joint "
                      "(Float64[12])"),
            std::string::npos)
      << size;
  const std::string in_size = refusal(
      fmi3_description(float64("q_joint", 1, "input", 3) + float64("tau_joint", 2, "output", 12)));
  EXPECT_NE(in_size.find("FMU input 'q_joint' has 3 element(s), the slot offers q_joint "
                         "(Float64[12])"),
            std::string::npos)
      << in_size;
  // f_B is an estimator-slot input, not a controller-slot one.
  const std::string unknown = refusal(
      fmi3_description(float64("f_B", 1, "input", 3) + float64("tau_joint", 2, "output", 12)));
  EXPECT_NE(unknown.find("FMU input 'f_B' is not a signal the controller slot offers"),
            std::string::npos)
      << unknown;
  const std::string type = refusal(fmi3_description(
      "<Int32 name=\"tau_joint\" valueReference=\"2\" causality=\"output\"><Dimension "
      "start=\"12\"/></Int32>"));
  EXPECT_NE(type.find("FMU output 'tau_joint' is Int32, the slot reads tau_joint (Float64[12])"),
            std::string::npos)
      << type;
  // SlotController prefixes the FMU's path: the estimator's pass-through FMU has no tau_joint.
  try {
    SlotController ctrl(FOOTFALL_PASSTHROUGH_FMU3, kDt);
    ADD_FAILURE() << "connected";
  } catch (const FmuError& e) {
    const std::string why = e.what();
    EXPECT_NE(why.find(std::string("FMU '") + FOOTFALL_PASSTHROUGH_FMU3 + "': "), std::string::npos)
        << why;
    EXPECT_NE(why.find("no output 'tau_joint'"), std::string::npos) << why;
  }
}

// Every input of the controller slot reaches the FMU's variable of that name. The echo FMU
// (echo/) declares all 14 in another order than the slot's table, with other value references,
// and gives each back as it was set; the sample has a distinct value in every element, so a
// signal sent to the wrong variable or element, or a wrong type mapping, shows. The outside
// fact is the FMU's own modelDescription: the values are read back by its value references.
TEST(SlotController, EveryInputReachesTheVariableOfItsName) {
  SlotController ctrl(FOOTFALL_ECHO_FMU3, kDt);
  ControllerSlotSample s;
  double next = 1.0;
  const auto fill = [&next](auto& v) {
    for (auto& x : v) x = (next += 1.0);
  };
  fill(s.q_joint), fill(s.qd_joint), fill(s.quat_WB), fill(s.w_B), fill(s.p_WB), fill(s.v_WB);
  fill(s.phi);
  s.v_forward = next += 1.0, s.v_lateral = next += 1.0, s.yaw_rate = next += 1.0;
  s.body_height = next += 1.0;
  s.s_hat = {true, false, false, true};
  s.s_phi = {false, true, true, false};
  s.mode = {3, 1, 4, 2};
  (void)ctrl.update(0.0, s);
  FmuInstance& in = ctrl.instance();
  const auto float64 = [&in](const char* name, std::size_t n) {
    const std::uint32_t vr = in.vr(name);
    std::vector<double> v(n);
    EXPECT_EQ(in.get_float64(&vr, 1, v.data(), n), kFmiOk) << name;
    return v;
  };
  const auto same = [](const std::vector<double>& got, const auto& want, const char* name) {
    ASSERT_EQ(got.size(), static_cast<std::size_t>(want.size())) << name;
    for (std::size_t i = 0; i < got.size(); ++i)
      EXPECT_EQ(got[i], want[i]) << name << "[" << i << "]";
  };
  same(float64("q_joint", 12), s.q_joint, "q_joint");
  same(float64("qd_joint", 12), s.qd_joint, "qd_joint");
  same(float64("quat_WB", 4), s.quat_WB, "quat_WB");
  same(float64("w_B", 3), s.w_B, "w_B");
  same(float64("p_WB", 3), s.p_WB, "p_WB");
  same(float64("v_WB", 3), s.v_WB, "v_WB");
  same(float64("phi", 4), s.phi, "phi");
  EXPECT_EQ(float64("v_forward", 1)[0], s.v_forward);
  EXPECT_EQ(float64("v_lateral", 1)[0], s.v_lateral);
  EXPECT_EQ(float64("yaw_rate", 1)[0], s.yaw_rate);
  EXPECT_EQ(float64("body_height", 1)[0], s.body_height);
  for (const char* name : {"s_hat", "s_phi"}) {
    const std::uint32_t vr = in.vr(name);
    bool b[4] = {};
    ASSERT_EQ(in.get_bool(&vr, 1, b, 4), kFmiOk) << name;
    const std::array<bool, 4>& want = std::string(name) == "s_hat" ? s.s_hat : s.s_phi;
    for (int leg = 0; leg < 4; ++leg) EXPECT_EQ(b[leg], want[leg]) << name << "[" << leg << "]";
  }
  const std::uint32_t vr = in.vr("mode");
  std::int32_t mode[4] = {};
  ASSERT_EQ(in.get_int32(&vr, 1, mode, 4), kFmiOk);
  for (int leg = 0; leg < 4; ++leg) EXPECT_EQ(mode[leg], s.mode[leg]) << "mode[" << leg << "]";
}

// A port map (SlotPortMap) connects an FMU whose variables are named otherwise: the slot's
// tau_joint read from the FMU's "torques", q_joint sent to its "q"; each map error named.
TEST(ControllerSlotConnection, PortMapConnectsOtherNames) {
  const ModelDescription md =
      fmi3_description(float64("q", 1, "input", 12) + float64("torques", 2, "output", 12));
  EXPECT_NE(refusal(md).find("FMU input 'q' is not a signal the controller slot offers"),
            std::string::npos);
  const SlotPortMap ports = {{"tau_joint", "torques"}, {"q_joint", "q"}};
  const SlotConnection c = connect_slot(md, controller_slot(), {}, ports);
  const auto tau = static_cast<std::size_t>(ControllerSlotOutput::kTauJoint);
  ASSERT_TRUE(c.outputs[tau].present);
  EXPECT_EQ(c.outputs[tau].vrs, std::vector<std::uint32_t>{2});
  EXPECT_EQ(c.in_f64_vrs, std::vector<std::uint32_t>{1});
  EXPECT_TRUE(c.takes("q_joint"));
  EXPECT_FALSE(c.takes("qd_joint"));
  const auto map_refusal = [&md](const SlotPortMap& m) {
    try {
      connect_slot(md, controller_slot(), {}, m);
    } catch (const FmuError& e) {
      return std::string(e.what());
    }
    return std::string("connected");
  };
  EXPECT_EQ(map_refusal({{"torque", "torques"}}).rfind("port map: 'torque' is not a port of the controller slot", 0), 0u);
  EXPECT_EQ(map_refusal({{"tau_joint", "torques"}, {"tau_joint", "q"}}),
            "port map: 'tau_joint' is mapped twice");
  EXPECT_EQ(map_refusal({{"tau_joint", "torques"}, {"q_joint", "torques"}}),
            "port map: 'tau_joint' and 'q_joint' both map to the FMU's 'torques'");
  EXPECT_EQ(map_refusal({{"tau_joint", "torques[0]"}}),
            "port map: 'tau_joint' must name a whole FMU variable, got 'torques[0]'");
  // A mapped output the FMU lacks: named by the FMU's name and the slot's port.
  EXPECT_NE(map_refusal({{"tau_joint", "tau"}, {"q_joint", "q"}})
                .find("the FMU has no output 'tau' (the slot's tau_joint), which the controller "
                      "slot requires"),
            std::string::npos);
}

// End to end through the echo FMU: with p_WB and v_WB swapped by the map, the sample's p_WB
// reaches the FMU's v_WB variable and v_WB its p_WB (read back by the FMU's value references).
TEST(SlotController, PortMapSendsEachPortToItsMappedVariable) {
  SlotController ctrl(FOOTFALL_ECHO_FMU3, kDt, {}, {}, {{"p_WB", "v_WB"}, {"v_WB", "p_WB"}});
  ControllerSlotSample s;
  s.p_WB = {1.5, 2.5, 3.5};
  s.v_WB = {-4.0, -5.0, -6.0};
  (void)ctrl.update(0.0, s);
  FmuInstance& in = ctrl.instance();
  for (const auto& [name, want] : {std::pair{"v_WB", s.p_WB}, std::pair{"p_WB", s.v_WB}}) {
    const std::uint32_t vr = in.vr(name);
    double v[3] = {};
    ASSERT_EQ(in.get_float64(&vr, 1, v, 3), kFmiOk) << name;
    for (int i = 0; i < 3; ++i) EXPECT_EQ(v[i], want[i]) << name << "[" << i << "]";
  }
}

}  // namespace
}  // namespace footfall::fmu
