#include "instance.hpp"

#include "footfall/fmu/trunk_state_filter.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <deque>
#include <filesystem>
#include <fstream>
#include <limits>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <span>
#include <type_traits>

namespace footfall::fmu {
namespace {

constexpr std::uint32_t kGetModes =
    kModeInitialization | kModeStep | kModeTerminated | kModeError;
constexpr std::uint32_t kSetModes = kModeInstantiated | kModeInitialization | kModeStep;
constexpr std::uint32_t kStateModes =
    kModeInstantiated | kModeInitialization | kModeStep | kModeTerminated | kModeError;

std::string_view type_name(VarType t) {
  switch (t) {
    case VarType::kFloat64: return "Float64";
    case VarType::kInt32: return "Int32";
    case VarType::kBoolean: return "Boolean";
    case VarType::kString: return "String";
  }
  return "?";
}

std::string fmt_double(double v) {
  std::ostringstream os;
  os.precision(17);
  os << v;
  return os.str();
}

// Directory of this shared library (for the resources fallback).
std::string library_dir() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&library_dir), &info) == 0 || info.dli_fname == nullptr)
    return {};
  return std::filesystem::path(info.dli_fname).parent_path().string();
}

// Byte stream helpers for the FMU state.
struct Writer {
  std::vector<std::uint8_t> out;
  template <class T>
  void put(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    const auto* p = reinterpret_cast<const std::uint8_t*>(&v);
    out.insert(out.end(), p, p + sizeof(T));
  }
  void put_bytes(const void* p, std::size_t n) {
    const auto* c = static_cast<const std::uint8_t*>(p);
    out.insert(out.end(), c, c + n);
  }
  void put_string(const std::string& s) {
    put<std::uint64_t>(s.size());
    put_bytes(s.data(), s.size());
  }
};
struct Reader {
  const std::uint8_t* p;
  std::size_t n;
  std::size_t pos = 0;
  void need(std::size_t k) const {
    if (k > n - pos) throw std::invalid_argument("FMU state is truncated");
  }
  template <class T>
  T get() {
    need(sizeof(T));
    T v;
    std::memcpy(&v, p + pos, sizeof(T));
    pos += sizeof(T);
    return v;
  }
  void get_bytes(void* dst, std::size_t k) {
    need(k);
    if (k == 0) return;  // dst may be null then (an empty vector's data()): memcpy must not see it
    std::memcpy(dst, p + pos, k);
    pos += k;
  }
  std::string get_string() {
    const auto len = get<std::uint64_t>();
    if (len > (1u << 20)) throw std::invalid_argument("FMU state: implausible string length");
    need(len);
    std::string s(reinterpret_cast<const char*>(p + pos), len);
    pos += len;
    return s;
  }
};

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
constexpr std::uint32_t kNoVr = kLayout.max_vr + 1;
using AccessTable = std::array<VrAccess, kNoVr + 1>;
constexpr AccessTable make_access_table(int fmi_version) {
  AccessTable t{};
  for (std::uint32_t vr = 0; vr <= kLayout.max_vr; ++vr) {
    const VrEntry e = kVrIndex[vr];
    if (e.row < 0 || (fmi_version == 3 && e.element != 0)) continue;
    const VariableDef& v = kVariables[e.row];
    t[vr].type = static_cast<std::uint8_t>(v.type);
    t[vr].flags = static_cast<std::uint8_t>(1u << static_cast<int>(v.causality));
    t[vr].count = static_cast<std::uint16_t>(fmi_version == 2 ? 1 : v.elements());
    t[vr].index =
        static_cast<std::uint16_t>(kLayout.slot[e.row] + (fmi_version == 2 ? e.element : 0));
    t[vr].span = static_cast<std::uint16_t>(fmi_version == 2 ? v.elements() - e.element : 1);
  }
  return t;
}
static_assert(kNoVr < 0xffffffffu && kLayout.count[0] < 0xffff && kLayout.count[1] < 0xffff &&
              kLayout.count[2] < 0xffff && kLayout.count[3] < 0xffff);  // fits VrAccess
constexpr AccessTable kAccess2 = make_access_table(2);
constexpr AccessTable kAccess3 = make_access_table(3);
inline const VrAccess& access(const VrAccess* table, std::uint32_t vr) {
  return table[vr < kNoVr ? vr : kNoVr];
}
// FMI 2 importers pass arrays element by element, mostly in order: the length of the run
// vrs[0] = vr, vrs[1] = vr + 1, ... (at most n), which all address one row (same type,
// causality and consecutive storage), so only its first element needs the table.
inline std::size_t run_length(const std::uint32_t* vrs, std::size_t n, std::uint32_t vr) {
  std::size_t j = 1;
  while (j < n && vrs[j] == vr + j) ++j;
  return j;
}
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

constexpr std::uint64_t kStateMagic = 0x4646535441544531ull;  // "FFSTATE1"
// 3: the trunk-state filter's state (and f_B, p_hat_WB, v_hat_WB, the filter parameters in
// the value storage) were added.
constexpr std::uint32_t kStateFormat = 3;

std::uint64_t fnv1a(const std::uint8_t* p, std::size_t n) {
  std::uint64_t h = 14695981039346656037ull;
  for (std::size_t i = 0; i < n; ++i) {
    h ^= p[i];
    h *= 1099511628211ull;
  }
  return h;
}

std::uint64_t token_hash() {
  static const std::uint64_t hash = [] {
    const std::string token = instantiation_token();
    return fnv1a(reinterpret_cast<const std::uint8_t*>(token.data()), token.size());
  }();
  return hash;
}

// The contents of a (regular, not huge) file, or nullopt.
std::optional<std::string> read_small_file(const std::string& path) {
  constexpr std::uintmax_t kMaxBytes = 8u << 20;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec) ||
      std::filesystem::file_size(path, ec) > kMaxBytes || ec)
    return std::nullopt;
  std::ifstream f(path, std::ios::binary);
  if (!f) return std::nullopt;
  std::ostringstream os;
  os << f.rdbuf();
  if (!f.good() && !f.eof()) return std::nullopt;
  return std::move(os).str();
}

// The robot of a URDF file, parsed once per distinct file contents for all instances of this
// library (the only other process-wide data besides the handle registry, handles.hpp):
// parsing is most of ExitInitializationMode's cost, and importers often instantiate an FMU
// many times (a parameter sweep, one instance per run). The file is read on every call and
// parsed again whenever its contents differ from every cached parse, so the result is always
// that of load_quadruped(path) now. A file that cannot be read is left to load_quadruped (and
// its error message).
// The FMU's 12 joint inputs are the legs'; a robot with joints outside them (an arm) would need
// their angles, rates and torques too.
model::RobotDescription legs_only(model::RobotDescription robot) {
  if (!robot.extra_joints.empty())
    throw model::ModelError(robot.source + ": " + std::to_string(robot.extra_joints.size()) +
                            " revolute joints outside the legs (first '" +
                            robot.extra_joints.front().name +
                            "'): the FMU has 12 joint inputs (the legs'); run such a robot "
                            "with the in-process estimator");
  return robot;
}

model::RobotDescription load_robot(const std::string& path) {
  struct Entry {
    std::string path, text;
    model::RobotDescription robot;
  };
  static std::mutex mutex;
  static std::deque<Entry> cache;  // most recent first
  constexpr std::size_t kEntries = 4;
  const std::optional<std::string> text = read_small_file(path);
  if (!text) return legs_only(model::load_quadruped(path));
  {
    std::lock_guard<std::mutex> lock(mutex);
    for (const Entry& e : cache) {
      if (e.path == path && e.text == *text) return e.robot;
    }
  }
  model::RobotDescription robot = legs_only(model::load_quadruped(path));
  if (read_small_file(path) == text) {  // unchanged while parsing: cache it
    std::lock_guard<std::mutex> lock(mutex);
    cache.push_front({path, *text, robot});
    if (cache.size() > kEntries) cache.pop_back();
  }
  return robot;
}

bool safe_relative_path(const std::string& s) {
  if (s.empty() || s.front() == '/') return false;
  for (const auto& part : std::filesystem::path(s)) {
    if (part == "..") return false;
  }
  return true;
}

}  // namespace

struct Instance::Snapshot {
  std::vector<std::uint8_t> bytes;
};

std::string_view mode_name(std::uint32_t mode) {
  switch (mode) {
    case kModeInstantiated: return "Instantiated";
    case kModeInitialization: return "InitializationMode";
    case kModeStep: return "StepMode";
    case kModeTerminated: return "Terminated";
    case kModeError: return "Error";
    case kModeFatal: return "Fatal";
    case kModeConfiguration: return "ConfigurationMode";
    default: return "?";
  }
}

Instance::Instance(int fmi_version, std::string name, std::string resource_dir, LogSink sink,
                   void* sink_context, bool logging_on)
    : fmi_version_(fmi_version),
      name_(std::move(name)),
      resource_dir_(std::move(resource_dir)),
      sink_(sink),
      sink_context_(sink_context) {
  for (int i = 0; i < kNumLogCategories; ++i) {
    enabled_[i] = kLogCategories[i].debug ? logging_on : true;
  }
  if (resource_dir_.empty()) {
    const std::string lib = library_dir();
    if (!lib.empty()) resource_dir_ = (std::filesystem::path(lib) / ".." / ".." / "resources").string();
  }
  load_start_values();
}

Instance::~Instance() { magic_ = 0; }

double Instance::sample_time() const {
  return t_start_ + static_cast<double>(steps_) * f64_[slot(Var::kSamplePeriod)];
}

void Instance::log(Status status, LogCategory category, const std::string& message) const {
  if (sink_ == nullptr || !enabled_[static_cast<int>(category)]) return;
  sink_(sink_context_, status, kLogCategories[static_cast<int>(category)].name.data(),
        message.c_str());
}

Status Instance::error(std::string_view fn, const std::string& message) const {
  message_.assign(fn);
  message_ += ": ";
  message_ += message;
  log(Status::kError, LogCategory::kStatusError, message_);
  return Status::kError;
}

bool Instance::refuse_mode(std::string_view fn, std::uint32_t allowed_modes) const {
  std::string allowed_list;
  for (std::uint32_t m = 1; m <= kModeConfiguration; m <<= 1) {
    if ((allowed_modes & m) == 0) continue;
    if (!allowed_list.empty()) allowed_list += ", ";
    allowed_list += mode_name(m);
  }
  error(fn, "not allowed in mode " + std::string(mode_name(mode_)) + " (allowed in: " +
                allowed_list + ")");
  return false;
}

void Instance::log_call_always(std::string_view fn, std::string_view args) const {
  std::string m(fn);
  m += '(';
  m += args;
  m += ')';
  log(Status::kOk, LogCategory::kCalls, m);
}

Status Instance::set_debug_logging(bool on, std::size_t n, const char* const* categories) {
  if (n > 0 && categories == nullptr) return error("SetDebugLogging", "categories is NULL");
  std::array<int, kNumLogCategories> which{};
  for (std::size_t i = 0; i < n; ++i) {
    if (categories[i] == nullptr) return error("SetDebugLogging", "category name is NULL");
    int found = -1;
    for (int c = 0; c < kNumLogCategories; ++c) {
      if (kLogCategories[c].name == categories[i]) found = c;
    }
    if (found < 0) {
      return error("SetDebugLogging", std::string("unknown log category '") + categories[i] + "'");
    }
    which[found] = 1;
  }
  for (int c = 0; c < kNumLogCategories; ++c) {
    if (n == 0) {
      enabled_[c] = kLogCategories[c].debug ? on : true;
    } else if (which[c] != 0) {
      enabled_[c] = on;
    }
  }
  return Status::kOk;
}

void Instance::load_start_values() {
  for (int r = 0; r < kNumVars; ++r) {
    const auto& v = kVariables[r];
    const int s = kLayout.slot[r];
    for (int e = 0; e < v.elements(); ++e) {
      const double x = v.has_start() ? v.start_of(e) : 0.0;
      switch (v.type) {
        case VarType::kFloat64: f64_[s + e] = x; break;
        case VarType::kInt32: i32_[s + e] = static_cast<std::int32_t>(x); break;
        case VarType::kBoolean: b_[s + e] = x != 0.0; break;
        case VarType::kString: s_[s + e] = std::string(v.start_string); break;
      }
    }
  }
}

model::RotorModel Instance::rotor_model_from(const I32Values& i32) {
  const int m = i32[slot(Var::kRotorModel)];
  if (m < 0 || m > 2) {
    throw std::invalid_argument("parameter rotor_model = " + std::to_string(m) +
                                " must be 0 (exact), 1 (armature) or 2 (lumped)");
  }
  return static_cast<model::RotorModel>(m);
}

estimator::EstimatorParams Instance::params_from_values() const {
  return params_from(f64_, i32_, b_);
}

estimator::EstimatorParams Instance::params_from(const F64Values& f64, const I32Values& i32,
                                                 const BoolValues& b) {
  estimator::EstimatorParams p;
  const auto f = [&f64](Var id) { return f64[slot(id)]; };
  p.nu = 18;
  const int kind = i32[slot(Var::kObserverKind)];
  if (kind < 0 || kind >= estimator::kNumObserverKinds) {
    throw std::invalid_argument("parameter observer_kind = " + std::to_string(kind) +
                                " must be 0 (continuous), 1 (discrete) or 2 (integral)");
  }
  p.observer.kind = static_cast<estimator::ObserverKind>(kind);
  p.observer.cutoff_hz = f(Var::kCutoffHz);
  p.observer.dt = f(Var::kSamplePeriod);
  p.force_map.sigma_threshold_m = f(Var::kSigmaThreshold);
  p.force_map.damping_max_m = f(Var::kDampingMax);
  p.force_map.sigma_valid_m = f(Var::kSigmaValid);
  auto& ph = p.contact.phase;
  ph.mu_c0 = f(Var::kMuC0);
  ph.var_c0 = f(Var::kVarC0);
  ph.mu_c1 = f(Var::kMuC1);
  ph.var_c1 = f(Var::kVarC1);
  ph.mu_cbar0 = f(Var::kMuCbar0);
  ph.var_cbar0 = f(Var::kVarCbar0);
  ph.mu_cbar1 = f(Var::kMuCbar1);
  ph.var_cbar1 = f(Var::kVarCbar1);
  p.contact.height.mu_zg_m = f(Var::kMuZg);
  p.contact.height.var_zg_m2 = f(Var::kVarZg);
  p.contact.force.mu_fc_N = f(Var::kMuFc);
  p.contact.force.var_fc_N2 = f(Var::kVarFc);
  p.contact.fusion.var_w = f(Var::kVarW);
  p.contact.fusion.var_v1 = f(Var::kVarV1);
  p.contact.fusion.var_v2 = f(Var::kVarV2);
  p.hysteresis.on_level = f(Var::kOnLevel);
  p.hysteresis.off_level = f(Var::kOffLevel);
  p.fsm.t_delay_s = f(Var::kTDelay);
  p.fsm.search_timeout_s = f(Var::kSearchTimeout);
  p.fsm.start_in_stance = b[slot(Var::kStartInStance)];
  p.fsm.log_capacity = i32[slot(Var::kLogCapacity)];
  p.fsm.hold_every_contact = b[slot(Var::kHoldEveryContact)];
  p.friction_compensation.enabled = b[slot(Var::kFrictionCompensation)];
  p.friction_compensation.damping = f(Var::kFrictionDamping);
  p.friction_compensation.dry = f(Var::kFrictionDry);
  p.friction_compensation.velocity = f(Var::kFrictionVelocity);
  p.friction_compensation.scale = f(Var::kFrictionScale);
  rotor_model_from(i32);  // validates
  return p;
}

std::optional<estimator::StateEstimatorParams> Instance::kalman_from(const F64Values& f64,
                                                                     const I32Values& i32,
                                                                     const BoolValues& b) {
  const int source = i32[slot(Var::kTrunkStateSource)];
  if (source != 0 && source != 1) {
    throw std::invalid_argument("parameter trunk_state_source = " + std::to_string(source) +
                                " must be 0 (the inputs p_WB, v_WB) or 1 (the internal Kalman filter)");
  }
  if (source == 0) return std::nullopt;
  const auto f = [&f64](Var id) { return f64[slot(id)]; };
  estimator::StateEstimatorParams se;
  se.dt = f(Var::kSamplePeriod);
  se.gravity = f(Var::kGravity);
  se.accel_noise_std = f(Var::kKalmanAccelNoise);
  se.position_noise_std = f(Var::kKalmanPositionNoise);
  se.foot_stance_noise_std = f(Var::kKalmanFootStanceNoise);
  se.foot_swing_noise_std = f(Var::kKalmanFootSwingNoise);
  se.estimate_accel_bias = b[slot(Var::kKalmanAccelBias)];
  se.accel_bias_noise_std = f(Var::kKalmanAccelBiasNoise);
  se.initial_accel_bias_std = f(Var::kKalmanInitialAccelBiasStd);
  se.kinematic_position_std = f(Var::kKalmanKinematicPositionStd);
  se.kinematic_velocity_stance_std = f(Var::kKalmanKinematicVelocityStanceStd);
  se.kinematic_velocity_swing_std = f(Var::kKalmanKinematicVelocitySwingStd);
  se.use_foot_height = b[slot(Var::kKalmanUseFootHeight)];
  se.foot_height = f(Var::kKalmanFootHeight);
  se.foot_height_stance_std = f(Var::kKalmanFootHeightStanceStd);
  se.foot_height_swing_std = f(Var::kKalmanFootHeightSwingStd);
  se.initial_position_std = f(Var::kKalmanInitialPositionStd);
  se.initial_velocity_std = f(Var::kKalmanInitialVelocityStd);
  se.initial_foot_std = f(Var::kKalmanInitialFootStd);
  try {
    estimator::validate(se);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("Kalman filter parameters (trunk_state_source = 1): ") +
                                e.what());
  }
  return se;
}

void Instance::ensure_pipeline() {
  const std::string& urdf = s_[slot(Var::kUrdf)];
  if (!safe_relative_path(urdf)) {
    throw std::invalid_argument("parameter urdf = '" + urdf +
                                "' must be a relative path inside resources/ (no '..')");
  }
  if (!robot_ || urdf_loaded_ != urdf) {
    if (resource_dir_.empty()) {
      throw std::invalid_argument("no resource location was given and none could be found");
    }
    const std::string path = (std::filesystem::path(resource_dir_) / urdf).string();
    robot_ = load_robot(path);
    urdf_loaded_ = urdf;
  }
  const double gravity = f64_[slot(Var::kGravity)];
  if (!(gravity >= 0.0 && gravity <= 100.0)) {
    throw std::invalid_argument("parameter gravity = " + fmt_double(gravity) +
                                " must be in [0, 100] m/s2");
  }
  const estimator::EstimatorParams params = params_from_values();
  const model::RotorModel rotors = rotor_model_from(i32_);
  pipeline_ = rotors == model::RotorModel::kLumped
                  ? std::make_unique<InProcessEstimator>(
                        model::approximate_rotors(*robot_, model::RotorModel::kLumped), params,
                        gravity)
                  : std::make_unique<InProcessEstimator>(*robot_, params, gravity, rotors);
  if (const auto se = kalman_from(f64_, i32_, b_)) {
    pipeline_->use_trunk_filter(*se, Eigen::Vector3d(f64_[slot(Var::kKalmanP0X)],
                                                     f64_[slot(Var::kKalmanP0Y)],
                                                     f64_[slot(Var::kKalmanP0Z)]));
  }
}

SensorSample Instance::sample_from_inputs() const {
  SensorSample s;
  // Fixed-size copies (inlined; no memmove call per row on the per-tick path).
  const auto row = [this]<int N>(Var id, Eigen::Matrix<double, N, 1>& dst) {
    dst = Eigen::Map<const Eigen::Matrix<double, N, 1>>(f64_.data() + slot(id));
  };
  row(Var::kQuatWB, s.quat_WB);
  row(Var::kWB, s.w_B);
  row(Var::kPWB, s.p_WB);
  row(Var::kVWB, s.v_WB);
  row(Var::kFB, s.f_B);
  row(Var::kQJoint, s.q_joint);
  row(Var::kQdJoint, s.qd_joint);
  row(Var::kTauJoint, s.tau_joint);
  for (int i = 0; i < 4; ++i) s.phi[i] = f64_[slot(Var::kPhi) + i];
  for (int i = 0; i < 4; ++i) s.s_phi[i] = b_[slot(Var::kSPhi) + i];
  return s;
}

void Instance::publish(const estimator::EstimatorOutput& out) {
  for (int i = 0; i < estimator::kNumLegs; ++i) {
    const auto& leg = out.legs[i];
    f64_[slot(Var::kPContact) + i] = leg.p_contact;
    f64_[slot(Var::kPPhase) + i] = leg.p_phase;
    f64_[slot(Var::kPHeight) + i] = leg.p_height;
    f64_[slot(Var::kPForce) + i] = leg.p_force;
    f64_[slot(Var::kSigmaMinJ) + i] = leg.sigma_min_J_m;
    for (int a = 0; a < 3; ++a) f64_[slot(Var::kFHatW) + 3 * i + a] = leg.f_hat_W(a);
    i32_[slot(Var::kMode) + i] = static_cast<std::int32_t>(leg.mode);
    b_[slot(Var::kSHat) + i] = leg.s_hat;
    b_[slot(Var::kHoldFoot) + i] = leg.hold_foot;
    b_[slot(Var::kBalanceAvailable) + i] = leg.balance_available;
    b_[slot(Var::kExtendToGround) + i] = leg.extend_to_ground;
    b_[slot(Var::kForceRegularized) + i] = leg.force_regularized;
    b_[slot(Var::kForceValid) + i] = leg.force_valid;
  }
  b_[slot(Var::kResynced)] = out.resynced;
  const TrunkState& trunk = pipeline_->trunk_state();
  for (int a = 0; a < 3; ++a) {
    f64_[slot(Var::kPHatWB) + a] = trunk.p_WB(a);
    f64_[slot(Var::kVHatWB) + a] = trunk.v_WB(a);
  }
  if (out.tau_d.size() == 18) {
    std::copy_n(out.tau_d.data(), 18, f64_.begin() + slot(Var::kTauD));
  }
  i32_[slot(Var::kStatus)] = static_cast<std::int32_t>(out.status);
  i32_[slot(Var::kTransitions)] = out.transitions;
}

void Instance::log_transitions(int count) {
  if (count <= 0 || !log_enabled(LogCategory::kEvents) || !pipeline_) return;
  const auto& log_ring = pipeline_->estimator().transitions();
  const int n = std::min(count, log_ring.size());
  for (int k = log_ring.size() - n; k < log_ring.size(); ++k) {
    const auto& tr = log_ring[k];
    log(Status::kOk, LogCategory::kEvents,
        "t = " + fmt_double(tr.time_s) + " s: leg " + std::to_string(tr.leg) + " " +
            std::string(estimator::leg_mode_name(tr.from)) + " -> " +
            std::string(estimator::leg_mode_name(tr.to)));
  }
}

Status Instance::compute_current(std::string_view fn) {
  if (mode_ == kModeInitialization && initial_dirty_) {
    // Parameters may have changed: a fresh estimator for them.
    try {
      ensure_pipeline();
    } catch (const std::exception& e) {
      pipeline_.reset();
      computed_ = false;  // nothing is computed without a pipeline
      return error(fn, std::string("cannot initialize the estimator: ") + e.what());
    }
    initial_dirty_ = false;
    computed_ = false;
  }
  if (!pipeline_) return error(fn, "internal: estimator not initialized");
  if (computed_ && !inputs_dirty_) return computed_status_;
  if (computed_) pipeline_->rollback(checkpoint_);  // the sample's inputs changed: redo it
  pipeline_->save_checkpoint(checkpoint_);
  const auto& out = pipeline_->update(sample_time(), sample_from_inputs());
  publish(out);
  computed_ = true;
  inputs_dirty_ = false;
  computed_status_ = out.status == estimator::UpdateStatus::kOk ? Status::kOk : Status::kWarning;
  return computed_status_;
}

void Instance::uncompute() {
  if (computed_ && pipeline_) pipeline_->rollback(checkpoint_);
  computed_ = false;
}

Status Instance::commit_current(std::string_view fn) {
  const Status st = compute_current(fn);
  if (st == Status::kError) return st;
  const auto& out = pipeline_->output();
  if (st == Status::kWarning) {
    log(Status::kWarning, LogCategory::kStatusWarning,
        std::string(fn) + ": the estimator refused the sample at t = " +
            fmt_double(sample_time()) + " s (" +
            std::string(estimator::update_status_name(out.status)) +
            "; e.g. a quaternion of norm outside [0.5, 2]); the outputs keep their last values");
  } else {
    log_transitions(out.transitions);
  }
  return st;
}

Status Instance::setup_experiment(std::string_view fn, double start_time, bool stop_defined,
                                  double stop_time) {
  if (!allowed(fn, kModeInstantiated)) return Status::kError;
  if (!std::isfinite(start_time)) {
    return error(fn, "startTime = " + fmt_double(start_time) + " is not finite");
  }
  if (stop_defined && !(std::isfinite(stop_time) && stop_time >= start_time)) {
    return error(fn, "stopTime = " + fmt_double(stop_time) + " must be finite and not before startTime = " +
                         fmt_double(start_time));
  }
  t_start_ = start_time;
  t_comm_ = start_time;
  stop_defined_ = stop_defined;
  t_stop_ = stop_defined ? stop_time : 0.0;
  return Status::kOk;
}

Status Instance::enter_initialization(std::string_view fn) {
  if (!allowed(fn, kModeInstantiated)) return Status::kError;
  mode_ = kModeInitialization;
  initial_dirty_ = true;
  return Status::kOk;
}

Status Instance::exit_initialization(std::string_view fn) {
  if (!allowed(fn, kModeInitialization)) return Status::kError;
  // The sample set during initialization is the sample at startTime; it stays open (inputs
  // set again at startTime in step mode replace it) until the first doStep commits it.
  const Status st = compute_current(fn);
  if (st == Status::kError) return st;
  if (st == Status::kWarning) {
    log(Status::kWarning, LogCategory::kStatusWarning,
        std::string(fn) + ": the estimator refused the initial sample (" +
            std::string(estimator::update_status_name(pipeline_->output().status)) + ")");
  }
  steps_ = 0;
  t_comm_ = t_start_;
  mode_ = kModeStep;
  return st;
}

double Instance::time_tolerance(double t) const {
  // One sample period's millionth, plus a few rounding steps of t itself: an importer that
  // accumulates t += h and one that computes t0 + k h agree to within that.
  return 1e-6 * f64_[slot(Var::kSamplePeriod)] +
         16.0 * std::numeric_limits<double>::epsilon() * std::abs(t);
}

Status Instance::do_step(std::string_view fn, double t, double h) {
  if (!allowed(fn, kModeStep)) return Status::kError;
  const double dt = f64_[slot(Var::kSamplePeriod)];
  if (!std::isfinite(h) || std::abs(h - dt) > 1e-9 * dt) {
    return error(fn, "communicationStepSize = " + fmt_double(h) +
                         " s: this FMU has a fixed communication step equal to its parameter "
                         "sample_period = " + fmt_double(dt) + " s");
  }
  if (!std::isfinite(t) || std::abs(t - t_comm_) > time_tolerance(t_comm_)) {
    return error(fn, "currentCommunicationPoint = " + fmt_double(t) +
                         " s is not the FMU's current time " + fmt_double(t_comm_) +
                         " s (the previous communication point plus its step size)");
  }
  if (stop_defined_ && t + h > t_stop_ + time_tolerance(t_stop_)) {
    return error(fn, "doStep(" + fmt_double(t) + ", " + fmt_double(h) +
                         ") would go past the stopTime = " + fmt_double(t_stop_) +
                         " s given at initialization");
  }
  // Commit the sample at t (computed now if no output was read since its inputs were set).
  const Status st = commit_current(fn);
  if (st == Status::kError) return st;
  ++steps_;  // a refused sample still ends the step (the estimator continues with the next)
  computed_ = false;
  t_comm_ = t + h;
  return st;
}

Status Instance::terminate(std::string_view fn) {
  if (!allowed(fn, kModeStep)) return Status::kError;
  mode_ = kModeTerminated;
  return Status::kOk;
}

Status Instance::reset(std::string_view fn) {
  if (!allowed(fn, kModeAny & ~kModeFatal)) return Status::kError;
  mode_ = kModeInstantiated;
  t_start_ = 0.0;
  t_comm_ = 0.0;
  stop_defined_ = false;
  t_stop_ = 0.0;
  steps_ = 0;
  initial_dirty_ = true;
  computed_ = false;
  inputs_dirty_ = true;
  pipeline_.reset();
  load_start_values();
  return Status::kOk;
}

Status Instance::resolve(std::string_view fn, VarType type, const std::uint32_t* vrs,
                         std::size_t nvr, std::size_t n_values, bool for_set,
                         std::vector<Resolved>& out) const {
  out.clear();
  if (nvr == 0) return Status::kOk;
  if (vrs == nullptr) return error(fn, "valueReferences is NULL");
  std::size_t total = 0;
  for (std::size_t i = 0; i < nvr; ++i) {
    const std::uint32_t vr = vrs[i];
    if (vr > kLayout.max_vr || kVrIndex[vr].row < 0 ||
        (fmi_version_ == 3 && kVrIndex[vr].element != 0)) {
      return error(fn, "unknown value reference " + std::to_string(vr));
    }
    const auto& e = kVrIndex[vr];
    const auto& v = kVariables[e.row];
    // Names are built only for messages (this is the per-tick path).
    const auto vname = [&] {
      return fmi_version_ == 2 ? scalar_name(v, e.element) : std::string(v.name);
    };
    if (v.type != type) {
      return error(fn, "value reference " + std::to_string(vr) + " ('" + vname() +
                           "') is of type " + std::string(type_name(v.type)) + ", not " +
                           std::string(type_name(type)));
    }
    if (for_set) {
      if (v.causality == Causality::kOutput || v.causality == Causality::kIndependent) {
        return error(fn, "'" + vname() + "' is " + std::string(causality_name(v.causality)) +
                             " and cannot be set");
      }
      if (v.causality == Causality::kParameter &&
          (mode_ & (kModeInstantiated | kModeInitialization)) == 0) {
        return error(fn, "parameter '" + vname() + "' has variability fixed: set it before " +
                             "ExitInitializationMode (mode is " +
                             std::string(mode_name(mode_)) + ")");
      }
    }
    const int count = fmi_version_ == 2 ? 1 : v.elements();
    out.push_back({e.row, fmi_version_ == 2 ? e.element : 0, count});
    total += static_cast<std::size_t>(count);
  }
  if (total != n_values) {
    return error(fn, "nValues = " + std::to_string(n_values) + " but the value references " +
                         "address " + std::to_string(total) + " values");
  }
  return Status::kOk;
}

// The get fast path: the status, or -1 for "take the slow path" (nothing was changed in the
// instance; `values` may have been written, which a refused call leaves unspecified).
template <class T>
int Instance::fast_get(std::string_view fn, VarType type, const std::uint32_t* vrs, std::size_t nvr,
                       T* values, std::size_t n_values) {
  const auto want = static_cast<std::uint8_t>(type);
  const auto load = [&](int index) -> T {
    if constexpr (std::is_same_v<T, double>) {
      return f64_[index];
    } else if constexpr (std::is_same_v<T, bool>) {
      return b_[index];
    } else {  // int: FMI 2 Integer or Boolean, FMI 3 Int32
      return type == VarType::kBoolean ? (b_[index] ? 1 : 0) : static_cast<T>(i32_[index]);
    }
  };
  // Loads n values from storage index `index` (rows are contiguous in storage).
  const auto load_row = [&](int index, T* v, std::size_t n) {
    if constexpr (std::is_same_v<T, double>) {
      std::memcpy(v, &f64_[index], n * sizeof(double));
    } else if constexpr (std::is_same_v<T, bool>) {
      std::memcpy(v, &b_[index], n * sizeof(bool));
    } else {
      for (std::size_t j = 0; j < n; ++j) v[j] = load(index + static_cast<int>(j));
    }
  };
  std::uint8_t seen = 0;    // causality bits of the addressed variables
  if (fmi_version_ == 2) {  // one value per vr
    const VrAccess* acc = kAccess2.data();
    if (nvr != n_values) return -1;
    if (stale()) {
      // Outputs are computed from the inputs set so far (direct feedthrough): validate
      // everything before that.
      for (std::size_t i = 0; i < nvr; ++i) {
        const VrAccess& a = access(acc, vrs[i]);
        if (a.type != want) return -1;
        seen |= a.flags;
      }
      if ((seen & kAccOutput) != 0 && compute_current(fn) == Status::kError)
        return static_cast<int>(Status::kError);
    }
    // One pass over the runs of consecutive references: validate and copy.
    for (std::size_t i = 0; i < nvr;) {
      const std::uint32_t vr = vrs[i];
      const VrAccess& a = access(acc, vr);
      if (a.type != want) return -1;
      if constexpr (std::is_same_v<T, double>) {
        if ((a.flags & kAccIndependent) != 0) {  // time is computed, not stored
          values[i++] = time();
          continue;
        }
      }
      const std::size_t n = run_length(vrs + i, std::min<std::size_t>(a.span, nvr - i), vr);
      load_row(a.index, values + i, n);
      i += n;
    }
    return static_cast<int>(Status::kOk);
  }
  // FMI 3: whole rows; validate (so no row is read beyond n_values), then copy.
  const VrAccess* acc = kAccess3.data();
  std::size_t k = 0;
  for (std::size_t i = 0; i < nvr; ++i) {
    const VrAccess& a = access(acc, vrs[i]);
    if (a.type != want || a.count > n_values - k) return -1;
    seen |= a.flags;
    k += a.count;
  }
  if (k != n_values) return -1;
  if (stale() && (seen & kAccOutput) != 0 && compute_current(fn) == Status::kError)
    return static_cast<int>(Status::kError);
  k = 0;
  for (std::size_t i = 0; i < nvr; ++i) {
    const VrAccess& a = acc[vrs[i]];
    if constexpr (std::is_same_v<T, double>) {
      if ((a.flags & kAccIndependent) != 0) {  // time is computed, not stored
        values[k++] = time();
        continue;
      }
    }
    load_row(a.index, values + k, a.count);
    k += a.count;
  }
  return static_cast<int>(Status::kOk);
}

template <class T>
Status Instance::get(std::string_view fn, VarType type, const std::uint32_t* vrs, std::size_t nvr,
                     T* values, std::size_t n_values) {
  if (!allowed(fn, kGetModes)) return Status::kError;
  // Fast path (every tick): no allocation, no message building. Anything unusual (NULL
  // arrays, a refused reference, a count mismatch) takes the slow path below, which
  // validates from scratch and logs the message.
  if constexpr (!std::is_same_v<T, const char*>) {  // strings: slow path only
    if (vrs != nullptr && values != nullptr) {
      const int st = fast_get(fn, type, vrs, nvr, values, n_values);
      if (st >= 0) return static_cast<Status>(st);
    }
  }
  // Slow path: full validation with messages.
  std::vector<Resolved> res;
  const Status st = resolve(fn, type, vrs, nvr, n_values, false, res);
  if (st != Status::kOk) return st;
  if (nvr > 0 && values == nullptr) return error(fn, "values is NULL");
  if (stale()) {
    bool wants_output = false;
    for (const Resolved& r : res) wants_output |= kVariables[r.row].causality == Causality::kOutput;
    if (wants_output && compute_current(fn) == Status::kError) return Status::kError;
  }
  std::size_t k = 0;
  for (const Resolved& r : res) {
    const int base = kLayout.slot[r.row] + r.element;
    for (int j = 0; j < r.count; ++j, ++k) {
      if constexpr (std::is_same_v<T, double>) {
        values[k] = r.row == static_cast<int>(Var::kTime) ? time() : f64_[base + j];
      } else if constexpr (std::is_same_v<T, const char*>) {
        values[k] = s_[base + j].c_str();
      } else if constexpr (std::is_same_v<T, bool>) {
        values[k] = b_[base + j];
      } else {  // int: FMI 2 Integer or Boolean, FMI 3 Int32
        values[k] = type == VarType::kBoolean ? (b_[base + j] ? 1 : 0)
                                              : static_cast<T>(i32_[base + j]);
      }
    }
  }
  return Status::kOk;
}

// The set fast path: validates every reference and value first (a refused call changes
// nothing), then stores. False: nothing was changed, take the slow path.
template <class T>
bool Instance::fast_set(VarType type, const std::uint32_t* vrs, std::size_t nvr, const T* values,
                        std::size_t n_values) {
  const auto want = static_cast<std::uint8_t>(type);
  const std::uint8_t deny =
      kAccOutput | kAccIndependent |
      ((mode_ & (kModeInstantiated | kModeInitialization)) != 0 ? 0 : kAccParameter);
  const auto store = [&](int index, T v) {
    if constexpr (std::is_same_v<T, double>) {
      f64_[index] = v;
    } else if constexpr (std::is_same_v<T, bool>) {
      b_[index] = v;
    } else if (type == VarType::kBoolean) {
      b_[index] = v != 0;
    } else {
      i32_[index] = static_cast<std::int32_t>(v);
    }
  };
  // Stores n values at storage index `index` (rows are contiguous in storage).
  const auto store_row = [&](int index, const T* v, std::size_t n) {
    if constexpr (std::is_same_v<T, double>) {
      std::memcpy(&f64_[index], v, n * sizeof(double));
    } else {
      for (std::size_t j = 0; j < n; ++j) store(index + static_cast<int>(j), v[j]);
    }
  };
  if (fmi_version_ == 2) {  // one value per vr, mostly in runs of consecutive references
    const VrAccess* acc = kAccess2.data();
    if (nvr != n_values) return false;
    // Validate each run by its first reference; keep the first runs for the copy.
    struct Run {
      std::uint32_t begin, n;
    };
    std::array<Run, 32> runs;
    std::size_t n_runs = 0, covered = 0;
    for (std::size_t i = 0; i < nvr;) {
      const std::uint32_t vr = vrs[i];
      const VrAccess& a = access(acc, vr);
      if (a.type != want || (a.flags & deny) != 0) return false;
      const std::size_t n = run_length(vrs + i, std::min<std::size_t>(a.span, nvr - i), vr);
      if (n_runs < runs.size()) {
        runs[n_runs++] = {static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(n)};
        covered = i + n;
      }
      i += n;
    }
    if constexpr (std::is_same_v<T, double>) {
      if (!all_finite(values, n_values)) return false;
    }
    for (std::size_t r = 0; r < n_runs; ++r) {
      store_row(acc[vrs[runs[r].begin]].index, values + runs[r].begin, runs[r].n);
    }
    for (std::size_t i = covered; i < nvr;) {  // beyond the kept runs
      const std::uint32_t vr = vrs[i];
      const VrAccess& a = acc[vr];
      const std::size_t n = run_length(vrs + i, std::min<std::size_t>(a.span, nvr - i), vr);
      store_row(a.index, values + i, n);
      i += n;
    }
    return true;
  }
  // FMI 3: whole rows.
  const VrAccess* acc = kAccess3.data();
  std::size_t k = 0;
  for (std::size_t i = 0; i < nvr; ++i) {
    const VrAccess& a = access(acc, vrs[i]);
    if (a.type != want || (a.flags & deny) != 0 || a.count > n_values - k) return false;
    k += a.count;
  }
  if (k != n_values) return false;
  if constexpr (std::is_same_v<T, double>) {
    if (!all_finite(values, n_values)) return false;
  }
  k = 0;
  for (std::size_t i = 0; i < nvr; ++i) {
    const VrAccess& a = acc[vrs[i]];
    store_row(a.index, values + k, a.count);
    k += a.count;
  }
  return true;
}

template <class T>
Status Instance::set(std::string_view fn, VarType type, const std::uint32_t* vrs, std::size_t nvr,
                     const T* values, std::size_t n_values) {
  if (!allowed(fn, kSetModes)) return Status::kError;
  // Fast path (every tick): no allocation, no message building. Any refusal re-runs the
  // slow path below, which validates from scratch and logs the message.
  if constexpr (!std::is_same_v<T, const char*>) {  // strings: slow path only
    if (vrs != nullptr && values != nullptr && fast_set(type, vrs, nvr, values, n_values)) {
      if (nvr > 0) note_set();
      return Status::kOk;
    }
  }
  // Slow path: full validation with messages.
  std::vector<Resolved> res;
  const Status st = resolve(fn, type, vrs, nvr, n_values, true, res);
  if (st != Status::kOk) return st;
  if (nvr > 0 && values == nullptr) return error(fn, "values is NULL");
  // Check every value first: a refused call changes nothing.
  std::size_t k = 0;
  for (const Resolved& r : res) {
    const VariableDef& v = kVariables[r.row];
    for (int j = 0; j < r.count; ++j, ++k) {
      if constexpr (std::is_same_v<T, double>) {
        if (!std::isfinite(values[k])) {
          return error(fn, "'" + scalar_name(v, r.element + j) + "' = " + fmt_double(values[k]) +
                               " is not finite; the value was not set");
        }
      } else if constexpr (std::is_same_v<T, const char*>) {
        if (values[k] == nullptr) {
          return error(fn, "'" + std::string(v.name) + "': string value is NULL");
        }
      }
    }
  }
  k = 0;
  for (const Resolved& r : res) {
    const int base = kLayout.slot[r.row] + r.element;
    for (int j = 0; j < r.count; ++j, ++k) {
      if constexpr (std::is_same_v<T, double>) {
        f64_[base + j] = values[k];
      } else if constexpr (std::is_same_v<T, const char*>) {
        s_[base + j] = values[k];
      } else if constexpr (std::is_same_v<T, bool>) {
        b_[base + j] = values[k];
      } else {
        if (type == VarType::kBoolean) {
          b_[base + j] = values[k] != 0;
        } else {
          i32_[base + j] = static_cast<std::int32_t>(values[k]);
        }
      }
    }
  }
  if (nvr > 0) note_set();
  return Status::kOk;
}

// Explicit instantiations for the C layers.
template Status Instance::get<double>(std::string_view, VarType, const std::uint32_t*,
                                      std::size_t, double*, std::size_t);
template Status Instance::get<int>(std::string_view, VarType, const std::uint32_t*, std::size_t,
                                   int*, std::size_t);
template Status Instance::get<bool>(std::string_view, VarType, const std::uint32_t*,
                                    std::size_t, bool*, std::size_t);
template Status Instance::get<const char*>(std::string_view, VarType, const std::uint32_t*,
                                           std::size_t, const char**, std::size_t);
template Status Instance::set<double>(std::string_view, VarType, const std::uint32_t*,
                                      std::size_t, const double*, std::size_t);
template Status Instance::set<int>(std::string_view, VarType, const std::uint32_t*, std::size_t,
                                   const int*, std::size_t);
template Status Instance::set<bool>(std::string_view, VarType, const std::uint32_t*,
                                    std::size_t, const bool*, std::size_t);
template Status Instance::set<const char*>(std::string_view, VarType, const std::uint32_t*,
                                           std::size_t, const char* const*, std::size_t);

// ---- FMU state ----

// Layout: a header {magic, format, FMI version, token hash, payload size, payload FNV-1a
// hash}, then the payload {mode, startTime, communication point, sample index, initialization
// flag, the value storage, the estimator's state}. The state saved is the committed one: an
// estimate computed but not yet committed by doStep is undone first (the next read computes
// it again, bit-identically).
std::vector<std::uint8_t> Instance::save() {
  uncompute();
  Writer w;
  w.put(mode_);
  w.put(t_start_);
  w.put(t_comm_);
  w.put<std::uint8_t>(stop_defined_ ? 1 : 0);
  w.put(t_stop_);
  w.put(steps_);
  w.put<std::uint8_t>(initial_dirty_ ? 1 : 0);
  w.put_bytes(f64_.data(), sizeof(double) * f64_.size());
  w.put_bytes(i32_.data(), sizeof(std::int32_t) * i32_.size());
  for (bool b : b_) w.put<std::uint8_t>(b ? 1 : 0);
  for (const auto& s : s_) w.put_string(s);
  w.put<std::uint8_t>(pipeline_ ? 1 : 0);
  if (pipeline_) {
    const std::vector<double> est = pipeline_->estimator().serialize();
    w.put<std::uint64_t>(est.size());
    w.put_bytes(est.data(), sizeof(double) * est.size());
    const std::vector<double> kf = pipeline_->serialize_trunk_filter();
    w.put<std::uint64_t>(kf.size());
    w.put_bytes(kf.data(), sizeof(double) * kf.size());
  }
  Writer h;
  h.put(kStateMagic);
  h.put(kStateFormat);
  h.put<std::uint32_t>(static_cast<std::uint32_t>(fmi_version_));
  h.put(token_hash());
  h.put<std::uint64_t>(w.out.size());
  h.put(fnv1a(w.out.data(), w.out.size()));
  h.put_bytes(w.out.data(), w.out.size());
  return std::move(h.out);
}

// Checks a whole saved state (header, size, hash, every field, the estimator's part against
// an estimator built for the saved parameters) without touching this instance; throws
// std::invalid_argument naming what is wrong.
Instance::ParsedState Instance::parse_state(const std::uint8_t* data, std::size_t size) const {
  Reader r{data, size};
  if (r.get<std::uint64_t>() != kStateMagic) throw std::invalid_argument("not a footfall FMU state");
  const auto format = r.get<std::uint32_t>();
  if (format != kStateFormat) {
    throw std::invalid_argument("FMU state format " + std::to_string(format) + ", this FMU reads " +
                                std::to_string(kStateFormat));
  }
  if (r.get<std::uint32_t>() != static_cast<std::uint32_t>(fmi_version_))
    throw std::invalid_argument("FMU state of another FMI version");
  if (r.get<std::uint64_t>() != token_hash())
    throw std::invalid_argument("FMU state of another model (instantiation token differs)");
  const auto payload = r.get<std::uint64_t>();
  const auto hash = r.get<std::uint64_t>();
  if (payload != size - r.pos) {
    throw std::invalid_argument("FMU state has " + std::to_string(size) + " bytes, its header says " +
                                std::to_string(payload + r.pos) +
                                (payload > size - r.pos ? " (truncated)" : " (trailing bytes)"));
  }
  if (fnv1a(data + r.pos, payload) != hash)
    throw std::invalid_argument("FMU state is corrupted (its hash does not match)");
  ParsedState ps;
  ps.mode = r.get<std::uint32_t>();
  if (ps.mode == 0 || (ps.mode & (ps.mode - 1)) != 0 || (ps.mode & kModeAny) == 0)
    throw std::invalid_argument("FMU state has an invalid mode");
  ps.t_start = r.get<double>();
  ps.t_comm = r.get<double>();
  ps.stop_defined = r.get<std::uint8_t>() != 0;
  ps.t_stop = r.get<double>();
  ps.steps = r.get<std::uint64_t>();
  ps.initial_dirty = r.get<std::uint8_t>() != 0;
  r.get_bytes(ps.f64.data(), sizeof(double) * ps.f64.size());
  r.get_bytes(ps.i32.data(), sizeof(std::int32_t) * ps.i32.size());
  for (auto& x : ps.b) x = r.get<std::uint8_t>() != 0;
  for (auto& x : ps.s) x = r.get_string();
  ps.has_pipeline = r.get<std::uint8_t>() != 0;
  if (ps.has_pipeline) {
    const auto n = r.get<std::uint64_t>();
    if (n > (size - r.pos) / sizeof(double)) throw std::invalid_argument("FMU state is truncated");
    ps.est.resize(n);
    r.get_bytes(ps.est.data(), sizeof(double) * n);
    const auto nk = r.get<std::uint64_t>();
    if (nk > (size - r.pos) / sizeof(double)) throw std::invalid_argument("FMU state is truncated");
    ps.kalman.resize(nk);
    r.get_bytes(ps.kalman.data(), sizeof(double) * nk);
  }
  if (r.pos != size) throw std::invalid_argument("FMU state has trailing bytes");
  // What the setters refuse, a state must not bring in either (every state this FMU saves
  // passes): a non-finite time, input or parameter. (A NaN start time, say, made doStep
  // accept any communication point and the estimator refuse every sample; a state saved
  // before initialization could carry NaN parameters into initialization mode.)
  if (!std::isfinite(ps.t_start) || !std::isfinite(ps.t_comm) || !std::isfinite(ps.t_stop))
    throw std::invalid_argument("FMU state has a non-finite time");
  for (const VariableDef& v : kVariables) {
    if (v.type != VarType::kFloat64 ||
        (v.causality != Causality::kInput && v.causality != Causality::kParameter))
      continue;
    for (int e = 0; e < v.elements(); ++e) {
      if (!std::isfinite(ps.f64[kLayout.slot[static_cast<int>(v.id)] + e])) {
        throw std::invalid_argument("FMU state holds a non-finite value of '" + scalar_name(v, e) +
                                    "'");
      }
    }
  }
  if (ps.has_pipeline) {  // the estimator's part, against the saved parameters
    estimator::Estimator trial(params_from(ps.f64, ps.i32, ps.b));
    trial.deserialize(ps.est);
    const auto se = kalman_from(ps.f64, ps.i32, ps.b);
    if (!se && !ps.kalman.empty())
      throw std::invalid_argument("FMU state has a Kalman filter state but trunk_state_source = 0");
    if (se) {  // the filter's state, then the four leg trusts in [0, 1]
      if (ps.kalman.size() < estimator::kNumLegs)
        throw std::invalid_argument("FMU state lacks the Kalman filter's state");
      const std::size_t n = ps.kalman.size() - estimator::kNumLegs;
      estimator::StateEstimator kf(*se);
      kf.deserialize(std::span<const double>(ps.kalman).first(n));
      for (std::size_t i = n; i < ps.kalman.size(); ++i)
        if (!(ps.kalman[i] >= 0.0 && ps.kalman[i] <= 1.0))
          throw std::invalid_argument("FMU state has a leg trust outside [0, 1]");
    }
  }
  return ps;
}

void Instance::restore(const std::uint8_t* data, std::size_t size) {
  ParsedState ps = parse_state(data, size);
  // Build the pipeline for the saved parameters on a copy of the values, then commit.
  std::swap(f64_, ps.f64);
  std::swap(i32_, ps.i32);
  std::swap(b_, ps.b);
  std::swap(s_, ps.s);
  std::unique_ptr<InProcessEstimator> old = std::move(pipeline_);
  try {
    if (ps.has_pipeline) {
      ensure_pipeline();
      pipeline_->estimator().deserialize(ps.est);
      pipeline_->deserialize_trunk_filter(ps.kalman);
    }
  } catch (...) {
    std::swap(f64_, ps.f64);
    std::swap(i32_, ps.i32);
    std::swap(b_, ps.b);
    std::swap(s_, ps.s);
    pipeline_ = std::move(old);
    throw;
  }
  mode_ = ps.mode;
  t_start_ = ps.t_start;
  t_comm_ = ps.t_comm;
  stop_defined_ = ps.stop_defined;
  t_stop_ = ps.t_stop;
  steps_ = ps.steps;
  initial_dirty_ = ps.initial_dirty;
  computed_ = false;  // the outputs of the open sample are computed again when read
  inputs_dirty_ = true;
}

Instance::Snapshot* Instance::find_snapshot(void* handle) const {
  for (const auto& s : snapshots_) {
    if (s.get() == handle) return s.get();
  }
  return nullptr;
}

Status Instance::get_state(std::string_view fn, void** state) {
  if (!allowed(fn, kStateModes)) return Status::kError;
  if (state == nullptr) return error(fn, "FMUState pointer is NULL");
  Snapshot* target = nullptr;
  if (*state != nullptr) {
    target = find_snapshot(*state);
    if (target == nullptr) return error(fn, "*FMUState is not a state of this instance");
  }
  std::vector<std::uint8_t> bytes = save();
  if (target == nullptr) {
    snapshots_.push_back(std::make_unique<Snapshot>());
    target = snapshots_.back().get();
  }
  target->bytes = std::move(bytes);
  *state = target;
  return Status::kOk;
}

Status Instance::set_state(std::string_view fn, void* state) {
  if (!allowed(fn, kStateModes)) return Status::kError;
  Snapshot* s = find_snapshot(state);
  if (s == nullptr) return error(fn, "FMUState is NULL or not a state of this instance");
  try {
    restore(s->bytes.data(), s->bytes.size());
  } catch (const std::exception& e) {
    return error(fn, std::string("cannot restore the state: ") + e.what());
  }
  return Status::kOk;
}

Status Instance::free_state(std::string_view fn, void** state) {
  if (state == nullptr) return error(fn, "FMUState pointer is NULL");
  if (*state == nullptr) return Status::kOk;  // freeing NULL is a no-op
  const auto it = std::find_if(snapshots_.begin(), snapshots_.end(),
                               [&](const auto& p) { return p.get() == *state; });
  if (it == snapshots_.end()) {
    return error(fn, "FMUState is not a state of this instance (already freed?)");
  }
  snapshots_.erase(it);
  *state = nullptr;
  return Status::kOk;
}

Status Instance::serialized_size(std::string_view fn, void* state, std::size_t* size) {
  if (!allowed(fn, kStateModes)) return Status::kError;
  const Snapshot* s = find_snapshot(state);
  if (s == nullptr) return error(fn, "FMUState is NULL or not a state of this instance");
  if (size == nullptr) return error(fn, "size is NULL");
  *size = s->bytes.size();
  return Status::kOk;
}

Status Instance::serialize(std::string_view fn, void* state, std::uint8_t* out, std::size_t size) {
  if (!allowed(fn, kStateModes)) return Status::kError;
  const Snapshot* s = find_snapshot(state);
  if (s == nullptr) return error(fn, "FMUState is NULL or not a state of this instance");
  if (out == nullptr) return error(fn, "serializedState is NULL");
  if (size != s->bytes.size()) {
    return error(fn, "size = " + std::to_string(size) + " but the state needs " +
                         std::to_string(s->bytes.size()) + " bytes (SerializedFMUStateSize)");
  }
  std::memcpy(out, s->bytes.data(), size);
  return Status::kOk;
}

Status Instance::deserialize(std::string_view fn, const std::uint8_t* in, std::size_t size,
                             void** state) {
  if (!allowed(fn, kStateModes)) return Status::kError;
  if (state == nullptr || (in == nullptr && size > 0)) return error(fn, "NULL argument");
  Snapshot* target = nullptr;
  if (*state != nullptr) {
    target = find_snapshot(*state);
    if (target == nullptr) return error(fn, "*FMUState is not a state of this instance");
  }
  // Validate the whole buffer now (size, hash, every field, the estimator's part), so a
  // truncated, padded or corrupted state is refused here and not only at SetFMUState.
  try {
    (void)parse_state(in, size);
  } catch (const std::exception& e) {
    return error(fn, std::string("cannot deserialize: ") + e.what());
  }
  if (target == nullptr) {
    snapshots_.push_back(std::make_unique<Snapshot>());
    target = snapshots_.back().get();
  }
  target->bytes.assign(in, in + size);
  *state = target;
  return Status::kOk;
}

}  // namespace footfall::fmu
