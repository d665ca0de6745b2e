// The member templates of Slave<Model> (slave.hpp, which includes this file at its end; the
// conventions are documented there).
#pragma once

#include "slave.hpp"

namespace footfall::fmu {

namespace slave_detail {
inline constexpr std::uint32_t kGetModes =
    kModeInitialization | kModeStep | kModeTerminated | kModeError;
inline constexpr std::uint32_t kSetModes = kModeInstantiated | kModeInitialization | kModeStep;
inline constexpr std::uint32_t kStateModes =
    kModeInstantiated | kModeInitialization | kModeStep | kModeTerminated | kModeError;
}  // namespace slave_detail

template <class Model>
void Slave<Model>::load_start_values() {
  for (std::size_t r = 0; r < TableT::kRows; ++r) {
    const auto& v = kRows[r];
    const int s = TableT::layout.slot[r];
    for (int e = 0; e < v.elements(); ++e) {
      const double x = v.has_start() ? v.start_of(e) : 0.0;
      switch (v.type) {
        case VarType::kFloat64:
          values_.f64[s + e] = x;
          break;
        case VarType::kInt32:
          values_.i32[s + e] = static_cast<std::int32_t>(x);
          break;
        case VarType::kBoolean:
          values_.b[s + e] = x != 0.0;
          break;
        case VarType::kString:
          values_.s[s + e] = std::string(v.start_string);
          break;
      }
    }
  }
}

template <class Model>
Status Slave<Model>::compute_current(std::string_view fn) {
  if (mode_ == kModeInitialization && initial_dirty_) {
    // Parameters may have changed: configure the model for them.
    try {
      model_.configure(values_);
    } catch (const std::exception& e) {
      model_.unconfigure();
      computed_ = false;  // nothing is computed without a configured model
      return error(fn, "cannot initialize the " + std::string(Model::kNoun) + ": " + e.what());
    }
    initial_dirty_ = false;
    computed_ = false;
  }
  if (!model_.configured()) {
    return error(fn, "internal: " + std::string(Model::kNoun) + " not initialized");
  }
  if (computed_ && !inputs_dirty_) return computed_status_;
  if (computed_) model_.uncompute();  // the point's inputs changed: redo it
  computed_status_ = model_.compute(sample_time(), values_);
  computed_ = true;
  inputs_dirty_ = false;
  return computed_status_;
}

template <class Model>
std::vector<std::uint8_t> Slave<Model>::save() {
  uncompute();
  slave_detail::Writer w;
  w.put(mode_);
  w.put(t_start_);
  w.put(t_comm_);
  w.put<std::uint8_t>(stop_defined_ ? 1 : 0);
  w.put(t_stop_);
  w.put(steps_);
  w.put<std::uint8_t>(initial_dirty_ ? 1 : 0);
  w.put_bytes(values_.f64.data(), sizeof(double) * values_.f64.size());
  w.put_bytes(values_.i32.data(), sizeof(std::int32_t) * values_.i32.size());
  for (bool b : values_.b) w.put<std::uint8_t>(b ? 1 : 0);
  for (const auto& s : values_.s) w.put_string(s);
  model_.save(w.out);
  slave_detail::Writer h;
  h.put(slave_detail::kStateMagic);
  h.put(Model::kStateFormat);
  h.put<std::uint32_t>(static_cast<std::uint32_t>(fmi_version_));
  h.put(token_hash());
  h.put<std::uint64_t>(w.out.size());
  h.put(slave_detail::fnv1a(w.out.data(), w.out.size()));
  h.put_bytes(w.out.data(), w.out.size());
  return std::move(h.out);
}

// Checks a whole saved state (header, size, hash, every field, the model's blob against the
// saved values) without touching this instance; throws std::invalid_argument naming what is
// wrong.
template <class Model>
typename Slave<Model>::ParsedState Slave<Model>::parse_state(const std::uint8_t* data,
                                                             std::size_t size) const {
  slave_detail::Reader r{data, size};
  if (r.get<std::uint64_t>() != slave_detail::kStateMagic)
    throw std::invalid_argument("not a footfall FMU state");
  const auto format = r.get<std::uint32_t>();
  if (format != Model::kStateFormat) {
    throw std::invalid_argument("FMU state format " + std::to_string(format) + ", this FMU reads " +
                                std::to_string(Model::kStateFormat));
  }
  if (r.get<std::uint32_t>() != static_cast<std::uint32_t>(fmi_version_))
    throw std::invalid_argument("FMU state of another FMI version");
  if (r.get<std::uint64_t>() != token_hash())
    throw std::invalid_argument("FMU state of another model (instantiation token differs)");
  const auto payload = r.get<std::uint64_t>();
  const auto hash = r.get<std::uint64_t>();
  if (payload != size - r.pos) {
    throw std::invalid_argument("FMU state has " + std::to_string(size) +
                                " bytes, its header says " + std::to_string(payload + r.pos) +
                                (payload > size - r.pos ? " (truncated)" : " (trailing bytes)"));
  }
  if (slave_detail::fnv1a(data + r.pos, payload) != hash)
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
  r.get_bytes(ps.values.f64.data(), sizeof(double) * ps.values.f64.size());
  r.get_bytes(ps.values.i32.data(), sizeof(std::int32_t) * ps.values.i32.size());
  for (auto& x : ps.values.b) x = r.get<std::uint8_t>() != 0;
  for (auto& x : ps.values.s) x = r.get_string();
  ps.blob = std::span<const std::uint8_t>(data + r.pos, size - r.pos);
  // What the setters refuse, a state must not bring in either (every state this FMU saves
  // passes): a non-finite time, input or parameter. (A NaN start time, say, made doStep
  // accept any communication point and the model refuse every sample; a state saved
  // before initialization could carry NaN parameters into initialization mode.)
  if (!std::isfinite(ps.t_start) || !std::isfinite(ps.t_comm) || !std::isfinite(ps.t_stop))
    throw std::invalid_argument("FMU state has a non-finite time");
  for (const VariableDef& v : kRows) {
    if (v.type != VarType::kFloat64 ||
        (v.causality != Causality::kInput && v.causality != Causality::kParameter))
      continue;
    for (int e = 0; e < v.elements(); ++e) {
      if (!std::isfinite(ps.values.f64[TableT::slot(v.id) + e])) {
        throw std::invalid_argument("FMU state holds a non-finite value of '" + scalar_name(v, e) +
                                    "'");
      }
    }
  }
  model_.check_state(ps.values, ps.blob);  // the model's part, against the saved values
  return ps;
}

template <class Model>
void Slave<Model>::restore(const std::uint8_t* data, std::size_t size) {
  ParsedState ps = parse_state(data, size);
  // The model restores itself for the saved values (or throws, unchanged); then commit.
  model_.restore(ps.values, ps.blob);
  std::swap(values_, ps.values);
  mode_ = ps.mode;
  t_start_ = ps.t_start;
  t_comm_ = ps.t_comm;
  stop_defined_ = ps.stop_defined;
  t_stop_ = ps.t_stop;
  steps_ = ps.steps;
  initial_dirty_ = ps.initial_dirty;
  computed_ = false;  // the outputs of the open point are computed again when read
  inputs_dirty_ = true;
}
template <class Model>
Status Slave<Model>::resolve(std::string_view fn, VarType type, const std::uint32_t* vrs,
                             std::size_t nvr, std::size_t n_values, bool for_set,
                             std::vector<Resolved>& out) const {
  out.clear();
  if (nvr == 0) return Status::kOk;
  if (vrs == nullptr) return error(fn, "valueReferences is NULL");
  std::size_t total = 0;
  for (std::size_t i = 0; i < nvr; ++i) {
    const std::uint32_t vr = vrs[i];
    if (vr > TableT::layout.max_vr || TableT::vr_index[vr].row < 0 ||
        (fmi_version_ == 3 && TableT::vr_index[vr].element != 0)) {
      return error(fn, "unknown value reference " + std::to_string(vr));
    }
    const auto& e = TableT::vr_index[vr];
    const auto& v = kRows[e.row];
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
                             "ExitInitializationMode (mode is " + std::string(mode_name(mode_)) +
                             ")");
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

// Builds (on a miss) the plan of one reference list. FMI 2: one value per reference, copied
// in runs of consecutive references within a row (rows are contiguous in storage); FMI 3:
// whole rows.
template <class Model>
const slave_detail::VrPlan* Slave<Model>::build_plan(slave_detail::VrPlan& p, VarType type,
                                                     const std::uint32_t* vrs, std::size_t nvr,
                                                     std::size_t n_values) {
  const auto want = static_cast<std::uint8_t>(type);
  p.type = 0xff;  // empty until the new list is validated
  p.flags = 0;
  p.copies.clear();
  const bool fmi2 = fmi_version_ == 2;
  const slave_detail::VrAccess* acc = fmi2 ? Acc::fmi2.data() : Acc::fmi3.data();
  std::size_t k = 0;  // values addressed so far
  for (std::size_t i = 0; i < nvr;) {
    const std::uint32_t vr = vrs[i];
    const slave_detail::VrAccess& a = Acc::at(acc, vr);
    if (a.type != want) return nullptr;
    p.flags |= a.flags;
    const bool is_time = (a.flags & slave_detail::kAccIndependent) != 0;
    const std::size_t n_vr =
        fmi2 && !is_time ? slave_detail::run_length(vrs + i, std::min<std::size_t>(a.span, nvr - i), vr)
                         : 1;
    const std::size_t n = fmi2 ? n_vr : a.count;
    if (n > n_values - k) return nullptr;
    const std::uint16_t index = is_time ? slave_detail::VrCopy::kTime : a.index;
    // Rows of one type are consecutive in storage: a copy that continues the previous one in
    // both storage and the caller's array joins it (an importer passing the references in
    // table order pays one copy per call, not one per row).
    slave_detail::VrCopy* last = p.copies.empty() ? nullptr : &p.copies.back();
    if (last != nullptr && !is_time && last->index != slave_detail::VrCopy::kTime &&
        last->index + last->n == index && last->at + last->n == k && last->n + n <= 0xffff) {
      last->n = static_cast<std::uint16_t>(last->n + n);
    } else {
      p.copies.push_back({index, static_cast<std::uint16_t>(n), static_cast<std::uint32_t>(k)});
    }
    k += n;
    i += n_vr;
  }
  if (k != n_values) return nullptr;
  p.vrs.assign(vrs, vrs + nvr);
  p.n_values = n_values;
  p.type = want;
  return &p;
}

// The get fast path: the status, or -1 for "take the slow path" (nothing was changed in the
// instance; `values` may have been written, which a refused call leaves unspecified).
template <class Model>
template <class T>
int Slave<Model>::fast_get(std::string_view fn, VarType type, const std::uint32_t* vrs,
                           std::size_t nvr, T* values, std::size_t n_values) {
  // Loads n values from storage index `index` (rows are contiguous in storage).
  const auto load_row = [&](int index, T* v, std::size_t n) {
    if constexpr (std::is_same_v<T, double>) {
      std::memcpy(v, &values_.f64[index], n * sizeof(double));
    } else if constexpr (std::is_same_v<T, bool>) {
      std::memcpy(v, &values_.b[index], n * sizeof(bool));
    } else if (type == VarType::kBoolean) {  // FMI 2 Boolean
      for (std::size_t j = 0; j < n; ++j) v[j] = values_.b[index + j] ? 1 : 0;
    } else {  // FMI 2 Integer, FMI 3 Int32
      for (std::size_t j = 0; j < n; ++j) v[j] = static_cast<T>(values_.i32[index + j]);
    }
  };
  const slave_detail::VrPlan* p = plan(false, type, vrs, nvr, n_values);
  if (p == nullptr) return -1;
  // Outputs are computed from the inputs set so far (direct feedthrough).
  if ((p->flags & slave_detail::kAccOutput) != 0 && stale() &&
      compute_current(fn) == Status::kError)
    return static_cast<int>(Status::kError);
  for (const slave_detail::VrCopy& c : p->copies) {
    if constexpr (std::is_same_v<T, double>) {
      if (c.index == slave_detail::VrCopy::kTime) {  // time is computed, not stored
        values[c.at] = time();
        continue;
      }
    }
    load_row(c.index, values + c.at, c.n);
  }
  return static_cast<int>(Status::kOk);
}

template <class Model>
template <class T>
Status Slave<Model>::get(std::string_view fn, VarType type, const std::uint32_t* vrs,
                         std::size_t nvr, T* values, std::size_t n_values) {
  if (!allowed(fn, slave_detail::kGetModes)) return Status::kError;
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
    for (const Resolved& r : res) wants_output |= kRows[r.row].causality == Causality::kOutput;
    if (wants_output && compute_current(fn) == Status::kError) return Status::kError;
  }
  std::size_t k = 0;
  for (const Resolved& r : res) {
    const int base = TableT::layout.slot[r.row] + r.element;
    for (int j = 0; j < r.count; ++j, ++k) {
      if constexpr (std::is_same_v<T, double>) {
        values[k] =
            kRows[r.row].causality == Causality::kIndependent ? time() : values_.f64[base + j];
      } else if constexpr (std::is_same_v<T, const char*>) {
        values[k] = values_.s[base + j].c_str();
      } else if constexpr (std::is_same_v<T, bool>) {
        values[k] = values_.b[base + j];
      } else {  // int: FMI 2 Integer or Boolean, FMI 3 Int32
        values[k] = type == VarType::kBoolean ? (values_.b[base + j] ? 1 : 0)
                                              : static_cast<T>(values_.i32[base + j]);
      }
    }
  }
  return Status::kOk;
}

// The set fast path: validates every reference and value first (a refused call changes
// nothing), then stores. False: nothing was changed, take the slow path.
template <class Model>
template <class T>
bool Slave<Model>::fast_set(VarType type, const std::uint32_t* vrs, std::size_t nvr,
                            const T* values, std::size_t n_values) {
  const std::uint8_t deny =
      slave_detail::kAccOutput | slave_detail::kAccIndependent |
      ((mode_ & (kModeInstantiated | kModeInitialization)) != 0 ? 0 : slave_detail::kAccParameter);
  // Stores n values at storage index `index` (rows are contiguous in storage).
  const auto store_row = [&](int index, const T* v, std::size_t n) {
    if constexpr (std::is_same_v<T, double>) {
      std::memcpy(&values_.f64[index], v, n * sizeof(double));
    } else if constexpr (std::is_same_v<T, bool>) {
      std::memcpy(&values_.b[index], v, n * sizeof(bool));
    } else if (type == VarType::kBoolean) {  // FMI 2 Boolean
      for (std::size_t j = 0; j < n; ++j) values_.b[index + j] = v[j] != 0;
    } else {  // FMI 2 Integer, FMI 3 Int32
      for (std::size_t j = 0; j < n; ++j) values_.i32[index + j] = static_cast<std::int32_t>(v[j]);
    }
  };
  const slave_detail::VrPlan* p = plan(true, type, vrs, nvr, n_values);
  if (p == nullptr || (p->flags & deny) != 0) return false;
  if constexpr (std::is_same_v<T, double>) {
    if (!slave_detail::all_finite(values, n_values)) return false;
  }
  for (const slave_detail::VrCopy& c : p->copies) store_row(c.index, values + c.at, c.n);
  return true;
}

template <class Model>
template <class T>
Status Slave<Model>::set(std::string_view fn, VarType type, const std::uint32_t* vrs,
                         std::size_t nvr, const T* values, std::size_t n_values) {
  if (!allowed(fn, slave_detail::kSetModes)) return Status::kError;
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
    const VariableDef& v = kRows[r.row];
    for (int j = 0; j < r.count; ++j, ++k) {
      if constexpr (std::is_same_v<T, double>) {
        if (!std::isfinite(values[k])) {
          std::string m = "'";
          m += scalar_name(v, r.element + j);
          m += "' = ";
          m += fmt_double(values[k]);
          m += " is not finite; the value was not set";
          return error(fn, m);
        }
      } else if constexpr (std::is_same_v<T, const char*>) {
        if (values[k] == nullptr) {
          std::string m = "'";
          m += v.name;
          m += "': string value is NULL";
          return error(fn, m);
        }
      }
    }
  }
  k = 0;
  for (const Resolved& r : res) {
    const int base = TableT::layout.slot[r.row] + r.element;
    for (int j = 0; j < r.count; ++j, ++k) {
      if constexpr (std::is_same_v<T, double>) {
        values_.f64[base + j] = values[k];
      } else if constexpr (std::is_same_v<T, const char*>) {
        values_.s[base + j] = values[k];
      } else if constexpr (std::is_same_v<T, bool>) {
        values_.b[base + j] = values[k];
      } else {
        if (type == VarType::kBoolean) {
          values_.b[base + j] = values[k] != 0;
        } else {
          values_.i32[base + j] = static_cast<std::int32_t>(values[k]);
        }
      }
    }
  }
  if (nvr > 0) note_set();
  return Status::kOk;
}

template <class Model>
Status Slave<Model>::get_state(std::string_view fn, void** state) {
  if (!allowed(fn, slave_detail::kStateModes)) return Status::kError;
  if (state == nullptr) return error(fn, "FMUState pointer is NULL");
  Snapshot* target = nullptr;
  if (*state != nullptr) {
    target = find_snapshot(*state);
    if (target == nullptr) return error(fn, "*FMUState is not a state of this instance");
  }
  std::vector<std::uint8_t> bytes;
  try {  // a model may have no state to save (the plant without its history)
    bytes = save();
  } catch (const std::invalid_argument& e) {
    return error(fn, std::string("cannot save the state: ") + e.what());
  }
  if (target == nullptr) {
    snapshots_.push_back(std::make_unique<Snapshot>());
    target = snapshots_.back().get();
  }
  target->bytes = std::move(bytes);
  *state = target;
  return Status::kOk;
}

template <class Model>
Status Slave<Model>::set_state(std::string_view fn, void* state) {
  if (!allowed(fn, slave_detail::kStateModes)) return Status::kError;
  Snapshot* s = find_snapshot(state);
  if (s == nullptr) return error(fn, "FMUState is NULL or not a state of this instance");
  try {
    restore(s->bytes.data(), s->bytes.size());
  } catch (const std::exception& e) {
    return error(fn, std::string("cannot restore the state: ") + e.what());
  }
  return Status::kOk;
}

template <class Model>
Status Slave<Model>::free_state(std::string_view fn, void** state) {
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

template <class Model>
Status Slave<Model>::serialized_size(std::string_view fn, void* state, std::size_t* size) {
  if (!allowed(fn, slave_detail::kStateModes)) return Status::kError;
  const Snapshot* s = find_snapshot(state);
  if (s == nullptr) return error(fn, "FMUState is NULL or not a state of this instance");
  if (size == nullptr) return error(fn, "size is NULL");
  *size = s->bytes.size();
  return Status::kOk;
}

template <class Model>
Status Slave<Model>::serialize(std::string_view fn, void* state, std::uint8_t* out,
                               std::size_t size) {
  if (!allowed(fn, slave_detail::kStateModes)) return Status::kError;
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

template <class Model>
Status Slave<Model>::deserialize(std::string_view fn, const std::uint8_t* in, std::size_t size,
                                 void** state) {
  if (!allowed(fn, slave_detail::kStateModes)) return Status::kError;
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
