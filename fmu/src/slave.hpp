// A generic FMI co-simulation slave, independent of the FMI version and of the model: the mode
// machine, the time / step checks, the typed variable storage laid out by the model's table
// (get/set by value reference, FMI 2 element vs FMI 3 row addressing), the logging policy and
// the FMU state handles with their serialization. fmi2_api_impl.hpp and fmi3_api_impl.hpp are
// the C adapters around Slave<Model>; every C entry point catches everything (no exception
// crosses the C boundary). The model (e.g. estimator_model.hpp) provides the hooks below.
//
// Time / sample convention: the standard co-simulation model (FMI 2.0 section 4.2, FMI 3.0
// section 4.2.1):
//   * Clock: the fixed step h is the model's step_size(values) (a parameter, e.g. the
//     estimator's sample_period). The k-th communication point is startTime + k * h (the step
//     index is the exact clock; sample_time()). doStep(t, h) requires h = step_size within a
//     relative 1e-9, and t = the previous communication point plus its step size (as an
//     importer accumulating t += h computes it) within 1e-6 h plus 16 rounding steps of t;
//     otherwise it returns Error with a message and changes nothing. A defined stopTime must
//     not be passed.
//   * The outputs at the current communication point t are computed by Model::compute on the
//     first output read (or at doStep), once per point; later reads return them.
//       - Direct-feedthrough models (kDirectFeedthrough = true): compute reads the inputs at
//         t. Inputs set again at the same t undo it (Model::uncompute) and compute again.
//       - Models without feedthrough: compute samples the model's state at t; setting inputs
//         does not touch the outputs. The inputs set at t are held over (t, t + h].
//   * exitInitializationMode configures the model from the parameters (Model::configure,
//     also done on an output read in initialization mode after parameters changed) and
//     computes the outputs at startTime; the point stays open (replaceable inputs) until the
//     first doStep.
//   * doStep(t, h): the outputs at t are computed if they were not, then Model::step(t, h)
//     commits the point / integrates over (t, t + h]; the outputs at t + h are computed on
//     their first read. A step the model refuses: Discard (time stays at t) or Error (the
//     instance enters the Error state; Reset or SetFMUState recover; Fatal: the Fatal state),
//     with the model's message (SlaveBase::discard / error).
// A refused call (wrong mode, bad argument) changes nothing and returns Error.
//
// FMU state: a header {magic, the model's format number, FMI version, token hash, payload
// size, payload FNV-1a hash}, then the payload {mode, startTime, communication point,
// stopTime defined, stopTime, step index, initialization flag, the value storage (Float64,
// Int32, Boolean as bytes, String as length + bytes), the model's blob (Model::save)}. The
// saved state is the committed one: outputs computed but not committed are undone first.
//
// Hooks a Model provides (Values = Values<Model::kRows>, Log = SlaveBase; the exact contract
// is at each call site below):
//   static constexpr const auto& kRows;            // the variable table (std::array)
//   static constexpr bool kDirectFeedthrough;
//   static constexpr std::string_view kNoun;       // "estimator": "cannot initialize the ..."
//   static constexpr std::string_view kStepSource; // "its parameter sample_period"
//   static constexpr std::uint32_t kStateFormat;   // bump when the blob changes
//   static std::string instantiation_token();
//   static double step_size(const Values&);
//   explicit Model(const std::string& resource_dir);
//   void configure(const Values&);     // throws std::invalid_argument naming the parameter;
//                                      // on a throw the model is left unconfigured
//   bool configured() const;
//   void unconfigure();                // fmiReset
//   Status compute(double t, Values&); // outputs at t: kOk, or kWarning (a refused sample)
//   void uncompute();                  // undo the last compute (no-op without feedthrough)
//   Status enter_step_mode(const Log&, std::string_view fn, Status computed);
//   Status step(const Log&, std::string_view fn, double t, double h, Values&);
//   void save(std::vector<std::uint8_t>& blob) const;  // appends the model's state; may
//                                      // throw std::invalid_argument (no state to save):
//                                      // getFMUState then logs it and returns Error
//   void check_state(const Values&, std::span<const std::uint8_t> blob) const;  // throws
//   void restore(const Values&, std::span<const std::uint8_t> blob);  // throws, then unchanged
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "footfall/fmu/fmi_table.hpp"
#include "footfall/model/byte_stream.hpp"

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
std::string_view type_name(VarType t);
std::string fmt_double(double v);  // 17 significant digits
// A file name parameter that stays inside the resources/ folder: relative, no "..".
bool safe_relative_path(const std::string& s);

// The API layer's sink: delivers one formatted message to the importer's callback.
using LogSink = void (*)(void* context, Status status, const char* category, const char* message);

namespace slave_detail {

// Byte stream helpers for the FMU state (model/byte_stream.hpp; messages name "FMU state").
using Writer = model::ByteWriter;
struct Reader : model::ByteReader {
  Reader(const std::uint8_t* data, std::size_t size) : model::ByteReader{data, size, "FMU state"} {}
  std::string get_string() { return model::ByteReader::get_string(kMaxString); }
  static constexpr std::size_t kMaxString = 1u << 20;
};

std::uint64_t fnv1a(const std::uint8_t* p, std::size_t n);
std::string library_dir();  // directory of this shared library (resources fallback)

// Per value reference, what get/set need on the per-tick path, built at compile time from
// the variable table: one load per reference instead of vr -> (row, element) -> row fields.
// FMI 2: every element's vr, count 1; FMI 3: only a row's own vr, count = its elements.
enum : std::uint8_t {  // VrAccess::flags: 1 << causality
  kAccIndependent = 1u << static_cast<int>(Causality::kIndependent),
  kAccInput = 1u << static_cast<int>(Causality::kInput),
  kAccOutput = 1u << static_cast<int>(Causality::kOutput),
  kAccParameter = 1u << static_cast<int>(Causality::kParameter),
};
struct VrAccess {
  std::uint8_t type = 0xff;  // VarType; 0xff: no such value reference
  std::uint8_t flags = 0;
  std::uint16_t count = 0;  // values addressed
  std::uint16_t index = 0;  // first slot in the type's storage
  std::uint16_t span = 1;   // FMI 2: elements of the row from this one on (vr .. vr + span - 1)
};
// One entry per vr plus a last "no such vr" entry that every larger vr is clamped to (so the
// validation loops need no branch for it).
template <const auto& Rows>
struct Access {
  using T = Table<Rows>;
  static constexpr std::uint32_t kNoVr = T::layout.max_vr + 1;
  using Entries = std::array<VrAccess, kNoVr + 1>;
  static constexpr Entries make(int fmi_version) {
    Entries t{};
    for (std::uint32_t vr = 0; vr <= T::layout.max_vr; ++vr) {
      const VrEntry e = T::vr_index[vr];
      if (e.row < 0 || (fmi_version == 3 && e.element != 0)) continue;
      const VariableDef& v = Rows[e.row];
      t[vr].type = static_cast<std::uint8_t>(v.type);
      t[vr].flags = static_cast<std::uint8_t>(1u << static_cast<int>(v.causality));
      t[vr].count = static_cast<std::uint16_t>(fmi_version == 2 ? 1 : v.elements());
      t[vr].index =
          static_cast<std::uint16_t>(T::layout.slot[e.row] + (fmi_version == 2 ? e.element : 0));
      t[vr].span = static_cast<std::uint16_t>(fmi_version == 2 ? v.elements() - e.element : 1);
    }
    return t;
  }
  static_assert(kNoVr < 0xffffffffu && T::layout.count[0] < 0xffff && T::layout.count[1] < 0xffff &&
                T::layout.count[2] < 0xffff && T::layout.count[3] < 0xffff);  // fits VrAccess
  static constexpr Entries fmi2 = make(2);
  static constexpr Entries fmi3 = make(3);
  static const VrAccess& at(const VrAccess* table, std::uint32_t vr) {
    return table[vr < kNoVr ? vr : kNoVr];
  }
};

// FMI 2 importers pass arrays element by element, mostly in order: the length of the run
// vrs[0] = vr, vrs[1] = vr + 1, ... (at most n), which all address one row (same type,
// causality and consecutive storage), so only its first element needs the table.
// (GCC 12 with -fsanitize=address,undefined at -O2 reports vrs[1] of a one-element array as
// out of bounds once this is inlined into a caller passing n = 1, although j < n guards it: a
// known false positive of -Warray-bounds after the sanitizers' instrumentation; silenced here
// only.)
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Warray-bounds"
#endif
inline std::size_t run_length(const std::uint32_t* vrs, std::size_t n, std::uint32_t vr) {
  std::size_t j = 1;
  while (j < n && vrs[j] == vr + j) ++j;
  return j;
}
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
// A validated access plan for one list of value references, kept so that an importer passing
// the same list every tick (the usual case) pays one memcmp instead of re-validating it: the
// copies between the caller's array and storage, and the union of the references' causality
// bits (checked against the mode at each call). Built on a miss; its vectors keep their
// capacity, so a hit never allocates.
struct VrCopy {
  static constexpr std::uint16_t kTime = 0xffff;  // index of the independent variable (time)
  std::uint16_t index;  // first slot in the type's storage, or kTime
  std::uint16_t n;      // values copied
  std::uint32_t at;     // offset in the caller's array
};
struct VrPlan {
  std::uint8_t type = 0xff;  // VarType; 0xff: empty
  std::uint8_t flags = 0;    // union of the references' kAcc* bits
  std::size_t n_values = 0;
  std::vector<std::uint32_t> vrs;
  std::vector<VrCopy> copies;
  bool matches(std::uint8_t t, const std::uint32_t* v, std::size_t nvr, std::size_t nv) const {
    return t == type && nvr == vrs.size() && nv == n_values &&
           (nvr == 0 || std::memcmp(v, vrs.data(), nvr * sizeof(std::uint32_t)) == 0);
  }
};

// Branch-free finiteness of n doubles (an OR reduction, vectorized): for |x|'s bits u, the
// exponent field is all ones (inf, NaN) exactly when u + 2^52 reaches the sign bit.
inline bool all_finite(const double* x, std::size_t n) {
  std::uint64_t acc = 0;
  for (std::size_t i = 0; i < n; ++i) {
    std::uint64_t u;
    std::memcpy(&u, x + i, sizeof u);
    acc |= (u & 0x7fffffffffffffffull) + (1ull << 52);
  }
  return (acc >> 63) == 0;
}
static_assert(std::numeric_limits<double>::is_iec559);

inline constexpr std::uint64_t kStateMagic = 0x4646535441544531ull;  // "FFSTATE1"

}  // namespace slave_detail

// The model-independent part: identity, logging, mode, clock. Also the logger a model's hooks
// receive (const SlaveBase&).
class SlaveBase {
 public:
  // fmi_version 2 or 3. resource_dir: the unzipped resources/ folder (no trailing slash
  // needed); empty: found next to the shared library (../../resources).
  SlaveBase(int fmi_version, std::string name, std::string resource_dir, LogSink sink,
            void* sink_context, bool logging_on);
  ~SlaveBase() { magic_ = 0; }
  SlaveBase(const SlaveBase&) = delete;
  SlaveBase& operator=(const SlaveBase&) = delete;

  // Magic tag to recognize our own handles (a freed or foreign pointer fails the check in
  // most cases; the C layer also nulls it on free).
  static constexpr std::uint64_t kMagic = 0x464f4f5446414c4cull;  // "FOOTFALL"
  bool valid() const { return magic_ == kMagic; }

  int fmi_version() const { return fmi_version_; }
  const std::string& name() const { return name_; }
  const std::string& resource_dir() const { return resource_dir_; }
  std::uint32_t mode() const { return mode_; }
  double time() const { return t_comm_; }  // the current communication point

  // Logging: the debug categories (events, calls) follow loggingOn (and SetDebugLogging). The
  // status categories do too for FMI 3 ("If loggingOn = fmi3False, then any logging is
  // disabled and the logMessage callback function must not be called by the FMU", FMI 3.0,
  // the common states section on loggingOn); for FMI 2, whose loggingOn disables "debug logging" only, they are always
  // on, so an importer sees why a call failed.
  void log(Status status, LogCategory category, const std::string& message) const;
  bool log_enabled(LogCategory c) const { return enabled_[static_cast<int>(c)]; }
  // Logs "<fn>: <message>" as an error and returns kError.
  Status error(std::string_view fn, const std::string& message) const;
  // Logs "<fn>: <message>" under logStatusDiscard and returns kDiscard.
  Status discard(std::string_view fn, const std::string& message) const;
  // Mode check: true if mode() is in allowed; otherwise logs the refusal.
  bool allowed(std::string_view fn, std::uint32_t allowed_modes) const {
    return (mode_ & allowed_modes) != 0 || refuse_mode(fn, allowed_modes);
  }
  // Logs "<fn>()" under logCalls once the call returned, with the status it returns (so an
  // importer's log shows a failed call as failed; a debug category: one test on the hot path
  // when off).
  void log_call(std::string_view fn, Status status) const {
    if (enabled_[static_cast<int>(LogCategory::kCalls)]) log_call_always(fn, status);
  }

  Status set_debug_logging(bool on, std::size_t n, const char* const* categories);
  // stop_defined: doStep past stop_time is an Error (FMI 2.0 fmi2SetupExperiment, FMI 3.0
  // fmi3EnterInitializationMode: the FMU must not compute past a defined stopTime).
  Status setup_experiment(std::string_view fn, double start_time, bool stop_defined = false,
                          double stop_time = 0.0);
  Status terminate(std::string_view fn);
  // Puts the instance into the Error state (after a caught exception).
  void enter_error_state() { mode_ = kModeError; }

 protected:
  bool refuse_mode(std::string_view fn, std::uint32_t allowed_modes) const;  // logs, false
  bool follows_logging_on(int category) const {
    return kLogCategories[category].debug || fmi_version_ == 3;
  }
  void log_call_always(std::string_view fn, Status status) const;
  // The doStep(t, h) checks of the clock convention for the fixed step `step`; kOk or the
  // logged kError. step_source names where the step comes from.
  Status check_step(std::string_view fn, double t, double h, double step,
                    std::string_view step_source) const;
  double time_tolerance(double t, double step) const;  // accepted |t - communication point|
  void reset_clock();

  std::uint64_t magic_ = kMagic;
  int fmi_version_;
  std::string name_;
  std::string resource_dir_;
  LogSink sink_;
  void* sink_context_;
  std::array<bool, kNumLogCategories> enabled_{};

  std::uint32_t mode_ = kModeInstantiated;
  double t_start_ = 0.0;
  double t_comm_ = 0.0;  // current communication point (as the importer computes it)
  bool stop_defined_ = false;
  double t_stop_ = 0.0;          // when stop_defined_
  std::uint64_t steps_ = 0;      // accepted doSteps since initialization
  bool initial_dirty_ = true;    // initialization-mode inputs/parameters changed
  mutable std::string message_;  // scratch for log formatting
};

template <class Model>
class Slave : public SlaveBase {
 public:
  static constexpr const auto& kRows = Model::kRows;
  using TableT = Table<Model::kRows>;
  using ValuesT = Values<Model::kRows>;

  Slave(int fmi_version, std::string name, std::string resource_dir, LogSink sink,
        void* sink_context, bool logging_on)
      : SlaveBase(fmi_version, std::move(name), std::move(resource_dir), sink, sink_context,
                  logging_on),
        model_(resource_dir_) {
    load_start_values();
  }

  Status enter_initialization(std::string_view fn) {
    if (!allowed(fn, kModeInstantiated)) return Status::kError;
    mode_ = kModeInitialization;
    initial_dirty_ = true;
    return Status::kOk;
  }

  Status exit_initialization(std::string_view fn) {
    if (!allowed(fn, kModeInitialization)) return Status::kError;
    // The point set during initialization is startTime; it stays open (inputs set again at
    // startTime in step mode replace it) until the first doStep commits it.
    Status st = compute_current(fn);
    if (st == Status::kError) return st;
    st = model_.enter_step_mode(*this, fn, st);
    if (st == Status::kError) return st;
    steps_ = 0;
    t_comm_ = t_start_;
    mode_ = kModeStep;
    return st;
  }

  Status do_step(std::string_view fn, double t, double h) {
    if (!allowed(fn, kModeStep)) return Status::kError;
    const double dt = Model::step_size(values_);
    if (check_step(fn, t, h, dt, Model::kStepSource) != Status::kOk) return Status::kError;
    // The outputs at t (computed now if no output was read since the inputs were set).
    Status st = compute_current(fn);
    if (st == Status::kError) return st;
    st = model_.step(*this, fn, t, h, values_);
    if (st == Status::kError || st == Status::kFatal) {
      mode_ = st == Status::kError ? kModeError : kModeFatal;
      return st;
    }
    if (st == Status::kDiscard) return st;
    ++steps_;  // a refused feedthrough sample still ends the step (kWarning)
    computed_ = false;
    t_comm_ = t + h;
    return st;
  }

  Status reset(std::string_view fn) {
    if (!allowed(fn, kModeAny & ~kModeFatal)) return Status::kError;
    mode_ = kModeInstantiated;
    reset_clock();
    initial_dirty_ = true;
    computed_ = false;
    inputs_dirty_ = true;
    model_.unconfigure();
    load_start_values();
    return Status::kOk;
  }

  const Model& model() const { return model_; }  // for tests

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

  static std::string instantiation_token() { return Model::instantiation_token(); }

 private:
  struct Resolved {
    int row;
    int element;  // FMI 2: the element; FMI 3: 0 (whole row)
    int count;    // elements addressed
  };
  struct Snapshot {
    std::vector<std::uint8_t> bytes;
  };
  struct ParsedState {
    std::uint32_t mode = 0;
    double t_start = 0.0, t_comm = 0.0, t_stop = 0.0;
    bool stop_defined = false;
    std::uint64_t steps = 0;
    bool initial_dirty = true;
    ValuesT values;
    std::span<const std::uint8_t> blob;  // the model's part (points into the parsed bytes)
  };
  using Acc = slave_detail::Access<Model::kRows>;

  // The plan for this list (the cached one, or built now): nullptr if some reference is
  // unknown or of another type, or n_values does not match (the slow path says which).
  // The hit (every tick) is inline; a miss builds the plan out of line.
  const slave_detail::VrPlan* plan(bool for_set, VarType type, const std::uint32_t* vrs,
                                   std::size_t nvr, std::size_t n_values) {
    slave_detail::VrPlan& p = plans_[(for_set ? 4 : 0) + static_cast<int>(type)];
    if (p.matches(static_cast<std::uint8_t>(type), vrs, nvr, n_values)) return &p;
    return build_plan(p, type, vrs, nvr, n_values);
  }
  const slave_detail::VrPlan* build_plan(slave_detail::VrPlan& p, VarType type,
                                         const std::uint32_t* vrs, std::size_t nvr,
                                         std::size_t n_values);
  template <class T>
  int fast_get(std::string_view fn, VarType type, const std::uint32_t* vrs, std::size_t nvr,
               T* values, std::size_t n_values);
  template <class T>
  bool fast_set(VarType type, const std::uint32_t* vrs, std::size_t nvr, const T* values,
                std::size_t n_values);
  Status resolve(std::string_view fn, VarType type, const std::uint32_t* vrs, std::size_t nvr,
                 std::size_t n_values, bool for_set, std::vector<Resolved>& out) const;
  void load_start_values();

  // The outputs would have to be (re)computed before an output is read.
  bool stale() const {
    return (mode_ & (kModeInitialization | kModeStep)) != 0 &&
           (!computed_ || inputs_dirty_ || (mode_ == kModeInitialization && initial_dirty_));
  }
  void note_set() {
    if (Model::kDirectFeedthrough) inputs_dirty_ = true;
    if (mode_ == kModeInitialization) initial_dirty_ = true;
  }
  double sample_time() const {  // startTime + k * step
    return t_start_ + static_cast<double>(steps_) * Model::step_size(values_);
  }
  // The outputs at the current communication point (see the convention above): kOk,
  // kWarning (the model refused the sample) or kError.
  Status compute_current(std::string_view fn);
  void uncompute() {  // back to the state before compute_current (for saving the FMU state)
    if (computed_ && model_.configured()) model_.uncompute();
    computed_ = false;
  }

  std::vector<std::uint8_t> save();
  ParsedState parse_state(const std::uint8_t* data, std::size_t size) const;  // throws
  void restore(const std::uint8_t* data, std::size_t size);                   // throws on bad data
  Snapshot* find_snapshot(void* handle) const {
    for (const auto& s : snapshots_) {
      if (s.get() == handle) return s.get();
    }
    return nullptr;
  }
  static std::uint64_t token_hash() {
    static const std::uint64_t hash = [] {
      const std::string token = Model::instantiation_token();
      return slave_detail::fnv1a(reinterpret_cast<const std::uint8_t*>(token.data()), token.size());
    }();
    return hash;
  }

  bool computed_ = false;     // the model holds the outputs of the current point
  bool inputs_dirty_ = true;  // inputs set since they were computed (feedthrough only)
  Status computed_status_ = Status::kOk;
  ValuesT values_;
  Model model_;
  std::vector<std::unique_ptr<Snapshot>> snapshots_;
  std::array<slave_detail::VrPlan, 2 * 4> plans_;  // [for_set][VarType]
};

}  // namespace footfall::fmu

#include "slave_impl.hpp"
