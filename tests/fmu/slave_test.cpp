// The generic slave (fmu/src/slave.hpp) with a model WITHOUT direct feedthrough, as a plant
// FMU would be: a toy integrator x' = u. Its outputs at t are its state x(t) (available right
// after exitInitializationMode); the input u set at t is held over (t, t + h], so doStep(t, h)
// gives x(t + h) = x(t) + h u exactly (one explicit Euler step of a constant, exact in binary
// floating point for the dyadic values used); a step it refuses is Discard with its message
// (time stays at t); its state blob is large (a 1 MiB replay history) and round-trips through
// GetFMUState / SetFMUState and serialization. The estimator (direct feedthrough) is covered
// by the FMU tests through the shared libraries.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "slave.hpp"

namespace footfall::fmu {
namespace {

enum class ToyVar : int { kTime, kU, kX, kStep, kX0, kFile, kCount };
// clang-format off
inline constexpr std::array<VariableDef, static_cast<int>(ToyVar::kCount)> kToyRows = {{
  {ToyVar::kTime, "time", 0, Causality::kIndependent, Variability::kContinuous, VarType::kFloat64, {0, 0}, "s", "time"},
  {ToyVar::kU, "u", 1, Causality::kInput, Variability::kContinuous, VarType::kFloat64, {0, 0}, "", "rate, held over (t, t + h]"},
  {ToyVar::kX, "x", 2, Causality::kOutput, Variability::kContinuous, VarType::kFloat64, {0, 0}, "", "state x(t)"},
  {ToyVar::kStep, "step", 3, Causality::kParameter, Variability::kFixed, VarType::kFloat64, {0, 0}, "s", "fixed step", 0.25},
  {ToyVar::kX0, "x0", 4, Causality::kParameter, Variability::kFixed, VarType::kFloat64, {0, 0}, "", "x(startTime)", 1.0},
  {ToyVar::kFile, "file", 5, Causality::kParameter, Variability::kFixed, VarType::kString, {0, 0}, "", "a resource", 0.0, nullptr, "robot.urdf"},
}};
// clang-format on
using ToyTable = Table<kToyRows>;
static_assert(ToyTable::consistent());

class ToyPlant {
 public:
  static constexpr const auto& kRows = kToyRows;
  using Values = fmu::Values<kToyRows>;
  static constexpr bool kDirectFeedthrough = false;
  static constexpr std::string_view kNoun = "toy plant";
  static constexpr std::string_view kStepSource = "its parameter step";
  static constexpr std::uint32_t kStateFormat = 1;
  static constexpr std::size_t kHistoryBytes = 1u << 20;
  static std::string instantiation_token() { return table_token(kToyRows, "toy-plant/1"); }
  static double step_size(const Values& v) { return v.f64[ToyTable::slot(ToyVar::kStep)]; }

  explicit ToyPlant(const std::string& /*resource_dir*/) {}
  void configure(const Values& v) {
    if (!(step_size(v) > 0.0)) throw std::invalid_argument("parameter step must be > 0");
    if (v.s[ToyTable::slot(ToyVar::kFile)].empty())
      throw std::invalid_argument("parameter file is empty");
    x_ = v.f64[ToyTable::slot(ToyVar::kX0)];
    configured_ = true;
  }
  bool configured() const { return configured_; }
  void unconfigure() { configured_ = false; }
  Status compute(double /*t*/, Values& v) {
    v.f64[ToyTable::slot(ToyVar::kX)] = x_;
    return Status::kOk;
  }
  void uncompute() {}
  Status enter_step_mode(const SlaveBase& /*log*/, std::string_view /*fn*/, Status computed) {
    return computed;
  }
  Status step(const SlaveBase& log, std::string_view fn, double /*t*/, double h, Values& v) {
    const double u = v.f64[ToyTable::slot(ToyVar::kU)];
    if (std::abs(u) > 1e6) return log.discard(fn, "integration failed: |u| > 1e6");
    x_ += h * u;
    return Status::kOk;
  }
  void save(std::vector<std::uint8_t>& blob) const {
    const std::size_t at = blob.size();
    blob.resize(at + sizeof x_ + kHistoryBytes, 0x5a);
    std::memcpy(blob.data() + at, &x_, sizeof x_);
  }
  void check_state(const Values& /*v*/, std::span<const std::uint8_t> blob) const {
    if (blob.size() != sizeof(double) + kHistoryBytes)
      throw std::invalid_argument("toy state has the wrong size");
  }
  void restore(const Values& v, std::span<const std::uint8_t> blob) {
    check_state(v, blob);
    std::memcpy(&x_, blob.data(), sizeof x_);
    configured_ = true;
  }

 private:
  double x_ = 0.0;
  bool configured_ = false;
};

struct Log {
  std::vector<std::string> lines;
  static void sink(void* c, Status, const char* category, const char* m) {
    static_cast<Log*>(c)->lines.push_back(std::string(category) + ": " + m);
  }
};

class SlaveTest : public ::testing::TestWithParam<int> {
 protected:
  Log log;
  // Logging on with the debug categories off, as footfall's importer instantiates: FMI 3's
  // loggingOn = false would silence the status messages these tests read too.
  Slave<ToyPlant> s{GetParam(), "toy", "/nonexistent", &Log::sink, &log, true};
  SlaveTest() {
    const char* debug[] = {"logEvents", "logCalls"};
    EXPECT_EQ(s.set_debug_logging(false, 2, debug), Status::kOk);
  }
  double x() {
    const std::uint32_t vr = 2;
    double v = NAN;
    EXPECT_EQ(s.get<double>("get", VarType::kFloat64, &vr, 1, &v, 1), Status::kOk);
    return v;
  }
  void set_u(double u) {
    const std::uint32_t vr = 1;
    ASSERT_EQ(s.set<double>("set", VarType::kFloat64, &vr, 1, &u, 1), Status::kOk);
  }
  void start(double t0) {
    ASSERT_EQ(s.setup_experiment("setup", t0), Status::kOk);
    ASSERT_EQ(s.enter_initialization("enter"), Status::kOk);
    ASSERT_EQ(s.exit_initialization("exit"), Status::kOk);
  }
};

TEST_P(SlaveTest, OutputsAreTheStateAndInputsAreHeldOverTheStep) {
  start(2.0);
  EXPECT_EQ(x(), 1.0);  // x0, right after exitInitializationMode
  set_u(3.0);
  EXPECT_EQ(x(), 1.0);  // no feedthrough: u at t does not change x(t)
  ASSERT_EQ(s.do_step("doStep", 2.0, 0.25), Status::kOk);
  EXPECT_EQ(s.time(), 2.25);
  EXPECT_EQ(x(), 1.75);  // x0 + h u
  set_u(-1.0);
  ASSERT_EQ(s.do_step("doStep", 2.25, 0.25), Status::kOk);
  EXPECT_EQ(x(), 1.5);
}

// The per-tick path copies one block per run of references that continue in storage (all
// Float64 rows here: time, u, x, step, x0 in table order): any order, subset, repeat or
// crossing of rows reads each reference's own value; a set that reaches a parameter in step
// mode is refused whole and changes nothing, also when the same list comes again (its plan is
// cached).
TEST_P(SlaveTest, EveryReferenceListReadsAndWritesItsOwnValues) {
  start(2.0);
  set_u(3.0);
  const auto get = [&](std::vector<std::uint32_t> vrs) {
    std::vector<double> v(vrs.size(), NAN);
    EXPECT_EQ(s.get<double>("get", VarType::kFloat64, vrs.data(), vrs.size(), v.data(), v.size()),
              Status::kOk);
    return v;
  };
  // time 2, u 3, x 1 (x0), step 0.25, x0 1
  EXPECT_EQ(get({0, 1, 2, 3, 4}), (std::vector<double>{2.0, 3.0, 1.0, 0.25, 1.0}));
  EXPECT_EQ(get({1, 2, 3, 4}), (std::vector<double>{3.0, 1.0, 0.25, 1.0}));
  EXPECT_EQ(get({4, 3, 2, 1, 0}), (std::vector<double>{1.0, 0.25, 1.0, 3.0, 2.0}));
  EXPECT_EQ(get({3, 4, 1, 2}), (std::vector<double>{0.25, 1.0, 3.0, 1.0}));
  EXPECT_EQ(get({1, 1, 2, 2}), (std::vector<double>{3.0, 3.0, 1.0, 1.0}));
  EXPECT_EQ(get({2, 0, 1}), (std::vector<double>{1.0, 2.0, 3.0}));
  const std::uint32_t u_step[] = {1, 3};
  const double values[] = {5.0, 0.5};
  for (int again = 0; again < 2; ++again) {
    EXPECT_EQ(s.set<double>("set", VarType::kFloat64, u_step, 2, values, 2), Status::kError);
    EXPECT_EQ(get({1, 3}), (std::vector<double>{3.0, 0.25})) << "call " << again;
  }
}

// Outside facts: FMI 3.0 (common states, loggingOn): "If loggingOn = fmi3False, then any
// logging is disabled and the logMessage callback function must not be called by the FMU";
// FMI 2.0's loggingOn = fmi2False disables debug logging only, so its errors are still logged.
TEST(SlaveLogging, LoggingOffSilencesEveryCategoryForFmi3AndOnlyTheDebugOnesForFmi2) {
  for (const int version : {2, 3}) {
    Log log;
    Slave<ToyPlant> s{version, "toy", "/nonexistent", &Log::sink, &log, false};
    const std::uint32_t unknown = 999;  // refused (in Instantiated mode, get is not allowed)
    double v = 0;
    EXPECT_EQ(s.get<double>("get", VarType::kFloat64, &unknown, 1, &v, 1), Status::kError);
    if (version == 3) {
      EXPECT_TRUE(log.lines.empty()) << log.lines.front();
    } else {
      ASSERT_EQ(log.lines.size(), 1u);
      EXPECT_EQ(log.lines[0].rfind("logStatusError: get: ", 0), 0u)
          << log.lines[0];
    }
    // Turned on by SetDebugLogging (all categories, nCategories = 0), errors are logged again.
    EXPECT_EQ(s.set_debug_logging(true, 0, nullptr), Status::kOk);
    log.lines.clear();
    EXPECT_EQ(s.get<double>("get", VarType::kFloat64, &unknown, 1, &v, 1), Status::kError);
    bool error_logged = false;
    for (const auto& l : log.lines) error_logged |= l.rfind("logStatusError:", 0) == 0;
    EXPECT_TRUE(error_logged) << "FMI " << version;
  }
}

TEST_P(SlaveTest, ARefusedStepIsDiscardWithTheModelsMessageAndKeepsTheTime) {
  start(0.0);
  set_u(1e7);
  EXPECT_EQ(s.do_step("doStep", 0.0, 0.25), Status::kDiscard);
  EXPECT_EQ(s.time(), 0.0);
  EXPECT_EQ(s.mode(), kModeStep);
  ASSERT_FALSE(log.lines.empty());
  EXPECT_EQ(log.lines.back(), "logStatusDiscard: doStep: integration failed: |u| > 1e6");
  set_u(2.0);
  ASSERT_EQ(s.do_step("doStep", 0.0, 0.25), Status::kOk);  // retried from the same point
  EXPECT_EQ(x(), 1.5);
}

TEST_P(SlaveTest, TheStepIsTheModelsAndABadParameterIsNamed) {
  start(0.0);
  EXPECT_EQ(s.do_step("doStep", 0.0, 0.5), Status::kError);
  EXPECT_NE(log.lines.back().find("fixed communication step equal to its parameter step = 0.25"),
            std::string::npos)
      << log.lines.back();
  ASSERT_EQ(s.reset("reset"), Status::kOk);
  const std::uint32_t vr = 3;
  const double bad = -1.0;
  ASSERT_EQ(s.set<double>("set", VarType::kFloat64, &vr, 1, &bad, 1), Status::kOk);
  ASSERT_EQ(s.enter_initialization("enter"), Status::kOk);
  EXPECT_EQ(s.exit_initialization("exit"), Status::kError);
  EXPECT_EQ(log.lines.back(),
            "logStatusError: exit: cannot initialize the toy plant: parameter step must be > 0");
}

TEST_P(SlaveTest, ALargeStateBlobRoundTripsThroughSaveAndSerialization) {
  start(0.0);
  set_u(4.0);
  ASSERT_EQ(s.do_step("doStep", 0.0, 0.25), Status::kOk);  // x = 2
  void* state = nullptr;
  ASSERT_EQ(s.get_state("get", &state), Status::kOk);
  std::size_t n = 0;
  ASSERT_EQ(s.serialized_size("size", state, &n), Status::kOk);
  EXPECT_GT(n, ToyPlant::kHistoryBytes);
  std::vector<std::uint8_t> bytes(n);
  ASSERT_EQ(s.serialize("ser", state, bytes.data(), n), Status::kOk);
  ASSERT_EQ(s.do_step("doStep", 0.25, 0.25), Status::kOk);  // x = 3
  EXPECT_EQ(x(), 3.0);
  void* copy = nullptr;
  ASSERT_EQ(s.deserialize("de", bytes.data(), n, &copy), Status::kOk);
  ASSERT_EQ(s.set_state("set", copy), Status::kOk);
  EXPECT_EQ(s.time(), 0.25);
  EXPECT_EQ(x(), 2.0);
  bytes.pop_back();  // a truncated state is refused
  void* bad = nullptr;
  EXPECT_EQ(s.deserialize("de", bytes.data(), n - 1, &bad), Status::kError);
  EXPECT_EQ(s.free_state("free", &state), Status::kOk);
  EXPECT_EQ(s.free_state("free", &copy), Status::kOk);
}

INSTANTIATE_TEST_SUITE_P(Fmi, SlaveTest, ::testing::Values(2, 3),
                         [](const auto& info) { return "fmi" + std::to_string(info.param); });

}  // namespace
}  // namespace footfall::fmu
