#include "footfall/fmu/slot_estimator.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>

namespace footfall::fmu {
namespace {

namespace fe = footfall::estimator;

// clang-format off
constexpr std::array<SlotPort, 10> kInputs = {{
  {"q_joint", SlotType::kFloat64, 12, 0, false, false, "joint angles [rad]"},
  {"qd_joint", SlotType::kFloat64, 12, 0, false, false, "joint rates [rad/s]"},
  {"tau_joint", SlotType::kFloat64, 12, 0, false, false, "joint torques over (t - h, t] [N m]"},
  {"quat_WB", SlotType::kFloat64, 4, 0, false, false, "trunk attitude R_WB (w, x, y, z)"},
  {"w_B", SlotType::kFloat64, 3, 0, false, false, "trunk angular rate, trunk axes [rad/s]"},
  {"p_WB", SlotType::kFloat64, 3, 0, false, false, "trunk position, World [m]"},
  {"v_WB", SlotType::kFloat64, 3, 0, false, false, "trunk velocity, World [m/s]"},
  {"f_B", SlotType::kFloat64, 3, 0, false, false, "accelerometer, trunk axes [m/s^2]"},
  {"phi", SlotType::kFloat64, 4, 0, false, false, "scheduled subphase per leg"},
  {"s_phi", SlotType::kBoolean, 4, 0, false, false, "scheduled contact per leg"},
}};
constexpr std::array<SlotPort, static_cast<int>(SlotOutput::kCount)> kOutputs = {{
  {"s_hat", SlotType::kBoolean, 4, 0, true, true, "contact estimate per leg"},
  {"p_contact", SlotType::kFloat64, 4, 0, false, false, "contact probability per leg"},
  {"p_phase", SlotType::kFloat64, 4, 0, false, false, "phase-model probability per leg"},
  {"p_height", SlotType::kFloat64, 4, 0, false, false, "height-model probability per leg"},
  {"p_force", SlotType::kFloat64, 4, 0, false, false, "force-model probability per leg"},
  {"f_hat_W", SlotType::kFloat64, 4, 3, false, false, "foot force per leg, World [N]"},
  {"mode", SlotType::kInt32, 4, 0, false, false, "event-FSM mode per leg"},
  {"force_valid", SlotType::kBoolean, 4, 0, false, false, "force usable per leg"},
  {"estimator_status", SlotType::kInt32, 1, 0, false, false, "status of the sample"},
}};
// clang-format on

std::string quoted(std::string_view s) {
  std::string q;
  q.reserve(s.size() + 2);
  q += '\'';
  q += s;
  q += '\'';
  return q;
}

std::string port_text(const SlotPort& p) {
  std::string s(p.name);
  s += " (";
  s += slot_type_name(p.type);
  if (p.int32_ok) s += " or Int32";
  if (p.elements() > 1) {
    s += "[" + std::to_string(p.rows);
    if (p.cols != 0) s += "x" + std::to_string(p.cols);
    s += "]";
  }
  s += ")";
  return s;
}

std::string port_list(std::span<const SlotPort> ports) {
  std::string s;
  for (const SlotPort& p : ports) {
    if (!s.empty()) s += ", ";
    s += port_text(p);
  }
  return s;
}

// The slot type of an FMI type name (FMI 2 element names, FMI 3 variable element names).
std::optional<SlotType> slot_type(const std::string& fmi_type) {
  if (fmi_type == "Real" || fmi_type == "Float64") return SlotType::kFloat64;
  if (fmi_type == "Integer" || fmi_type == "Int32") return SlotType::kInt32;
  if (fmi_type == "Boolean") return SlotType::kBoolean;
  return std::nullopt;
}

// "name", "name[i]" or "name[i,j]": the base name and the flat element (-1: none).
struct ParsedName {
  std::string_view base;
  int element = -1;
  bool malformed = false;
};

ParsedName parse_name(std::string_view name, const SlotPort* (*find)(std::string_view)) {
  ParsedName r{name};
  const std::size_t open = name.find('[');
  if (open == std::string_view::npos || name.back() != ']') return r;
  r.base = name.substr(0, open);
  const SlotPort* port = find(r.base);
  const std::string_view inner = name.substr(open + 1, name.size() - open - 2);
  int idx[2] = {0, 0};
  int n = 0;
  std::size_t pos = 0;
  while (n < 2 && pos <= inner.size()) {
    const std::size_t comma = inner.find(',', pos);
    const std::string_view part =
        inner.substr(pos, comma == std::string_view::npos ? std::string_view::npos : comma - pos);
    const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), idx[n]);
    if (ec != std::errc() || end != part.data() + part.size() || part.empty() || idx[n] < 0) {
      r.malformed = true;
      return r;
    }
    ++n;
    if (comma == std::string_view::npos) break;
    pos = comma + 1;
  }
  if (port == nullptr) return r;
  const bool matrix = port->cols != 0;
  if ((matrix && n != 2) || (!matrix && n != 1) ||
      (matrix && (idx[0] >= port->rows || idx[1] >= port->cols)) ||
      (!matrix && idx[0] >= port->rows)) {
    r.malformed = true;
    return r;
  }
  r.element = matrix ? idx[0] * port->cols + idx[1] : idx[0];
  return r;
}

const SlotPort* find_input(std::string_view name) {
  for (const SlotPort& p : kInputs)
    if (p.name == name) return &p;
  return nullptr;
}

const SlotPort* find_output(std::string_view name) {
  for (const SlotPort& p : kOutputs)
    if (p.name == name) return &p;
  return nullptr;
}

// Offset of an offered Float64 port in the flat sample.
int flat_offset(const SlotPort& port) {
  int offset = 0;
  for (const SlotPort& p : kInputs) {
    if (&p == &port) return offset;
    if (p.type == SlotType::kFloat64) offset += p.elements();
  }
  return -1;
}

void connect_input(const ModelVariable& v, SlotConnection& c) {
  const ParsedName pn = parse_name(v.name, find_input);
  const SlotPort* port = find_input(pn.base);
  const std::string who = "FMU input " + quoted(v.name);
  if (port == nullptr)
    throw FmuError(who + " is not a signal the estimator slot offers (it offers " +
                   port_list(kInputs) + ")");
  if (pn.malformed) throw FmuError(who + ": no such element of the slot's " + port_text(*port));
  const std::optional<SlotType> t = slot_type(v.type);
  if (!t || *t != port->type)
    throw FmuError(who + " is " + v.type + ", the slot offers " + port_text(*port));
  const std::size_t n = pn.element >= 0 ? 1 : v.elements();
  if (pn.element < 0 && n != static_cast<std::size_t>(port->elements()))
    throw FmuError(
        who + " has " + std::to_string(n) + " element(s), the slot offers " + port_text(*port) +
        (v.dims.empty() ? " (FMI 2: one scalar per element, " + std::string(port->name) + "[0] ...)"
                        : ""));
  const int first = pn.element >= 0 ? pn.element : 0;
  const bool f64 = port->type == SlotType::kFloat64;
  (f64 ? c.in_f64_vrs : c.in_bool_vrs).push_back(v.vr);
  for (std::size_t e = 0; e < n; ++e) {
    const int element = first + static_cast<int>(e);
    if (f64)
      c.in_f64_index.push_back(flat_offset(*port) + element);
    else
      c.in_bool_index.push_back(element);
  }
}

struct OutputParts {
  const ModelVariable* whole = nullptr;
  std::vector<const ModelVariable*> elements;
};

void connect_outputs(const ModelDescription& md, SlotConnection& c) {
  std::array<OutputParts, kOutputs.size()> parts;
  for (OutputParts& p : parts) p.elements.assign(24, nullptr);
  for (const ModelVariable& v : md.variables) {
    if (v.causality != "output") continue;
    const ParsedName pn = parse_name(v.name, find_output);
    const SlotPort* port = find_output(pn.base);
    if (port == nullptr) continue;  // an output the slot does not read
    if (pn.malformed)
      throw FmuError("FMU output " + quoted(v.name) + ": no such element of the slot's " +
                     port_text(*port));
    OutputParts& p = parts[static_cast<std::size_t>(port - kOutputs.data())];
    if (pn.element >= 0)
      p.elements[static_cast<std::size_t>(pn.element)] = &v;
    else
      p.whole = &v;
  }
  c.outputs.resize(kOutputs.size());
  for (std::size_t i = 0; i < kOutputs.size(); ++i) {
    const SlotPort& port = kOutputs[i];
    const OutputParts& p = parts[i];
    SlotConnection::Output& out = c.outputs[i];
    std::vector<const ModelVariable*> vars;
    if (p.whole != nullptr) {
      vars.push_back(p.whole);
      const std::size_t n = p.whole->elements();
      if (n != static_cast<std::size_t>(port.elements()))
        throw FmuError(
            "FMU output " + quoted(p.whole->name) + " has " + std::to_string(n) +
            " element(s), the slot reads " + port_text(port) +
            (p.whole->dims.empty() && port.elements() > 1
                 ? " (FMI 2: one scalar per element, " + std::string(port.name) + "[0] ...)"
                 : ""));
    } else {
      int have = 0;
      for (int e = 0; e < port.elements(); ++e) have += p.elements[e] != nullptr ? 1 : 0;
      if (have == 0) {
        if (port.required)
          throw FmuError("the FMU has no output " + quoted(port.name) +
                         ", which the estimator slot requires: " + port_text(port) + ", the " +
                         std::string(port.meaning) + " (FR, FL, RR, RL)");
        continue;
      }
      for (int e = 0; e < port.elements(); ++e) {
        if (p.elements[e] == nullptr)
          throw FmuError("FMU output " + quoted(port.name) + " has " + std::to_string(have) +
                         " of " + std::to_string(port.elements()) + " elements: element " +
                         std::to_string(e) + " is missing (the slot reads " + port_text(port) +
                         ")");
        vars.push_back(p.elements[e]);
      }
    }
    for (const ModelVariable* v : vars) {
      const std::optional<SlotType> t = slot_type(v->type);
      const bool ok = t && (*t == port.type || (port.int32_ok && *t == SlotType::kInt32));
      if (!ok)
        throw FmuError("FMU output " + quoted(v->name) + " is " + v->type + ", the slot reads " +
                       port_text(port));
      out.fmu_type = *t;
      out.vrs.push_back(v->vr);
    }
    out.present = true;
  }
}

std::string parameter_names(const ModelDescription& md) {
  std::string s;
  int n = 0;
  for (const ModelVariable& v : md.variables) {
    if (v.causality != "parameter") continue;
    if (n++ == 30) {
      s += ", ...";
      break;
    }
    if (!s.empty()) s += ", ";
    s += v.name;
  }
  return s.empty() ? "none" : s;
}

std::string_view kind_name(SlotParameter::Kind k) {
  switch (k) {
    case SlotParameter::Kind::kNumber:
      return "a number";
    case SlotParameter::Kind::kBoolean:
      return "true or false";
    case SlotParameter::Kind::kString:
      return "a string";
  }
  return "?";
}

void check_parameter(const ModelDescription& md, const SlotParameter& p) {
  const ModelVariable& v = slot_parameter(md, p.name);
  const SlotParameter::Kind want = slot_parameter_kind(v);
  const std::string who = "FMU parameter " + quoted(p.name);
  if (p.kind != want)
    throw FmuError(who + " is " + v.type + ": expected " + std::string(kind_name(want)) + ", got " +
                   std::string(kind_name(p.kind)));
  if (p.kind != SlotParameter::Kind::kNumber) return;
  if (!std::isfinite(p.number)) throw FmuError(who + ": the value must be finite");
  if (slot_type(v.type) == SlotType::kInt32) {
    constexpr double lo = std::numeric_limits<std::int32_t>::min();
    constexpr double hi = std::numeric_limits<std::int32_t>::max();
    if (p.number != std::round(p.number) || p.number < lo || p.number > hi)
      throw FmuError(who + " is " + v.type + ": expected an integer in [-2^31, 2^31), got " +
                     std::to_string(p.number));
  }
}

}  // namespace

std::string_view slot_type_name(SlotType t) {
  switch (t) {
    case SlotType::kFloat64:
      return "Float64";
    case SlotType::kInt32:
      return "Int32";
    case SlotType::kBoolean:
      return "Boolean";
  }
  return "?";
}

std::span<const SlotPort> slot_inputs() { return kInputs; }
std::span<const SlotPort> slot_outputs() { return kOutputs; }

const ModelVariable& slot_parameter(const ModelDescription& md, std::string_view name) {
  const ModelVariable* v = md.find(name);
  const std::string who = "FMU parameter " + quoted(name);
  if (v == nullptr)
    throw FmuError("the FMU has no parameter " + quoted(name) +
                   " (its parameters: " + parameter_names(md) + ")");
  if (v->causality != "parameter")
    throw FmuError(quoted(name) + " is an FMU variable of causality " + v->causality +
                   ", not a parameter (its parameters: " + parameter_names(md) + ")");
  if (v->variability == "constant") throw FmuError(who + " is a constant");
  if (!v->dims.empty()) throw FmuError(who + " is an array: the slot sets scalar parameters");
  if (!slot_type(v->type) && v->type != "String")
    throw FmuError(who + " is " + v->type +
                   ": the slot sets Float64 / Real, Int32 / Integer, Boolean and String");
  return *v;
}

SlotParameter::Kind slot_parameter_kind(const ModelVariable& v) {
  if (v.type == "String") return SlotParameter::Kind::kString;
  if (v.type == "Boolean") return SlotParameter::Kind::kBoolean;
  return SlotParameter::Kind::kNumber;
}

bool SlotConnection::takes(std::string_view input_port) const {
  const SlotPort* port = find_input(input_port);
  if (port == nullptr) return false;
  if (port->type == SlotType::kBoolean) return !in_bool_index.empty();
  const int first = flat_offset(*port);
  for (const int i : in_f64_index)
    if (i >= first && i < first + port->elements()) return true;
  return false;
}

SlotConnection connect_slot(const ModelDescription& md,
                            const std::vector<SlotParameter>& parameters) {
  SlotConnection c;
  for (const ModelVariable& v : md.variables)
    if (v.causality == "input") connect_input(v, c);
  connect_outputs(md, c);
  for (const SlotParameter& p : parameters) check_parameter(md, p);
  c.parameters = parameters;
  return c;
}

// ------------------------------------------------------------------------------- SlotEstimator

SlotEstimator::SlotEstimator(const std::string& fmu_path, double step_size_s,
                             const std::vector<SlotParameter>& parameters, LogHandler log)
    : SlotEstimator(std::make_shared<const Fmu>(fmu_path), step_size_s, parameters,
                    std::move(log)) {}

SlotEstimator::SlotEstimator(std::shared_ptr<const Fmu> fmu, double step_size_s,
                             const std::vector<SlotParameter>& parameters, LogHandler log,
                             const std::string& instance_name)
    : fmu_(std::move(fmu)) {
  if (!(step_size_s > 0.0) || !std::isfinite(step_size_s))
    throw FmuError("SlotEstimator: the step size must be > 0 s, got " +
                   std::to_string(step_size_s));
  clock_.dt = step_size_s;
  try {
    connection_ = connect_slot(fmu_->description(), parameters);
  } catch (const FmuError& e) {
    throw FmuError("FMU '" + fmu_->path() + "': " + e.what());
  }
  const auto has = [&](SlotOutput o) {
    return connection_.outputs[static_cast<std::size_t>(o)].present;
  };
  available_.p_contact = has(SlotOutput::kPContact);
  available_.p_phase = has(SlotOutput::kPPhase);
  available_.p_height = has(SlotOutput::kPHeight);
  available_.p_force = has(SlotOutput::kPForce);
  available_.f_hat_W = has(SlotOutput::kFHatW);
  available_.mode = has(SlotOutput::kMode);
  available_.force_valid = has(SlotOutput::kForceValid);
  available_.status = has(SlotOutput::kStatus);
  instance_ = std::make_unique<FmuInstance>(fmu_, instance_name, std::move(log));
  set_parameters();
  flat_.assign(kSlotFloat64Inputs, 0.0);
  f64_values_.assign(connection_.in_f64_index.size(), 0.0);
  bool_values_ = std::make_unique<bool[]>(connection_.in_bool_index.size() + 1);
  read_f64_.assign(12, 0.0);
  read_i32_.assign(12, 0);
  read_bool_ = std::make_unique<bool[]>(12);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  out_.tau_d = Eigen::VectorXd::Constant(18, nan);  // the slot reads no disturbance estimate
  for (fe::LegEstimate& leg : out_.legs) {
    leg.p_contact = leg.p_phase = leg.p_height = leg.p_force = nan;
    leg.sigma_min_J_m = nan;
    leg.f_hat_W.setConstant(nan);
    leg.mode = fe::LegMode::kStance;
    leg.force_valid = false;
  }
}

SlotEstimator::~SlotEstimator() = default;

void SlotEstimator::use_trunk_filter(const estimator::StateEstimatorParams& /*params*/,
                                     const Eigen::Vector3d& /*p_WB0*/) {
  throw std::logic_error(
      "SlotEstimator: an FMU in the estimator slot has no trunk-state filter switch (the loop's "
      "trunk state is its p_WB, v_WB input)");
}

void SlotEstimator::set_parameters() {
  FmuInstance& in = *instance_;
  const ModelDescription& md = fmu_->description();
  for (const SlotParameter& p : connection_.parameters) {
    const ModelVariable& v = md.variable(p.name);
    const std::uint32_t vr = v.vr;
    const std::string what = "setting parameter " + p.name;
    switch (p.kind) {
      case SlotParameter::Kind::kNumber:
        if (slot_type(v.type) == SlotType::kInt32) {
          const auto x = static_cast<std::int32_t>(p.number);
          in.check(in.set_int32(&vr, 1, &x, 1), what);
        } else {
          in.check(in.set_float64(&vr, 1, &p.number, 1), what);
        }
        break;
      case SlotParameter::Kind::kBoolean: {
        const bool x = p.boolean;
        in.check(in.set_bool(&vr, 1, &x, 1), what);
        break;
      }
      case SlotParameter::Kind::kString: {
        const char* x = p.text.c_str();
        in.check(in.set_string(&vr, 1, &x, 1), what);
        break;
      }
    }
  }
}

bool SlotEstimator::send_inputs(const SensorSample& s) {
  trunk_.p_WB = s.p_WB;
  trunk_.v_WB = s.v_WB;
  double* d = flat_.data();
  const auto put = [&d](const auto& v) {
    for (Eigen::Index i = 0; i < v.size(); ++i) *d++ = v[i];
  };
  put(s.q_joint);
  put(s.qd_joint);
  put(s.tau_joint);
  put(s.quat_WB);
  put(s.w_B);
  put(s.p_WB);
  put(s.v_WB);
  put(s.f_B);
  for (const double x : s.phi) *d++ = x;
  bool finite = true;
  for (std::size_t i = 0; i < f64_values_.size(); ++i) {
    f64_values_[i] = flat_[static_cast<std::size_t>(connection_.in_f64_index[i])];
    finite = finite && std::isfinite(f64_values_[i]);
  }
  if (!finite) return false;
  FmuInstance& in = *instance_;
  const SlotConnection& c = connection_;
  if (!c.in_f64_vrs.empty())
    in.check(in.set_float64(c.in_f64_vrs.data(), c.in_f64_vrs.size(), f64_values_.data(),
                            f64_values_.size()),
             "setting the Float64 inputs");
  if (!c.in_bool_vrs.empty()) {
    for (std::size_t i = 0; i < c.in_bool_index.size(); ++i)
      bool_values_[i] = s.s_phi[static_cast<std::size_t>(c.in_bool_index[i])];
    in.check(in.set_bool(c.in_bool_vrs.data(), c.in_bool_vrs.size(), bool_values_.get(),
                         c.in_bool_index.size()),
             "setting s_phi");
  }
  return true;
}

void SlotEstimator::read_outputs() {
  FmuInstance& in = *instance_;
  for (std::size_t o = 0; o < kOutputs.size(); ++o) {
    const SlotConnection::Output& port = connection_.outputs[o];
    if (!port.present) continue;
    const auto n = static_cast<std::size_t>(kOutputs[o].elements());
    const std::string what = "getting output " + std::string(kOutputs[o].name);
    switch (port.fmu_type) {
      case SlotType::kFloat64:
        in.check(in.get_float64(port.vrs.data(), port.vrs.size(), read_f64_.data(), n), what);
        break;
      case SlotType::kInt32:
        in.check(in.get_int32(port.vrs.data(), port.vrs.size(), read_i32_.data(), n), what);
        break;
      case SlotType::kBoolean:
        in.check(in.get_bool(port.vrs.data(), port.vrs.size(), read_bool_.get(), n), what);
        break;
    }
    const auto flag = [&](std::size_t i) {
      return port.fmu_type == SlotType::kInt32 ? read_i32_[i] != 0 : read_bool_[i];
    };
    for (std::size_t leg = 0; leg < fe::kNumLegs && kOutputs[o].rows == 4; ++leg) {
      fe::LegEstimate& le = out_.legs[leg];
      switch (static_cast<SlotOutput>(o)) {
        case SlotOutput::kSHat:
          le.s_hat = flag(leg);
          break;
        case SlotOutput::kPContact:
          le.p_contact = read_f64_[leg];
          break;
        case SlotOutput::kPPhase:
          le.p_phase = read_f64_[leg];
          break;
        case SlotOutput::kPHeight:
          le.p_height = read_f64_[leg];
          break;
        case SlotOutput::kPForce:
          le.p_force = read_f64_[leg];
          break;
        case SlotOutput::kFHatW:
          le.f_hat_W =
              Eigen::Vector3d(read_f64_[3 * leg], read_f64_[3 * leg + 1], read_f64_[3 * leg + 2]);
          break;
        case SlotOutput::kMode:
          le.mode = static_cast<fe::LegMode>(read_i32_[leg]);
          break;
        case SlotOutput::kForceValid:
          le.force_valid = flag(leg);
          break;
        case SlotOutput::kStatus:
        case SlotOutput::kCount:
          break;
      }
    }
    if (static_cast<SlotOutput>(o) == SlotOutput::kStatus)
      out_.status = static_cast<fe::UpdateStatus>(read_i32_[0]);
  }
}

const estimator::EstimatorOutput& SlotEstimator::update(double t_s, const SensorSample& sample) {
  const bool sent =
      clock_.advance(*instance_, t_s, "SlotEstimator", [&] { return send_inputs(sample); });
  out_.status = fe::UpdateStatus::kOk;
  read_outputs();
  if (!sent) out_.status = fe::UpdateStatus::kRejectedNonFinite;
  if (out_.status == fe::UpdateStatus::kOk) {
    ++out_.accepted;
    out_.time_s = clock_.time();
  } else {
    ++out_.rejected;
  }
  return out_;
}

}  // namespace footfall::fmu
