// The model-independent part of the slave (slave.hpp: the conventions).
#include "slave.hpp"

#include <dlfcn.h>

#include <filesystem>
#include <sstream>

namespace footfall::fmu {

std::string_view type_name(VarType t) {
  switch (t) {
    case VarType::kFloat64:
      return "Float64";
    case VarType::kInt32:
      return "Int32";
    case VarType::kBoolean:
      return "Boolean";
    case VarType::kString:
      return "String";
  }
  return "?";
}

std::string fmt_double(double v) {
  std::ostringstream os;
  os.precision(17);
  os << v;
  return os.str();
}

bool safe_relative_path(const std::string& s) {
  if (s.empty() || s.front() == '/') return false;
  for (const auto& part : std::filesystem::path(s)) {
    if (part == "..") return false;
  }
  return true;
}

namespace slave_detail {

std::uint64_t fnv1a(const std::uint8_t* p, std::size_t n) {
  std::uint64_t h = 14695981039346656037ull;
  for (std::size_t i = 0; i < n; ++i) {
    h ^= p[i];
    h *= 1099511628211ull;
  }
  return h;
}

std::string library_dir() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&library_dir), &info) == 0 || info.dli_fname == nullptr)
    return {};
  return std::filesystem::path(info.dli_fname).parent_path().string();
}

}  // namespace slave_detail

std::string_view mode_name(std::uint32_t mode) {
  switch (mode) {
    case kModeInstantiated:
      return "Instantiated";
    case kModeInitialization:
      return "InitializationMode";
    case kModeStep:
      return "StepMode";
    case kModeTerminated:
      return "Terminated";
    case kModeError:
      return "Error";
    case kModeFatal:
      return "Fatal";
    case kModeConfiguration:
      return "ConfigurationMode";
    default:
      return "?";
  }
}

SlaveBase::SlaveBase(int fmi_version, std::string name, std::string resource_dir, LogSink sink,
                     void* sink_context, bool logging_on)
    : fmi_version_(fmi_version),
      name_(std::move(name)),
      resource_dir_(std::move(resource_dir)),
      sink_(sink),
      sink_context_(sink_context) {
  for (int i = 0; i < kNumLogCategories; ++i) enabled_[i] = follows_logging_on(i) ? logging_on : true;
  if (resource_dir_.empty()) {
    const std::string lib = slave_detail::library_dir();
    if (!lib.empty())
      resource_dir_ = (std::filesystem::path(lib) / ".." / ".." / "resources").string();
  }
}

void SlaveBase::log(Status status, LogCategory category, const std::string& message) const {
  if (sink_ == nullptr || !enabled_[static_cast<int>(category)]) return;
  sink_(sink_context_, status, kLogCategories[static_cast<int>(category)].name.data(),
        message.c_str());
}

Status SlaveBase::error(std::string_view fn, const std::string& message) const {
  message_.assign(fn);
  message_ += ": ";
  message_ += message;
  log(Status::kError, LogCategory::kStatusError, message_);
  return Status::kError;
}

bool SlaveBase::refuse_mode(std::string_view fn, std::uint32_t allowed_modes) const {
  std::string allowed_list;
  for (std::uint32_t m = 1; m <= kModeConfiguration; m <<= 1) {
    if ((allowed_modes & m) == 0) continue;
    if (!allowed_list.empty()) allowed_list += ", ";
    allowed_list += mode_name(m);
  }
  error(fn, "not allowed in mode " + std::string(mode_name(mode_)) +
                " (allowed in: " + allowed_list + ")");
  return false;
}

void SlaveBase::log_call_always(std::string_view fn, Status status) const {
  std::string m(fn);
  m += "()";
  log(status, LogCategory::kCalls, m);
}

Status SlaveBase::set_debug_logging(bool on, std::size_t n, const char* const* categories) {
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
      enabled_[c] = follows_logging_on(c) ? on : true;
    } else if (which[c] != 0) {
      enabled_[c] = on;
    }
  }
  return Status::kOk;
}

Status SlaveBase::discard(std::string_view fn, const std::string& message) const {
  message_.assign(fn);
  message_ += ": ";
  message_ += message;
  log(Status::kDiscard, LogCategory::kStatusDiscard, message_);
  return Status::kDiscard;
}

Status SlaveBase::setup_experiment(std::string_view fn, double start_time, bool stop_defined,
                                   double stop_time) {
  if (!allowed(fn, kModeInstantiated)) return Status::kError;
  if (!std::isfinite(start_time)) {
    return error(fn, "startTime = " + fmt_double(start_time) + " is not finite");
  }
  if (stop_defined && !(std::isfinite(stop_time) && stop_time >= start_time)) {
    return error(fn, "stopTime = " + fmt_double(stop_time) +
                         " must be finite and not before startTime = " + fmt_double(start_time));
  }
  t_start_ = start_time;
  t_comm_ = start_time;
  stop_defined_ = stop_defined;
  t_stop_ = stop_defined ? stop_time : 0.0;
  return Status::kOk;
}

double SlaveBase::time_tolerance(double t, double step) const {
  // One step's millionth, plus a few rounding steps of t itself: an importer that
  // accumulates t += h and one that computes t0 + k h agree to within that.
  return 1e-6 * step + 16.0 * std::numeric_limits<double>::epsilon() * std::abs(t);
}

Status SlaveBase::check_step(std::string_view fn, double t, double h, double step,
                             std::string_view step_source) const {
  if (!std::isfinite(h) || std::abs(h - step) > 1e-9 * step) {
    return error(fn, "communicationStepSize = " + fmt_double(h) +
                         " s: this FMU has a fixed communication step equal to " +
                         std::string(step_source) + " = " + fmt_double(step) + " s");
  }
  if (!std::isfinite(t) || std::abs(t - t_comm_) > time_tolerance(t_comm_, step)) {
    return error(fn, "currentCommunicationPoint = " + fmt_double(t) +
                         " s is not the FMU's current time " + fmt_double(t_comm_) +
                         " s (the previous communication point plus its step size)");
  }
  if (stop_defined_ && t + h > t_stop_ + time_tolerance(t_stop_, step)) {
    return error(fn, "doStep(" + fmt_double(t) + ", " + fmt_double(h) +
                         ") would go past the stopTime = " + fmt_double(t_stop_) +
                         " s given at initialization");
  }
  return Status::kOk;
}

Status SlaveBase::terminate(std::string_view fn) {
  if (!allowed(fn, kModeStep)) return Status::kError;
  mode_ = kModeTerminated;
  return Status::kOk;
}

void SlaveBase::reset_clock() {
  t_start_ = 0.0;
  t_comm_ = 0.0;
  stop_defined_ = false;
  t_stop_ = 0.0;
  steps_ = 0;
}

}  // namespace footfall::fmu
