#include "footfall/fmu/slot.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>

namespace footfall::fmu {
namespace {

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

const SlotPort* find_port(std::span<const SlotPort> ports, std::string_view name) {
  for (const SlotPort& p : ports)
    if (p.name == name) return &p;
  return nullptr;
}

// The slot port an FMU variable's base name stands for under the port map: the port mapped to
// it, "" for a port name the map gives another FMU name, else the name itself.
std::string port_of(std::string_view fmu_base, const SlotPortMap& ports) {
  for (const auto& [port, fmu_name] : ports)
    if (fmu_name == fmu_base) return port;
  for (const auto& [port, fmu_name] : ports)
    if (port == fmu_base) return "";
  return std::string(fmu_base);
}

// The FMU variable name the port is read from (the map's, else the port's own).
std::string fmu_name_of(std::string_view port, const SlotPortMap& ports) {
  for (const auto& [p, fmu_name] : ports)
    if (p == port) return fmu_name;
  return std::string(port);
}

// The FMU variable's name with its base replaced by the port it stands for ("" base: none).
std::string translated(std::string_view fmu_name, const SlotPortMap& ports) {
  const std::size_t open = fmu_name.find('[');
  const std::string_view base = fmu_name.substr(0, open);
  std::string t = port_of(base, ports);
  if (t.empty()) return t;
  if (open != std::string_view::npos) t += fmu_name.substr(open);
  return t;
}

// " (the slot's p_WB)" when the map renames the port, else "".
std::string mapped_note(std::string_view port, const SlotPortMap& ports) {
  return fmu_name_of(port, ports) == port ? "" : " (the slot's " + std::string(port) + ")";
}

// "name", "name[i]" or "name[i,j]": the base name and the flat element (-1: none).
struct ParsedName {
  std::string_view base;
  int element = -1;
  bool malformed = false;
};

ParsedName parse_name(std::string_view name, std::span<const SlotPort> ports) {
  ParsedName r{name};
  const std::size_t open = name.find('[');
  if (open == std::string_view::npos || name.back() != ']') return r;
  r.base = name.substr(0, open);
  const SlotPort* port = find_port(ports, r.base);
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

void connect_input(const ModelVariable& v, const SlotSpec& spec, const SlotPortMap& ports,
                   SlotConnection& c) {
  const std::string name = translated(v.name, ports);
  const ParsedName pn = parse_name(name, spec.inputs);
  const SlotPort* port = name.empty() ? nullptr : find_port(spec.inputs, pn.base);
  std::string who = "FMU input " + quoted(v.name);
  if (port != nullptr) who += mapped_note(port->name, ports);
  if (port == nullptr)
    throw FmuError(who + " is not a signal the " + std::string(spec.name) +
                   " slot offers (it offers " + port_list(spec.inputs) +
                   (ports.empty() ? "" : ", under the scenario's port map") + ")");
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
  std::vector<std::uint32_t>& vrs = port->type == SlotType::kFloat64 ? c.in_f64_vrs
                                    : port->type == SlotType::kInt32 ? c.in_i32_vrs
                                                                     : c.in_bool_vrs;
  std::vector<int>& index = port->type == SlotType::kFloat64 ? c.in_f64_index
                            : port->type == SlotType::kInt32 ? c.in_i32_index
                                                             : c.in_bool_index;
  vrs.push_back(v.vr);
  const int offset = slot_flat_offset(spec, *port);
  for (std::size_t e = 0; e < n; ++e) index.push_back(offset + first + static_cast<int>(e));
}

struct OutputParts {
  const ModelVariable* whole = nullptr;
  std::vector<const ModelVariable*> elements;
};

// The variables of output port `port` (empty: absent and optional).
std::vector<const ModelVariable*> output_variables(const SlotSpec& spec, const SlotPort& port,
                                                   const SlotPortMap& ports, const OutputParts& p) {
  const std::string fmu_name = fmu_name_of(port.name, ports);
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
    return vars;
  }
  int have = 0;
  for (int e = 0; e < port.elements(); ++e) have += p.elements[e] != nullptr ? 1 : 0;
  if (have == 0) {
    if (port.required)
      throw FmuError("the FMU has no output " + quoted(fmu_name) + mapped_note(port.name, ports) +
                     ", which the " + std::string(spec.name) + " slot requires: " + port_text(port) + ", the " +
                     std::string(port.meaning) + " (" + std::string(spec.order) + ")");
    return vars;
  }
  for (int e = 0; e < port.elements(); ++e) {
    if (p.elements[e] == nullptr)
      throw FmuError("FMU output " + quoted(fmu_name) + " has " + std::to_string(have) + " of " +
                     std::to_string(port.elements()) + " elements: element " + std::to_string(e) +
                     " is missing (the slot reads " + port_text(port) + ")");
    vars.push_back(p.elements[e]);
  }
  return vars;
}

void connect_outputs(const ModelDescription& md, const SlotSpec& spec, const SlotPortMap& ports,
                     SlotConnection& c) {
  std::vector<OutputParts> parts(spec.outputs.size());
  for (std::size_t i = 0; i < parts.size(); ++i)
    parts[i].elements.assign(static_cast<std::size_t>(spec.outputs[i].elements()), nullptr);
  for (const ModelVariable& v : md.variables) {
    if (v.causality != "output") continue;
    const std::string name = translated(v.name, ports);
    if (name.empty()) continue;  // its port is read from another FMU variable
    const ParsedName pn = parse_name(name, spec.outputs);
    const SlotPort* port = find_port(spec.outputs, pn.base);
    if (port == nullptr) continue;  // an output the slot does not read
    if (pn.malformed)
      throw FmuError("FMU output " + quoted(v.name) + ": no such element of the slot's " +
                     port_text(*port));
    OutputParts& p = parts[static_cast<std::size_t>(port - spec.outputs.data())];
    if (pn.element >= 0)
      p.elements[static_cast<std::size_t>(pn.element)] = &v;
    else
      p.whole = &v;
  }
  c.outputs.resize(spec.outputs.size());
  for (std::size_t i = 0; i < spec.outputs.size(); ++i) {
    const SlotPort& port = spec.outputs[i];
    SlotConnection::Output& out = c.outputs[i];
    const std::vector<const ModelVariable*> vars = output_variables(spec, port, ports, parts[i]);
    if (vars.empty()) continue;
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

// "setting s_phi" when the slot offers one port of the type, else "setting the T inputs".
std::string setting_what(const SlotSpec& spec, SlotType type) {
  const SlotPort* only = nullptr;
  int n = 0;
  for (const SlotPort& p : spec.inputs)
    if (p.type == type) only = &p, ++n;
  if (n == 1 && type != SlotType::kFloat64) return "setting " + std::string(only->name);
  return "setting the " + std::string(slot_type_name(type)) + " inputs";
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

int slot_flat_offset(const SlotSpec& spec, const SlotPort& port) {
  int offset = 0;
  for (const SlotPort& p : spec.inputs) {
    if (&p == &port) return offset;
    if (p.type == port.type) offset += p.elements();
  }
  return -1;
}

int slot_flat_size(const SlotSpec& spec, SlotType type) {
  int n = 0;
  for (const SlotPort& p : spec.inputs)
    if (p.type == type) n += p.elements();
  return n;
}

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
  const SlotPort* port = find_port(inputs, input_port);
  if (port == nullptr) return false;
  const std::vector<int>& index = port->type == SlotType::kFloat64 ? in_f64_index
                                  : port->type == SlotType::kInt32 ? in_i32_index
                                                                   : in_bool_index;
  int first = 0;
  for (const SlotPort& p : inputs) {
    if (&p == port) break;
    if (p.type == port->type) first += p.elements();
  }
  for (const int i : index)
    if (i >= first && i < first + port->elements()) return true;
  return false;
}

void check_port_map(const SlotSpec& spec, const SlotPortMap& ports) {
  for (std::size_t i = 0; i < ports.size(); ++i) {
    const auto& [port, fmu_name] = ports[i];
    if (find_port(spec.inputs, port) == nullptr && find_port(spec.outputs, port) == nullptr)
      throw FmuError("port map: " + quoted(port) + " is not a port of the " +
                     std::string(spec.name) + " slot (inputs: " + port_list(spec.inputs) +
                     "; outputs: " + port_list(spec.outputs) + ")");
    if (fmu_name.empty() || fmu_name.find('[') != std::string::npos)
      throw FmuError("port map: " + quoted(port) + " must name a whole FMU variable, got " +
                     quoted(fmu_name));
    for (std::size_t j = 0; j < i; ++j) {
      if (ports[j].first == port) throw FmuError("port map: " + quoted(port) + " is mapped twice");
      if (ports[j].second == fmu_name)
        throw FmuError("port map: " + quoted(ports[j].first) + " and " + quoted(port) +
                       " both map to the FMU's " + quoted(fmu_name));
    }
  }
}

SlotConnection connect_slot(const ModelDescription& md, const SlotSpec& spec,
                            const std::vector<SlotParameter>& parameters,
                            const SlotPortMap& ports) {
  check_port_map(spec, ports);
  SlotConnection c;
  c.inputs = spec.inputs;
  for (const ModelVariable& v : md.variables)
    if (v.causality == "input") connect_input(v, spec, ports, c);
  connect_outputs(md, spec, ports, c);
  for (const SlotParameter& p : parameters) check_parameter(md, p);
  c.parameters = parameters;
  return c;
}

// -------------------------------------------------------------------------------- SlotInstance

SlotInstance::SlotInstance(std::shared_ptr<const Fmu> fmu, const SlotSpec& spec,
                           const std::vector<SlotParameter>& parameters, LogHandler log,
                           const std::string& instance_name, const SlotPortMap& ports)
    : fmu_(std::move(fmu)), spec_(spec) {
  try {
    connection_ = connect_slot(fmu_->description(), spec_, parameters, ports);
  } catch (const FmuError& e) {
    throw FmuError("FMU '" + fmu_->path() + "': " + e.what());
  }
  instance_ = std::make_unique<FmuInstance>(fmu_, instance_name, std::move(log));
  set_parameters();
  flat_f64_.assign(static_cast<std::size_t>(slot_flat_size(spec_, SlotType::kFloat64)), 0.0);
  flat_i32_.assign(static_cast<std::size_t>(slot_flat_size(spec_, SlotType::kInt32)), 0);
  flat_bool_.assign(static_cast<std::size_t>(slot_flat_size(spec_, SlotType::kBoolean)), 0);
  f64_values_.assign(connection_.in_f64_index.size(), 0.0);
  i32_values_.assign(connection_.in_i32_index.size(), 0);
  bool_values_ = std::make_unique<bool[]>(connection_.in_bool_index.size() + 1);
  int largest = 1;
  for (const SlotPort& p : spec_.outputs) largest = std::max(largest, p.elements());
  const auto n = static_cast<std::size_t>(largest);
  read_f64_.assign(n, 0.0);
  read_i32_.assign(n, 0);
  read_bool_ = std::make_unique<bool[]>(n);
}

void SlotInstance::set_parameters() {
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

bool SlotInstance::send() {
  const SlotConnection& c = connection_;
  bool finite = true;
  for (std::size_t i = 0; i < f64_values_.size(); ++i) {
    f64_values_[i] = flat_f64_[static_cast<std::size_t>(c.in_f64_index[i])];
    finite = finite && std::isfinite(f64_values_[i]);
  }
  if (!finite) return false;
  FmuInstance& in = *instance_;
  if (!c.in_f64_vrs.empty())
    in.check(in.set_float64(c.in_f64_vrs.data(), c.in_f64_vrs.size(), f64_values_.data(),
                            f64_values_.size()),
             setting_what(spec_, SlotType::kFloat64));
  if (!c.in_i32_vrs.empty()) {
    for (std::size_t i = 0; i < i32_values_.size(); ++i)
      i32_values_[i] = flat_i32_[static_cast<std::size_t>(c.in_i32_index[i])];
    in.check(in.set_int32(c.in_i32_vrs.data(), c.in_i32_vrs.size(), i32_values_.data(),
                          i32_values_.size()),
             setting_what(spec_, SlotType::kInt32));
  }
  if (!c.in_bool_vrs.empty()) {
    for (std::size_t i = 0; i < c.in_bool_index.size(); ++i)
      bool_values_[i] = flat_bool_[static_cast<std::size_t>(c.in_bool_index[i])] != 0;
    in.check(in.set_bool(c.in_bool_vrs.data(), c.in_bool_vrs.size(), bool_values_.get(),
                         c.in_bool_index.size()),
             setting_what(spec_, SlotType::kBoolean));
  }
  return true;
}

void SlotInstance::read(std::size_t o) {
  FmuInstance& in = *instance_;
  const SlotConnection::Output& port = connection_.outputs[o];
  const auto n = static_cast<std::size_t>(spec_.outputs[o].elements());
  const std::string what = "getting output " + std::string(spec_.outputs[o].name);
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
}

std::vector<std::uint8_t> SlotInstance::saved_state(const std::string& who) {
  const ModelDescription& md = fmu_->description();
  const char* missing = !md.can_get_and_set_state ? "canGetAndSetFMUState"
                        : !md.can_serialize_state ? "canSerializeFMUState"
                                                  : nullptr;
  if (missing != nullptr) {
    std::string msg = who;
    msg += "'s FMU '";
    msg += fmu_->path();
    msg += "' cannot save its state: its modelDescription.xml does not declare ";
    msg += missing;
    throw std::logic_error(msg);
  }
  return instance_->saved_state();
}

void SlotInstance::restore_saved_state(const std::vector<std::uint8_t>& bytes) {
  instance_->restore_saved_state(bytes);
}

}  // namespace footfall::fmu
