// Bad calls never crash and are answered with the expected status and a log message naming
// the problem (captured through the importer's logger callback): calls in the wrong mode,
// NULL pointers, unknown value references, wrong types, NaN / inf, wrong step size or time,
// calls after terminate, double free, bad parameters, a wrong token. Both FMI versions.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>

#include "fmu_test_util.hpp"
#include "footfall/fmu/footfall_fmi2.h"
#include "footfall/fmu/footfall_fmi3.h"
#include "footfall/fmu/variables.hpp"

namespace footfall::fmu {
namespace {

constexpr double kDt = 1e-3;

// A raw FMI 2 logger for the direct C calls (env = the LogCapture).
void raw_fmi2_logger(fmi2ComponentEnvironment env, fmi2String, fmi2Status st, fmi2String cat,
                     fmi2String msg, ...) {
  va_list ap;
  va_start(ap, msg);
  char buf[1024];
  std::vsnprintf(buf, sizeof buf, msg, ap);
  va_end(ap);
  static_cast<test::LogCapture*>(env)->handler()(LogRecord{static_cast<int>(st), cat, buf});
}

class Misuse : public ::testing::TestWithParam<int> {
 protected:
  void SetUp() override {
    fmu_ = std::make_shared<const Fmu>(test::fmu_path(GetParam()));
    inst_ = std::make_unique<FmuInstance>(fmu_, "misuse", log_.handler());
  }
  int version() const { return GetParam(); }
  // vr of a row (FMI 3) or of its first element (FMI 2).
  std::uint32_t vr(const std::string& row) const {
    const ModelDescription& md = fmu_->description();
    if (md.find(row) != nullptr) return md.variable(row).vr;
    return md.variable(row + "[0]").vr;
  }
  // Number of values one vr of this row addresses.
  std::size_t n(const std::string& /*row*/, std::size_t elements) const {
    return version() == 2 ? 1 : elements;
  }
  void initialize() {
    ASSERT_EQ(inst_->enter_initialization(0.0), kFmiOk) << log_.all();
    ASSERT_EQ(inst_->exit_initialization(), kFmiOk) << log_.all();
  }
  // Expects status and a logged message containing `text` with that status.
  void expect(int status, int expected, const std::string& text) {
    EXPECT_EQ(status, expected) << log_.all();
    EXPECT_TRUE(log_.contains(text, expected >= kFmiError ? kFmiError : -1))
        << "expected a message containing '" << text << "', got:\n"
        << log_.all();
    log_.clear();
  }

  test::LogCapture log_;
  std::shared_ptr<const Fmu> fmu_;
  std::unique_ptr<FmuInstance> inst_;
};

TEST_P(Misuse, DoStepBeforeInitialization) {
  expect(inst_->do_step(0.0, kDt), kFmiError, "not allowed in mode Instantiated");
  ASSERT_EQ(inst_->enter_initialization(0.0), kFmiOk);
  expect(inst_->do_step(0.0, kDt), kFmiError, "not allowed in mode InitializationMode");
}

TEST_P(Misuse, GetBeforeInitializationAndExitTwice) {
  double v = 0;
  const std::uint32_t r = vr("p_contact");
  std::vector<double> out(4);
  expect(inst_->get_float64(&r, 1, out.data(), n("p_contact", 4)), kFmiError,
         "not allowed in mode Instantiated");
  expect(inst_->exit_initialization(), kFmiError, "not allowed in mode Instantiated");
  initialize();
  expect(inst_->exit_initialization(), kFmiError, "not allowed in mode StepMode");
  expect(inst_->enter_initialization(0.0), kFmiError, "not allowed in mode StepMode");
  (void)v;
}

TEST_P(Misuse, UnknownValueReference) {
  initialize();
  const std::uint32_t bad = 99999;
  double v = 0;
  expect(inst_->get_float64(&bad, 1, &v, 1), kFmiError, "unknown value reference 99999");
  expect(inst_->set_float64(&bad, 1, &v, 1), kFmiError, "unknown value reference 99999");
  if (version() == 3) {
    // An FMI 2 element vr is not an FMI 3 variable.
    const std::uint32_t elem = vr("q_joint") + 1;
    expect(inst_->get_float64(&elem, 1, &v, 1), kFmiError, "unknown value reference 101");
  }
}

TEST_P(Misuse, WrongType) {
  initialize();
  const std::uint32_t q = vr("q_joint");
  std::int32_t i[12];
  expect(inst_->get_int32(&q, 1, i, n("q_joint", 12)), kFmiError,
         "is of type Float64, not Int32");
  bool b[12] = {};
  expect(inst_->set_bool(&q, 1, b, n("q_joint", 12)), kFmiError,
         "is of type Float64, not Boolean");
  const std::uint32_t mode = vr("mode");
  double d[4];
  expect(inst_->get_float64(&mode, 1, d, n("mode", 4)), kFmiError, "is of type Int32, not Float64");
  const char* s = nullptr;
  expect(inst_->get_string(&mode, 1, &s, 1), kFmiError, "is of type Int32, not String");
}

TEST_P(Misuse, NanAndInfInputsAreRefusedAndNotStored) {
  initialize();
  const std::uint32_t q = vr("q_joint");
  std::vector<double> values(12, 0.1);
  values[0] = std::numeric_limits<double>::quiet_NaN();
  expect(inst_->set_float64(&q, 1, values.data(), n("q_joint", 12)), kFmiError,
         "'q_joint[0]' = nan is not finite");
  values[0] = std::numeric_limits<double>::infinity();
  expect(inst_->set_float64(&q, 1, values.data(), n("q_joint", 12)), kFmiError,
         "is not finite");
  std::vector<double> back(12, -1.0);
  ASSERT_EQ(inst_->get_float64(&q, 1, back.data(), n("q_joint", 12)), kFmiOk);
  EXPECT_EQ(back[0], 0.0);  // the start value: nothing was stored
  // Parameters too.
  const std::uint32_t c = vr("cutoff_hz");
  inst_->reset();
  const double nan = std::nan("");
  expect(inst_->set_float64(&c, 1, &nan, 1), kFmiError, "'cutoff_hz' = nan is not finite");
}

TEST_P(Misuse, NullPointers) {
  initialize();
  double v[12];
  expect(inst_->get_float64(nullptr, 1, v, 1), kFmiError, "valueReferences is NULL");
  const std::uint32_t q = vr("q_joint");
  expect(inst_->set_float64(&q, 1, nullptr, n("q_joint", 12)), kFmiError, "values is NULL");
  expect(inst_->get_state(nullptr), kFmiError, "FMUState pointer is NULL");
  expect(inst_->set_state(nullptr), kFmiError, "FMUState is NULL or not a state of this instance");
  // A NULL instance handle: the raw C function returns Error without crashing.
  if (version() == 2) {
    auto* step = reinterpret_cast<fmi2DoStepTYPE*>(fmu_->symbol("fmi2DoStep"));
    EXPECT_EQ(step(nullptr, 0.0, kDt, fmi2True), fmi2Error);
    auto* get = reinterpret_cast<fmi2GetRealTYPE*>(fmu_->symbol("fmi2GetReal"));
    EXPECT_EQ(get(nullptr, &q, 1, v), fmi2Error);
    auto* free_inst = reinterpret_cast<fmi2FreeInstanceTYPE*>(fmu_->symbol("fmi2FreeInstance"));
    free_inst(nullptr);
  } else {
    auto* step = reinterpret_cast<fmi3DoStepTYPE*>(fmu_->symbol("fmi3DoStep"));
    bool a, b, c;
    double d;
    EXPECT_EQ(step(nullptr, 0.0, kDt, true, &a, &b, &c, &d), fmi3Error);
    EXPECT_EQ(step(inst_->handle(), 0.0, kDt, true, nullptr, &b, &c, &d), fmi3Error);
    EXPECT_TRUE(log_.contains("is NULL", kFmiError));
    auto* free_inst = reinterpret_cast<fmi3FreeInstanceTYPE*>(fmu_->symbol("fmi3FreeInstance"));
    free_inst(nullptr);
  }
}

TEST_P(Misuse, SetOutputsAndFixedParametersAfterInitialization) {
  initialize();
  const std::uint32_t out = vr("p_contact");
  std::vector<double> v(4, 0.5);
  expect(inst_->set_float64(&out, 1, v.data(), n("p_contact", 4)), kFmiError,
         "is output and cannot be set");
  const std::uint32_t t = vr("time");
  expect(inst_->set_float64(&t, 1, v.data(), 1), kFmiError, "is independent and cannot be set");
  const std::uint32_t c = vr("cutoff_hz");
  const double f = 10.0;
  expect(inst_->set_float64(&c, 1, &f, 1), kFmiError,
         "parameter 'cutoff_hz' has variability fixed");
}

// The slave keeps a validated plan of the last reference list per call kind and type, so
// an importer passing the same list every tick skips re-validation. The plan must follow the
// list's content (not its address), and what depends on the mode (parameters are fixed after
// initialization) must be checked at every call, also on a cached list.
TEST_P(Misuse, ACachedReferenceListIsCheckedAgainstItsContentAndTheMode) {
  const std::uint32_t c = vr("cutoff_hz");
  const double f = 12.0;
  ASSERT_EQ(inst_->set_float64(&c, 1, &f, 1), kFmiOk) << log_.all();  // cached, Instantiated
  initialize();
  expect(inst_->set_float64(&c, 1, &f, 1), kFmiError,
         "parameter 'cutoff_hz' has variability fixed");
  // Two rows of 12 Float64 inputs set to different values, read back through ONE array whose
  // content is rewritten in place between the calls.
  const auto refs = [&](const std::string& row) {
    std::vector<std::uint32_t> r;
    for (std::uint32_t i = 0; i < (version() == 2 ? 12u : 1u); ++i) r.push_back(vr(row) + i);
    return r;
  };
  const std::vector<double> q(12, 0.25), qd(12, -0.5);
  std::vector<std::uint32_t> list = refs("q_joint");
  ASSERT_EQ(inst_->set_float64(list.data(), list.size(), q.data(), 12), kFmiOk) << log_.all();
  const std::vector<std::uint32_t> qd_refs = refs("qd_joint");
  ASSERT_EQ(inst_->set_float64(qd_refs.data(), qd_refs.size(), qd.data(), 12), kFmiOk);
  std::vector<double> back(12, 0.0);
  ASSERT_EQ(inst_->get_float64(list.data(), list.size(), back.data(), 12), kFmiOk);
  EXPECT_EQ(back, q);
  list = qd_refs;  // same size, same address (no reallocation), other variables
  ASSERT_EQ(inst_->get_float64(list.data(), list.size(), back.data(), 12), kFmiOk);
  EXPECT_EQ(back, qd);
  // The cached list with one reference made unknown, and (FMI 3: nValues is an argument)
  // with a wrong count.
  list.back() = 99999;
  expect(inst_->get_float64(list.data(), list.size(), back.data(), 12), kFmiError,
         "unknown value reference 99999");
  list = qd_refs;
  ASSERT_EQ(inst_->get_float64(list.data(), list.size(), back.data(), 12), kFmiOk);
  if (version() == 3) {
    expect(inst_->get_float64(list.data(), list.size(), back.data(), 11), kFmiError,
           "nValues = 11 but the value references address 12 values");
  }
}

TEST_P(Misuse, WrongStepSizeAndWrongTime) {
  initialize();
  expect(inst_->do_step(0.0, 2e-3), kFmiError,
         "fixed communication step equal to its parameter sample_period = 0.001");
  expect(inst_->do_step(0.5, kDt), kFmiError, "is not the FMU's current time 0 s");
  EXPECT_EQ(inst_->do_step(0.0, kDt), kFmiOk) << log_.all();
  EXPECT_EQ(inst_->do_step(kDt, kDt), kFmiOk) << log_.all();
}

TEST_P(Misuse, CallsAfterTerminate) {
  initialize();
  ASSERT_EQ(inst_->terminate(), kFmiOk);
  expect(inst_->do_step(0.0, kDt), kFmiError, "not allowed in mode Terminated");
  expect(inst_->terminate(), kFmiError, "not allowed in mode Terminated");
  const std::uint32_t q = vr("q_joint");
  std::vector<double> v(12, 0.0);
  expect(inst_->set_float64(&q, 1, v.data(), n("q_joint", 12)), kFmiError,
         "not allowed in mode Terminated");
  // Outputs can still be read, and reset starts over.
  const std::uint32_t p = vr("p_contact");
  EXPECT_EQ(inst_->get_float64(&p, 1, v.data(), n("p_contact", 4)), kFmiOk);
  EXPECT_EQ(inst_->reset(), kFmiOk);
  initialize();
  EXPECT_EQ(inst_->do_step(0.0, kDt), kFmiOk);
}

TEST_P(Misuse, DoubleFreeAndCallsOnAFreedInstance) {
  initialize();
  inst_->free_instance();
  inst_->free_instance();  // double free
  EXPECT_TRUE(log_.contains("FreeInstance: the instance was already freed", kFmiError))
      << log_.all();
  log_.clear();
  expect(inst_->do_step(0.0, kDt), kFmiError, "DoStep: the instance was already freed");
}

TEST_P(Misuse, BadParametersFailInitializationWithTheirName) {
  const std::uint32_t c = vr("cutoff_hz");
  const double bad = -1.0;
  ASSERT_EQ(inst_->set_float64(&c, 1, &bad, 1), kFmiOk);
  ASSERT_EQ(inst_->enter_initialization(0.0), kFmiOk);
  expect(inst_->exit_initialization(), kFmiError, "cutoff");
  // Fix it in initialization mode and retry.
  const double good = 15.0;
  ASSERT_EQ(inst_->set_float64(&c, 1, &good, 1), kFmiOk);
  EXPECT_EQ(inst_->exit_initialization(), kFmiOk) << log_.all();

  auto other = std::make_unique<FmuInstance>(fmu_, "bad_kind", log_.handler());
  const std::uint32_t k = vr("observer");
  const std::int32_t kind = 7;
  ASSERT_EQ(other->set_int32(&k, 1, &kind, 1), kFmiOk);
  ASSERT_EQ(other->enter_initialization(0.0), kFmiOk);
  expect(other->exit_initialization(), kFmiError, "parameter observer = 7 is invalid: must be 0 (continuous), 1 (discrete) or 2 (integral)");
}

TEST_P(Misuse, BadUrdfParameter) {
  const std::uint32_t u = vr("urdf");
  for (const char* name : {"missing.urdf", "../../etc/passwd", "/etc/passwd"}) {
    auto inst = std::make_unique<FmuInstance>(fmu_, "urdf", log_.handler());
    ASSERT_EQ(inst->set_string(&u, 1, &name, 1), kFmiOk);
    ASSERT_EQ(inst->enter_initialization(0.0), kFmiOk);
    EXPECT_EQ(inst->exit_initialization(), kFmiError) << name;
    EXPECT_TRUE(log_.contains("cannot initialize the estimator", kFmiError)) << log_.all();
    log_.clear();
  }
  const char* null_str = nullptr;
  expect(inst_->set_string(&u, 1, &null_str, 1), kFmiError, "string value is NULL");
}

// The leg map and foot radius of the estimator FMU's robot (as the plant FMU's): bad grammar,
// a foot the URDF does not have, and a radius outside (0, 1] m are refused naming the
// parameter.
TEST_P(Misuse, BadLegMapIsRefusedByName) {
  const std::uint32_t l = vr("robot.legs"), r = vr("robot.default_foot_radius");
  for (const auto& [legs, needle] : std::vector<std::pair<const char*, std::string>>{
           {"XX=a", "parameter robot.legs: unknown leg 'XX'"}, {"FR=no_such_link", "no_such_link"}}) {
    auto inst = std::make_unique<FmuInstance>(fmu_, "legs", log_.handler());
    ASSERT_EQ(inst->set_string(&l, 1, &legs, 1), kFmiOk);
    ASSERT_EQ(inst->enter_initialization(0.0), kFmiOk);
    EXPECT_EQ(inst->exit_initialization(), kFmiError) << legs;
    EXPECT_TRUE(log_.contains(needle, kFmiError)) << log_.all();
    log_.clear();
  }
  auto inst = std::make_unique<FmuInstance>(fmu_, "radius", log_.handler());
  const double zero = 0.0;
  ASSERT_EQ(inst->set_float64(&r, 1, &zero, 1), kFmiOk);
  ASSERT_EQ(inst->enter_initialization(0.0), kFmiOk);
  EXPECT_EQ(inst->exit_initialization(), kFmiError);
  EXPECT_TRUE(log_.contains("parameter robot.default_foot_radius = 0 is invalid: must be in (0, 1]", kFmiError))
      << log_.all();
}

// A robot with joints outside the legs (the arm test robot) is refused at initialization: the
// FMU's joint inputs are the legs' 12, so the arm's angles, rates and torques have no input.
TEST_P(Misuse, RobotWithAnArmIsRefusedNamingTheJoint) {
  const std::uint32_t u = vr("urdf");
  const std::filesystem::path res(fmu_->resources_dir());
  const std::filesystem::path copy = res / "arm.urdf";
  std::filesystem::copy_file(
      std::filesystem::path(FOOTFALL_SOURCE_DIR) / "tests/model/urdf/arm_on_trunk_14kg.urdf", copy,
      std::filesystem::copy_options::overwrite_existing);
  const char* name = "arm.urdf";
  auto inst = std::make_unique<FmuInstance>(fmu_, "arm", log_.handler());
  ASSERT_EQ(inst->set_string(&u, 1, &name, 1), kFmiOk);
  ASSERT_EQ(inst->enter_initialization(0.0), kFmiOk);
  EXPECT_EQ(inst->exit_initialization(), kFmiError);
  EXPECT_TRUE(log_.contains("6 revolute joints outside the legs", kFmiError)) << log_.all();
  EXPECT_TRUE(log_.contains("the FMU has 12 joint inputs", kFmiError)) << log_.all();
  std::filesystem::remove(copy);
}

// The parsed robot is shared between instances only while the file's contents are the same:
// every initialization reads the URDF again (a changed file is parsed again, a broken one
// fails even after a good parse of the same name).
TEST_P(Misuse, UrdfIsReadAgainOnEveryInitialization) {
  const std::uint32_t u = vr("urdf");
  const std::filesystem::path res(fmu_->resources_dir());
  const std::filesystem::path copy = res / "copy.urdf";
  const char* name = "copy.urdf";
  const auto init_with_copy = [&] {
    auto inst = std::make_unique<FmuInstance>(fmu_, "copy", log_.handler());
    EXPECT_EQ(inst->set_string(&u, 1, &name, 1), kFmiOk);
    EXPECT_EQ(inst->enter_initialization(0.0), kFmiOk);
    return inst->exit_initialization();
  };
  std::filesystem::copy_file(res / "cheetah3.urdf", copy);
  EXPECT_EQ(init_with_copy(), kFmiOk) << log_.all();
  EXPECT_EQ(init_with_copy(), kFmiOk) << log_.all();  // (the cached parse)
  {
    std::ofstream f(copy, std::ios::trunc);
    f << "<robot name=\"broken\"><link name=\"a\"/>";  // malformed XML
  }
  EXPECT_EQ(init_with_copy(), kFmiError);
  EXPECT_TRUE(log_.contains("cannot initialize the estimator", kFmiError)) << log_.all();
  log_.clear();
  std::filesystem::remove(copy);
  EXPECT_EQ(init_with_copy(), kFmiError);
  log_.clear();
  std::filesystem::copy_file(res / "cheetah3.urdf", copy);
  EXPECT_EQ(init_with_copy(), kFmiOk) << log_.all();
  std::filesystem::remove(copy);
}

TEST_P(Misuse, RefusedSampleIsAWarningAndTheRunContinues) {
  initialize();
  ASSERT_EQ(inst_->do_step(0.0, kDt), kFmiOk);  // commits the good sample at t = 0
  // Inputs set at t = 0.001 are the sample at 0.001 (FMI co-simulation model).
  const std::uint32_t qv = vr("quat_WB");
  std::vector<double> zero(4, 0.0);
  if (version() == 2) {
    std::vector<std::uint32_t> vrs = {qv, qv + 1, qv + 2, qv + 3};
    ASSERT_EQ(inst_->set_float64(vrs.data(), 4, zero.data(), 4), kFmiOk);
  } else {
    ASSERT_EQ(inst_->set_float64(&qv, 1, zero.data(), 4), kFmiOk);
  }
  expect(inst_->do_step(kDt, kDt), kFmiWarning, "the estimator refused the sample at t = 0.001");
  const std::uint32_t st = vr("estimator_status");
  std::int32_t status = -1;
  ASSERT_EQ(inst_->get_int32(&st, 1, &status, 1), kFmiOk);
  EXPECT_EQ(status, 1);
  std::vector<double> one = {1, 0, 0, 0};
  if (version() == 2) {
    std::vector<std::uint32_t> vrs = {qv, qv + 1, qv + 2, qv + 3};
    ASSERT_EQ(inst_->set_float64(vrs.data(), 4, one.data(), 4), kFmiOk);
  } else {
    ASSERT_EQ(inst_->set_float64(&qv, 1, one.data(), 4), kFmiOk);
  }
  EXPECT_EQ(inst_->do_step(2 * kDt, kDt), kFmiOk) << log_.all();
  ASSERT_EQ(inst_->get_int32(&st, 1, &status, 1), kFmiOk);
  EXPECT_EQ(status, 0);
}

TEST_P(Misuse, StateHandles) {
  initialize();
  void* s = nullptr;
  ASSERT_EQ(inst_->get_state(&s), kFmiOk);
  ASSERT_EQ(inst_->free_state(&s), kFmiOk);
  EXPECT_EQ(s, nullptr);
  void* stale = &s;  // not a state of this instance
  expect(inst_->free_state(&stale), kFmiError, "not a state of this instance");
  expect(inst_->set_state(stale), kFmiError, "not a state of this instance");
  std::vector<std::uint8_t> junk(40, 7);
  void* d = nullptr;
  expect(inst_->deserialize_state(junk, &d), kFmiError, "not a footfall FMU state");
  // A truncated real state is refused at DeSerializeFMUState (the whole buffer is checked
  // there; state_test.cpp tries every length), and the instance is unchanged.
  void* good = nullptr;
  ASSERT_EQ(inst_->get_state(&good), kFmiOk);
  std::vector<std::uint8_t> bytes;
  ASSERT_EQ(inst_->serialize_state(good, bytes), kFmiOk);
  bytes.resize(bytes.size() - 9);
  void* cut = nullptr;
  expect(inst_->deserialize_state(bytes, &cut), kFmiError, "truncated");
  EXPECT_EQ(cut, nullptr);
  EXPECT_EQ(inst_->do_step(0.0, kDt), kFmiOk) << log_.all();
  inst_->free_state(&good);
}

TEST_P(Misuse, WrongTokenAndUnsupportedFunctions) {
  if (version() == 2) {
    auto* inst = reinterpret_cast<fmi2InstantiateTYPE*>(fmu_->symbol("fmi2Instantiate"));
    fmi2CallbackFunctions cb{&raw_fmi2_logger, nullptr, nullptr, nullptr, &log_};
    EXPECT_EQ(inst("x", fmi2CoSimulation, "{wrong}", "", &cb, fmi2False, fmi2False), nullptr);
    EXPECT_TRUE(log_.contains("fmuGUID '{wrong}' does not match", kFmiError)) << log_.all();
    EXPECT_EQ(inst("x", fmi2ModelExchange, instantiation_token().c_str(), "", &cb, fmi2False,
                   fmi2False),
              nullptr);
    EXPECT_TRUE(log_.contains("co-simulation only", kFmiError));
    EXPECT_EQ(inst("x", fmi2CoSimulation, instantiation_token().c_str(), "", nullptr, fmi2False,
                   fmi2False),
              nullptr);
    auto* cancel = reinterpret_cast<fmi2CancelStepTYPE*>(fmu_->symbol("fmi2CancelStep"));
    EXPECT_EQ(cancel(inst_->handle()), fmi2Error);
  } else {
    auto* inst =
        reinterpret_cast<fmi3InstantiateCoSimulationTYPE*>(fmu_->symbol("fmi3InstantiateCoSimulation"));
    static test::LogCapture* capture = nullptr;
    capture = &log_;
    const fmi3LogMessageCallback cb = [](fmi3InstanceEnvironment, fmi3Status st, fmi3String cat,
                                         fmi3String msg) {
      capture->handler()(LogRecord{static_cast<int>(st), cat, msg});
    };
    EXPECT_EQ(inst("x", "{wrong}", "", false, false, false, false, nullptr, 0, nullptr, cb, nullptr),
              nullptr);
    EXPECT_TRUE(log_.contains("instantiationToken '{wrong}' does not match", kFmiError));
    EXPECT_EQ(inst("x", instantiation_token().c_str(), "", false, false, true, false, nullptr, 0,
                   nullptr, cb, nullptr),
              nullptr);
    EXPECT_TRUE(log_.contains("eventModeUsed", kFmiError));
    auto* me = reinterpret_cast<fmi3InstantiateModelExchangeTYPE*>(
        fmu_->symbol("fmi3InstantiateModelExchange"));
    EXPECT_EQ(me("x", instantiation_token().c_str(), "", false, false, nullptr, cb), nullptr);
    log_.clear();
    auto* f32 = reinterpret_cast<fmi3GetFloat32TYPE*>(fmu_->symbol("fmi3GetFloat32"));
    initialize();
    float x = 0;
    const std::uint32_t r = 100;
    expect(f32(inst_->handle(), &r, 1, &x, 1), kFmiError, "no variables of type Float32");
    auto* cfg = reinterpret_cast<fmi3EnterConfigurationModeTYPE*>(
        fmu_->symbol("fmi3EnterConfigurationMode"));
    expect(cfg(inst_->handle()), kFmiError, "no structural parameters");
    auto* ev = reinterpret_cast<fmi3EnterEventModeTYPE*>(fmu_->symbol("fmi3EnterEventMode"));
    expect(ev(inst_->handle()), kFmiError, "no event mode");
    // nValues must match the elements addressed.
    const std::uint32_t q = vr("q_joint");
    double v[12];
    expect(inst_->get_float64(&q, 1, v, 11), kFmiError, "nValues = 11 but the value references");
  }
}

TEST_P(Misuse, DebugLoggingCategories) {
  EXPECT_EQ(inst_->set_debug_logging(true, {"logEvents"}), kFmiOk);
  expect(inst_->set_debug_logging(true, {"noSuchCategory"}), kFmiError,
         "unknown log category 'noSuchCategory'");
  // With logCalls on, every call is logged; nothing is written to stdout.
  EXPECT_EQ(inst_->set_debug_logging(true, {"logCalls"}), kFmiOk);
  initialize();
  EXPECT_TRUE(log_.contains("ExitInitializationMode()", kFmiOk));
  // A call is logged once it returned, with its status: a refused doStep as Error (an importer
  // showed "[OK] fmi3ExitInitializationMode()" before the Error it returned, when the line was
  // written on entry).
  log_.clear();
  EXPECT_EQ(inst_->do_step(0.0, 5e-3), kFmiError);
  EXPECT_TRUE(log_.contains("DoStep()", kFmiError)) << log_.all();
  EXPECT_FALSE(log_.contains("DoStep()", kFmiOk)) << log_.all();
  // Status messages can be switched off too.
  EXPECT_EQ(inst_->set_debug_logging(false, {"logStatusError"}), kFmiOk);
  log_.clear();
  EXPECT_EQ(inst_->do_step(0.0, 5e-3), kFmiError);
  EXPECT_FALSE(log_.contains("fixed communication step"));
}

INSTANTIATE_TEST_SUITE_P(Fmi, Misuse, ::testing::Values(2, 3),
                         [](const auto& info) { return "fmi" + std::to_string(info.param); });

}  // namespace
}  // namespace footfall::fmu
