// One FMU instance, independent of the FMI version: the mode machine, the typed variable
// storage laid out by the variable table, the estimator pipeline, the FMU state snapshots and
// the logging policy. fmi2_api.cpp and fmi3_api.cpp are thin C adapters around this class;
// every C entry point catches everything (no exception crosses the C boundary).
//
// Time / sample convention: the standard co-simulation model (FMI 2.0 section 4.2, FMI 3.0
// section 4.2.1), documented in the FMU's documentation too:
//   * Inputs set at the communication point t are the sample u(t) (q, u at t; tau = the
//     torque that acted over (t - h, t]). The outputs at t are the estimate for that sample
//     (direct feedthrough, declared in ModelStructure): the first output read after inputs
//     were set computes it (Estimator::update at the sample time), later reads return it.
//     Inputs set again at the same t redo the computation from the state before it (an
//     Estimator::Checkpoint, so the result is bit-identical to computing it once).
//   * doStep(t, h) commits the sample at t (computing it if no output was read) and advances
//     to t + h. Outputs read at t + h before new inputs are set are computed from the held
//     inputs; setting the inputs at t + h replaces that computation.
//   * The sample set during initialization is the sample at startTime; exitInitializationMode
//     computes it, and it stays open (replaceable) until the first doStep.
//   * Clock: the k-th sample's time is startTime + k * sample_period (the sample index is
//     the exact clock). The communication step is fixed: h must equal sample_period within a
//     relative 1e-9, and t must be the previous communication point plus its step size (as
//     an importer accumulating t += h computes it) within 1e-6 sample periods plus 16
//     rounding steps of t; otherwise doStep returns Error with a message and changes nothing.
//   * A sample the estimator refuses (a quaternion of norm outside [0.5, 2], e.g. all zeros)
//     makes doStep return Warning with a message: time advances, the outputs keep their last
//     values, estimator_status says why (as the in-process Estimator does).
// A refused call (wrong mode, bad argument) changes nothing and returns Error.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "footfall/fmu/sensor_estimator.hpp"
#include "footfall/fmu/variables.hpp"
#include "log_categories.hpp"

namespace footfall::fmu {

enum class Status : int { kOk = 0, kWarning = 1, kDiscard = 2, kError = 3, kFatal = 4 };

enum Mode : std::uint32_t {
  kModeInstantiated = 1u << 0,
  kModeInitialization = 1u << 1,
  kModeStep = 1u << 2,  // FMI 2 "step complete", FMI 3 "step mode"
  kModeTerminated = 1u << 3,
  kModeError = 1u << 4,
  kModeFatal = 1u << 5,
  kModeConfiguration = 1u << 6,  // FMI 3 only; never entered (no structural parameters)
};
inline constexpr std::uint32_t kModeAny = 0x7fu;
std::string_view mode_name(std::uint32_t mode);

// The API layer's sink: delivers one formatted message to the importer's callback.
using LogSink = void (*)(void* context, Status status, const char* category, const char* message);

class Instance {
 public:
  // fmi_version 2 or 3. resource_dir: the unzipped resources/ folder (no trailing slash
  // needed); empty: found next to the shared library (../../resources).
  Instance(int fmi_version, std::string name, std::string resource_dir, LogSink sink,
           void* sink_context, bool logging_on);
  ~Instance();
  Instance(const Instance&) = delete;
  Instance& operator=(const Instance&) = delete;

  // Magic tag to recognize our own handles (a freed or foreign pointer fails the check in
  // most cases; the C layer also nulls it on free).
  static constexpr std::uint64_t kMagic = 0x464f4f5446414c4cull;  // "FOOTFALL"
  bool valid() const { return magic_ == kMagic; }

  int fmi_version() const { return fmi_version_; }
  const std::string& name() const { return name_; }
  std::uint32_t mode() const { return mode_; }
  double time() const { return t_comm_; }  // the current communication point

  // Logging: status categories on by default, debug ones (events, calls) with logging_on.
  void log(Status status, LogCategory category, const std::string& message) const;
  bool log_enabled(LogCategory c) const { return enabled_[static_cast<int>(c)]; }
  // Logs "<fn>: <message>" as an error and returns kError.
  Status error(std::string_view fn, const std::string& message) const;
  // Mode check: true if mode() is in allowed; otherwise logs the refusal.
  bool allowed(std::string_view fn, std::uint32_t allowed_modes) const {
    return (mode_ & allowed_modes) != 0 || refuse_mode(fn, allowed_modes);
  }
  // Logs "<fn>(<args>)" under logCalls (a debug category: one test on the hot path when off).
  void log_call(std::string_view fn, std::string_view args = {}) const {
    if (enabled_[static_cast<int>(LogCategory::kCalls)]) log_call_always(fn, args);
  }

  Status set_debug_logging(bool on, std::size_t n, const char* const* categories);
  // stop_defined: doStep past stop_time is an Error (FMI 2.0 fmi2SetupExperiment, FMI 3.0
  // fmi3EnterInitializationMode: the FMU must not compute past a defined stopTime).
  Status setup_experiment(std::string_view fn, double start_time, bool stop_defined = false,
                          double stop_time = 0.0);
  Status enter_initialization(std::string_view fn);
  Status exit_initialization(std::string_view fn);
  Status do_step(std::string_view fn, double t, double h);
  Status terminate(std::string_view fn);
  Status reset(std::string_view fn);
  // Puts the instance into the Error state (after a caught exception).
  void enter_error_state() { mode_ = kModeError; }

  // Typed access. FMI 2: one value per vr (element vrs). FMI 3: every vr is a whole row and
  // n_values must equal the sum of their element counts. T: double, int32 / int, bool / int
  // (Boolean), const char* (String).
  template <class T>
  Status get(std::string_view fn, VarType type, const std::uint32_t* vrs, std::size_t nvr,
             T* values, std::size_t n_values);
  template <class T>
  Status set(std::string_view fn, VarType type, const std::uint32_t* vrs, std::size_t nvr,
             const T* values, std::size_t n_values);

  // FMU state (opaque handles owned by this instance until freed or the instance dies).
  Status get_state(std::string_view fn, void** state);
  Status set_state(std::string_view fn, void* state);
  Status free_state(std::string_view fn, void** state);
  Status serialized_size(std::string_view fn, void* state, std::size_t* size);
  Status serialize(std::string_view fn, void* state, std::uint8_t* out, std::size_t size);
  Status deserialize(std::string_view fn, const std::uint8_t* in, std::size_t size, void** state);

 private:
  struct Resolved {
    int row;
    int element;  // FMI 2: the element; FMI 3: 0 (whole row)
    int count;    // elements addressed
  };
  struct Snapshot;  // a saved FMU state (bytes)

  template <class T>
  int fast_get(std::string_view fn, VarType type, const std::uint32_t* vrs, std::size_t nvr,
               T* values, std::size_t n_values);
  template <class T>
  bool fast_set(VarType type, const std::uint32_t* vrs, std::size_t nvr, const T* values,
                std::size_t n_values);

  Status resolve(std::string_view fn, VarType type, const std::uint32_t* vrs, std::size_t nvr,
                 std::size_t n_values, bool for_set, std::vector<Resolved>& out) const;
  bool refuse_mode(std::string_view fn, std::uint32_t allowed_modes) const;  // logs, false
  void log_call_always(std::string_view fn, std::string_view args) const;
  void load_start_values();
  estimator::EstimatorParams params_from_values() const;
  void ensure_pipeline();  // throws on bad parameters or URDF
  SensorSample sample_from_inputs() const;
  void publish(const estimator::EstimatorOutput& out);
  double sample_time() const;             // startTime + k * sample_period
  double time_tolerance(double t) const;  // accepted |t - current communication point|
  // The outputs would have to be (re)computed before an output is read.
  bool stale() const {
    return (mode_ & (kModeInitialization | kModeStep)) != 0 &&
           (!computed_ || inputs_dirty_ || (mode_ == kModeInitialization && initial_dirty_));
  }
  void note_set() {
    inputs_dirty_ = true;
    if (mode_ == kModeInitialization) initial_dirty_ = true;
  }
  // The estimate for the sample at the current communication point (see the convention
  // above): kOk, kWarning (the estimator refused the sample) or kError.
  Status compute_current(std::string_view fn);
  Status commit_current(std::string_view fn);  // compute_current + its log messages
  void uncompute();  // back to the state before compute_current (for saving the FMU state)
  void log_transitions(int count);
  using F64Values = std::array<double, type_count(VarType::kFloat64)>;
  using I32Values = std::array<std::int32_t, type_count(VarType::kInt32)>;
  using BoolValues = std::array<bool, type_count(VarType::kBoolean)>;
  using StringValues = std::array<std::string, type_count(VarType::kString)>;
  static estimator::EstimatorParams params_from(const F64Values& f64, const I32Values& i32,
                                                const BoolValues& b);  // throws on bad values
  static model::RotorModel rotor_model_from(const I32Values& i32);  // throws on a bad value
  // The Kalman filter's parameters when trunk_state_source = 1 (dt = sample_period, gravity =
  // gravity), nullopt for 0; throws on a bad source or filter parameter.
  static std::optional<estimator::StateEstimatorParams> kalman_from(const F64Values& f64,
                                                                    const I32Values& i32,
                                                                    const BoolValues& b);
  struct ParsedState {
    std::uint32_t mode = 0;
    double t_start = 0.0, t_comm = 0.0, t_stop = 0.0;
    bool stop_defined = false;
    std::uint64_t steps = 0;
    bool initial_dirty = true;
    F64Values f64{};
    I32Values i32{};
    BoolValues b{};
    StringValues s{};
    bool has_pipeline = false;
    std::vector<double> est;
    std::vector<double> kalman;  // the trunk-state filter's (empty without it)
  };
  std::vector<std::uint8_t> save();
  ParsedState parse_state(const std::uint8_t* data, std::size_t size) const;  // throws
  void restore(const std::uint8_t* data, std::size_t size);  // throws on bad data
  Snapshot* find_snapshot(void* handle) const;

  std::uint64_t magic_ = kMagic;
  int fmi_version_;
  std::string name_;
  std::string resource_dir_;
  LogSink sink_;
  void* sink_context_;
  std::array<bool, kNumLogCategories> enabled_{};

  std::uint32_t mode_ = kModeInstantiated;
  double t_start_ = 0.0;
  double t_comm_ = 0.0;      // current communication point (as the importer computes it)
  bool stop_defined_ = false;
  double t_stop_ = 0.0;      // when stop_defined_
  std::uint64_t steps_ = 0;  // accepted doSteps since initialization
  bool initial_dirty_ = true;  // initialization-mode inputs/parameters changed
  bool computed_ = false;      // the pipeline holds the estimate of the current sample
  bool inputs_dirty_ = true;   // inputs set since that estimate was computed
  Status computed_status_ = Status::kOk;
  InProcessEstimator::Checkpoint checkpoint_;  // the state before that estimate

  F64Values f64_{};
  I32Values i32_{};
  BoolValues b_{};
  StringValues s_{};

  // The robot loaded for urdf_loaded_ (kept across reset and parameter changes).
  std::optional<model::RobotDescription> robot_;
  std::string urdf_loaded_;
  std::unique_ptr<InProcessEstimator> pipeline_;
  std::vector<std::unique_ptr<Snapshot>> snapshots_;
  mutable std::string message_;  // scratch for log formatting
};

}  // namespace footfall::fmu
