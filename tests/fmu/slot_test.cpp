// The estimator slot (footfall/fmu/slot_estimator.hpp): its name mapping accepts footfall's
// own FMUs (and then gives FmuEstimator's contact estimates bit for bit, a check of the
// mapping against a path that already works) and the pass-through test FMUs (whose estimate
// must equal the schedule it was given, delayed by its lag_samples parameter); it refuses a
// missing required output, an input the slot does not offer, wrong types and sizes, and bad
// parameter names or values, each with an error naming the variable.
#include <gtest/gtest.h>
#include <zip.h>

#include <algorithm>
#include <limits>
#include <string>

#include "fmu_test_util.hpp"
#include "footfall/fmu/slot_estimator.hpp"

namespace footfall::fmu {
namespace {

constexpr double kDt = 1e-3;

const char* passthrough_path(int version) {
  return version == 2 ? FOOTFALL_PASSTHROUGH_FMU2 : FOOTFALL_PASSTHROUGH_FMU3;
}

using test::fmi3_description;

const std::string kSHat3 =
    "<Boolean name=\"s_hat\" valueReference=\"2\" causality=\"output\" "
    "variability=\"discrete\"><Dimension start=\"4\"/></Boolean>";
const std::string kSPhi3 =
    "<Boolean name=\"s_phi\" valueReference=\"1\" causality=\"input\" "
    "variability=\"discrete\"><Dimension start=\"4\"/></Boolean>";

// The FmuError message of connect_slot (empty: connected).
std::string refusal(const ModelDescription& md, const std::vector<SlotParameter>& p = {}) {
  return test::slot_refusal(md, estimator_slot(), p);
}

using test::number;

std::vector<std::string> zip_entries(const std::string& path) {
  int err = 0;
  zip_t* z = zip_open(path.c_str(), ZIP_RDONLY, &err);
  std::vector<std::string> names;
  if (z == nullptr) return names;
  const zip_int64_t n = zip_get_num_entries(z, 0);
  for (zip_int64_t i = 0; i < n; ++i) names.emplace_back(zip_get_name(z, i, 0));
  zip_discard(z);
  return names;
}

// The test FMUs as the standards lay them out, read with libzip (not the importer): the
// modelDescription.xml at the root, the binary at binaries/<platform>/<modelIdentifier>.so
// (FMI 2.0.x section 2.3: linux64; FMI 3.0 section 2.5.1.4: x86_64-linux), and the binary
// exports the standard's functions (dlsym on the unpacked copy).
TEST(PassthroughFmu, ArchiveLayoutFollowsTheStandards) {
  for (const int version : {2, 3}) {
    const std::vector<std::string> entries = zip_entries(passthrough_path(version));
    const std::string id = "passthrough_contact_fmi" + std::to_string(version);
    const std::string bin =
        std::string("binaries/") + (version == 2 ? "linux64/" : "x86_64-linux/") + id + ".so";
    EXPECT_NE(std::find(entries.begin(), entries.end(), "modelDescription.xml"), entries.end());
    EXPECT_NE(std::find(entries.begin(), entries.end(), bin), entries.end()) << bin;
    const Fmu fmu(passthrough_path(version));
    EXPECT_EQ(fmu.description().model_identifier, id);
    EXPECT_EQ(fmu.description().fmi_version, version);
    for (const char* f :
         version == 2 ? std::vector<const char*>{"fmi2GetTypesPlatform", "fmi2Instantiate",
                                                 "fmi2DoStep", "fmi2GetRealOutputDerivatives"}
                      : std::vector<const char*>{"fmi3GetVersion", "fmi3InstantiateCoSimulation",
                                                 "fmi3DoStep", "fmi3GetUInt64",
                                                 "fmi3InstantiateModelExchange"})
      EXPECT_NE(fmu.symbol(f), nullptr) << f;
  }
}

TEST(SlotConnection, FootfallsOwnFmusFitTheSlot) {
  for (const int version : {2, 3}) {
    const Fmu fmu(test::fmu_path(version));
    const SlotConnection c = connect_slot(fmu.description());
    for (const SlotPort& p : slot_inputs())
      EXPECT_TRUE(c.takes(p.name)) << version << " " << p.name;
    // 9 Float64 ports = 56 values, s_phi 4 values; FMI 2 one vr per value, FMI 3 one per port.
    EXPECT_EQ(c.in_f64_index.size(), std::size_t{kSlotFloat64Inputs});
    EXPECT_EQ(c.in_bool_index.size(), 4u);
    EXPECT_EQ(c.in_f64_vrs.size(), version == 2 ? 56u : 9u);
    for (std::size_t o = 0; o < c.outputs.size(); ++o)
      EXPECT_TRUE(c.outputs[o].present) << version << " " << slot_outputs()[o].name;
  }
}

TEST(SlotConnection, PassthroughFmusTakeOnlyTheSchedule) {
  for (const int version : {2, 3}) {
    const Fmu fmu(passthrough_path(version));
    const SlotConnection c = connect_slot(fmu.description());
    EXPECT_TRUE(c.takes("s_phi"));
    EXPECT_FALSE(c.takes("q_joint"));
    EXPECT_TRUE(c.in_f64_vrs.empty());
    EXPECT_EQ(c.in_bool_index, (std::vector<int>{0, 1, 2, 3}));
    EXPECT_TRUE(c.outputs[static_cast<int>(SlotOutput::kSHat)].present);
    EXPECT_FALSE(c.outputs[static_cast<int>(SlotOutput::kPContact)].present);
  }
}

TEST(SlotConnection, MissingRequiredOutputIsNamed) {
  const std::string why = refusal(fmi3_description(kSPhi3));
  EXPECT_NE(why.find("no output 's_hat'"), std::string::npos) << why;
  EXPECT_NE(why.find("requires"), std::string::npos) << why;
  // An s_hat that is not an output does not count.
  const std::string local = refusal(fmi3_description(
      "<Boolean name=\"s_hat\" valueReference=\"2\" causality=\"local\"><Dimension start=\"4\"/>"
      "</Boolean>"));
  EXPECT_NE(local.find("no output 's_hat'"), std::string::npos) << local;
}

TEST(SlotConnection, UnknownInputIsNamed) {
  const std::string why = refusal(fmi3_description(
      kSHat3 + "<Float64 name=\"lidar_range\" valueReference=\"5\" causality=\"input\"/>"));
  EXPECT_NE(why.find("FMU input 'lidar_range' is not a signal the estimator slot offers"),
            std::string::npos)
      << why;
  EXPECT_NE(why.find("s_phi (Boolean[4])"), std::string::npos) << why;  // lists the offer
}

TEST(SlotConnection, WrongTypesAndSizesAreNamed) {
  const std::string type = refusal(
      fmi3_description(kSHat3 + "<Float64 name=\"s_phi\" valueReference=\"1\" causality=\"input\">"
                                "<Dimension start=\"4\"/></Float64>"));
  EXPECT_NE(type.find("FMU input 's_phi' is Float64, the slot offers s_phi (Boolean[4])"),
            std::string::npos)
      << type;
  const std::string size =
      refusal(fmi3_description(kSHat3 +
                               "<Float64 name=\"q_joint\" valueReference=\"1\" causality=\"input\">"
                               "<Dimension start=\"3\"/></Float64>"));
  EXPECT_NE(size.find("FMU input 'q_joint' has 3 element(s)"), std::string::npos) << size;
  const std::string element = refusal(fmi3_description(
      kSHat3 + "<Float64 name=\"phi[4]\" valueReference=\"1\" causality=\"input\"/>"));
  EXPECT_NE(element.find("FMU input 'phi[4]': no such element"), std::string::npos) << element;
  const std::string out_type =
      refusal(fmi3_description("<Float64 name=\"s_hat\" valueReference=\"2\" causality=\"output\">"
                               "<Dimension start=\"4\"/></Float64>"));
  EXPECT_NE(out_type.find("FMU output 's_hat' is Float64"), std::string::npos) << out_type;
  const std::string optional_size =
      refusal(fmi3_description(
          kSHat3 + "<Float64 name=\"p_contact\" valueReference=\"3\" causality=\"output\">"
                   "<Dimension start=\"2\"/></Float64>"));
  EXPECT_NE(optional_size.find("FMU output 'p_contact' has 2 element(s)"), std::string::npos)
      << optional_size;
  // Int32 is accepted for s_hat (nonzero = contact), not for the probabilities.
  EXPECT_EQ(
      refusal(fmi3_description("<Int32 name=\"s_hat\" valueReference=\"2\" causality=\"output\">"
                               "<Dimension start=\"4\"/></Int32>")),
      "");
}

TEST(SlotConnection, Fmi2PortsNeedEveryElement) {
  const Fmu fmu(passthrough_path(2));
  ModelDescription md = fmu.description();
  std::erase_if(md.variables, [](const ModelVariable& v) { return v.name == "s_hat[3]"; });
  const std::string why = refusal(md);
  EXPECT_NE(why.find("FMU output 's_hat' has 3 of 4 elements: element 3 is missing"),
            std::string::npos)
      << why;
}

TEST(SlotConnection, ParametersAreCheckedByNameAndType) {
  const Fmu fmu(passthrough_path(3));
  const ModelDescription& md = fmu.description();
  EXPECT_EQ(refusal(md, {number("lag_samples", 2)}), "");
  const std::string name = refusal(md, {number("threshold", 30)});
  EXPECT_NE(name.find("the FMU has no parameter 'threshold' (its parameters: lag_samples)"),
            std::string::npos)
      << name;
  const std::string not_param = refusal(md, {number("s_hat", 1)});
  EXPECT_NE(not_param.find("'s_hat' is an FMU variable of causality output, not a parameter"),
            std::string::npos)
      << not_param;
  const std::string integer = refusal(md, {number("lag_samples", 2.5)});
  EXPECT_NE(integer.find("FMU parameter 'lag_samples' is Int32: expected an integer"),
            std::string::npos)
      << integer;
  SlotParameter flag;
  flag.name = "lag_samples";
  flag.kind = SlotParameter::Kind::kBoolean;
  const std::string kind = refusal(md, {flag});
  EXPECT_NE(kind.find("FMU parameter 'lag_samples' is Int32: expected a number, got true or false"),
            std::string::npos)
      << kind;
}

// The estimate must be the schedule given, lag_samples points late (passthrough_model.hpp),
// from both FMI versions.
TEST(SlotEstimator, PassthroughEchoesTheScheduleWithItsLag) {
  for (const int version : {2, 3}) {
    for (const int lag : {0, 3}) {
      SlotEstimator est(passthrough_path(version), kDt, {number("lag_samples", lag)});
      const EstimatorOutputsAvailable a = est.outputs_available();
      EXPECT_FALSE(a.p_contact || a.f_hat_W || a.mode || a.status);
      std::vector<std::array<bool, 4>> given;
      int changes = 0;
      for (int k = 0; k < 1000; ++k) {
        const SensorSample s = test::synthetic_sample(k);
        given.push_back(s.s_phi);
        const estimator::EstimatorOutput& out = est.update(k * kDt, s);
        ASSERT_EQ(out.status, estimator::UpdateStatus::kOk);
        const std::array<bool, 4>& expected = given[static_cast<std::size_t>(std::max(k - lag, 0))];
        for (int leg = 0; leg < 4; ++leg) {
          ASSERT_EQ(out.legs[leg].s_hat, expected[leg])
              << "FMI " << version << " lag " << lag << " tick " << k << " leg " << leg;
          ASSERT_TRUE(std::isnan(out.legs[leg].p_contact));  // not available: NaN
        }
        if (k > 0 && given[k] != given[k - 1]) ++changes;
      }
      EXPECT_GE(
          changes,
          4);  // the schedule switched (0.4 s gait period, 1 s): the echo is not of a constant
      EXPECT_EQ(est.output().accepted, 1000u);
    }
  }
}

// An FMU whose binary leaves out the six FMU-state functions (the standard requires them;
// exporters omit them when canGetAndSetFMUState is false, and FMPy then refuses the FMU):
// it loads and runs in the slot; only the state calls fail, naming the missing function.
TEST(SlotEstimator, FmuWithoutStateFunctionsLoadsAndRuns) {
  auto fmu = std::make_shared<const Fmu>(FOOTFALL_PASSTHROUGH_FMU3_NOSTATE);
  ASSERT_FALSE(fmu->description().can_get_and_set_state);
  EXPECT_EQ(fmu->optional_symbol("fmi3GetFMUState"), nullptr);  // really left out
  EXPECT_NE(fmu->optional_symbol("fmi3DoStep"), nullptr);
  SlotEstimator est(fmu, kDt, {});
  for (int k = 0; k < 100; ++k) {
    const SensorSample s = test::synthetic_sample(k);
    const estimator::EstimatorOutput& out = est.update(k * kDt, s);
    ASSERT_EQ(out.status, estimator::UpdateStatus::kOk);
    for (int leg = 0; leg < 4; ++leg) ASSERT_EQ(out.legs[leg].s_hat, s.s_phi[leg]) << k;
  }
  FmuInstance inst(fmu, "state");
  void* state = nullptr;
  EXPECT_EQ(inst.get_state(&state), kFmiError);
  EXPECT_NE(inst.last_error().find("does not export fmi3GetFMUState"), std::string::npos)
      << inst.last_error();
}

// footfall's own FMU through the slot (parameters at their start values, which are
// EstimatorParams' defaults) and through FmuEstimator: the same contact estimates, bit for bit.
TEST(SlotEstimator, FootfallsFmuThroughTheSlotMatchesFmuEstimator) {
  for (const int version : {2, 3}) {
    const estimator::EstimatorParams p;  // the FMU's start values
    FmuEstimator reference(test::fmu_path(version), p);
    SlotEstimator slot(test::fmu_path(version), kDt);
    int transitions = 0;
    for (int k = 0; k < 2000; ++k) {
      const SensorSample s = test::synthetic_sample(k);
      const estimator::EstimatorOutput& a = reference.update(k * kDt, s);
      const estimator::EstimatorOutput& b = slot.update(k * kDt, s);
      ASSERT_EQ(a.status, b.status) << k;
      for (int leg = 0; leg < 4; ++leg) {
        ASSERT_EQ(a.legs[leg].s_hat, b.legs[leg].s_hat) << "FMI " << version << " tick " << k;
        ASSERT_EQ(a.legs[leg].mode, b.legs[leg].mode) << k;
        ASSERT_TRUE(test::bits_equal(a.legs[leg].p_contact, b.legs[leg].p_contact)) << k;
        for (int j = 0; j < 3; ++j)
          ASSERT_TRUE(test::bits_equal(a.legs[leg].f_hat_W(j), b.legs[leg].f_hat_W(j))) << k;
      }
      transitions += a.transitions;
    }
    EXPECT_GT(transitions, 20);  // the sequence moves the estimator
  }
}

TEST(SlotEstimator, ParameterReachesFootfallsFmu) {
  // start_in_stance: the FMU's default (false) gives swing at t = 0, the parameter stance.
  SlotParameter stance;
  stance.name = "start_in_stance";
  stance.kind = SlotParameter::Kind::kBoolean;
  stance.boolean = true;
  SensorSample s = test::synthetic_sample(0);
  std::array<std::array<estimator::LegMode, 4>, 2> modes{};
  for (const bool set : {false, true}) {
    SlotEstimator slot(test::fmu_path(3), kDt,
                       set ? std::vector<SlotParameter>{stance} : std::vector<SlotParameter>{});
    estimator::EstimatorParams p;
    p.fsm.start_in_stance = set;
    FmuEstimator reference(test::fmu_path(3), p);
    const auto& a = reference.update(0.0, s);
    const auto& b = slot.update(0.0, s);
    for (int leg = 0; leg < 4; ++leg) {
      EXPECT_EQ(a.legs[leg].mode, b.legs[leg].mode) << set;
      modes[set ? 1 : 0][leg] = b.legs[leg].mode;
    }
  }
  EXPECT_NE(modes[0], modes[1]);  // the parameter changed the FMU's behaviour
}

TEST(SlotEstimator, NonFiniteSampleIsNotSentAndCounted) {
  SlotEstimator slot(test::fmu_path(3), kDt);
  for (int k = 0; k < 10; ++k) {
    SensorSample s = test::synthetic_sample(k);
    if (k == 5) s.w_B.x() = std::numeric_limits<double>::quiet_NaN();
    const auto& out = slot.update(k * kDt, s);
    EXPECT_EQ(out.status == estimator::UpdateStatus::kRejectedNonFinite, k == 5) << k;
  }
  EXPECT_EQ(slot.output().rejected, 1u);
  EXPECT_EQ(slot.output().accepted, 9u);
}

TEST(SlotEstimator, SampleTimesMustFollowTheStep) {
  SlotEstimator slot(passthrough_path(3), kDt);
  slot.update(0.0, test::synthetic_sample(0));
  EXPECT_THROW(slot.update(2 * kDt, test::synthetic_sample(2)), FmuError);
}

}  // namespace
}  // namespace footfall::fmu
