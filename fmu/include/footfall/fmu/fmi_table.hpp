// Generic FMI variable-table machinery, shared by every model footfall exports as an FMU.
//
// A model's table is a constexpr std::array<VariableDef, N>, one row per FMI 3 variable
// (scalar or array). FMI 2 has no arrays: a row of n elements becomes n scalar variables named
// "<name>[i]" (row-major "<name>[i,j]" for 2-D rows), 0-based, with value references
// vr + flat index. Row value references must be spaced so that these ranges never overlap
// (Table<kRows>::consistent(), checked with static_assert by each model), so one number means
// the same element in both versions (FMI 3 addresses whole rows by their first vr).
//
// Derived per table at compile time (Table<kRows>): the storage layout (one array per value
// type, a row's elements contiguous from its slot), the vr -> (row, element) index. At run
// time: the instantiation token (a fingerprint of every row, table_token), the FMI 2 scalar
// names. ModelInfo is what the generator (fmu/tools/generate_fmu_files.cpp) needs to write a
// model's modelDescription.xml and documentation.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>

#include "footfall/estimator/param_table.hpp"

namespace footfall::fmu {

enum class VarType : std::uint8_t { kFloat64, kInt32, kBoolean, kString };
enum class Causality : std::uint8_t { kIndependent, kInput, kOutput, kParameter };
enum class Variability : std::uint8_t { kContinuous, kDiscrete, kFixed };

inline constexpr int kNumVarTypes = 4;

// A row identifier: the row's index, filled from any model's row enum (implicitly, so a table
// is written with its own enum, {Var::kTime, ...}) and converted back to it implicitly
// (v.id == Var::kTime, f(v.id) for f(Var)).
struct RowId {
  int value = 0;
  template <class E>
  requires std::is_enum_v<E>
  constexpr RowId(E e) : value(static_cast<int>(e)) {}
  template <class E>
  requires std::is_enum_v<E>
  constexpr operator E() const { return static_cast<E>(value); }
  constexpr explicit operator int() const { return value; }
};

struct VariableDef {
  RowId id;
  std::string_view name;
  std::uint32_t vr;  // FMI 3 vr of the row; FMI 2 vr of element i is vr + i
  Causality causality;
  Variability variability;
  VarType type;
  std::array<int, 2> dims;  // {0, 0} scalar, {n, 0} vector, {n, m} matrix (row-major)
  std::string_view unit;    // "" for none
  std::string_view description;
  double start = 0.0;               // start of every element (Boolean: 0 / 1)
  const double* starts = nullptr;   // per-element starts instead (size = elements)
  std::string_view start_string{};  // String rows

  constexpr int elements() const {
    return dims[0] == 0 ? 1 : dims[0] * (dims[1] == 0 ? 1 : dims[1]);
  }
  constexpr bool has_start() const {
    return causality == Causality::kInput || causality == Causality::kParameter;
  }
  constexpr double start_of(int element) const {
    return starts != nullptr ? starts[element] : start;
  }
};

// ---- derived layout of one table (compile time) ----
template <std::size_t N>
struct Layout {
  std::array<int, N> slot{};              // offset of the row in its type's storage
  std::array<int, kNumVarTypes> count{};  // storage size per type
  std::uint32_t max_vr = 0;               // largest FMI 2 value reference
};

// vr -> (row, element) for FMI 2; FMI 3 accepts only element 0 (the row's own vr).
struct VrEntry {
  std::int16_t row = -1;
  std::int16_t element = 0;
};

template <std::size_t N>
constexpr Layout<N> make_layout(const std::array<VariableDef, N>& rows) {
  Layout<N> l;
  for (std::size_t i = 0; i < N; ++i) {
    const auto& v = rows[i];
    const int t = static_cast<int>(v.type);
    l.slot[i] = l.count[t];
    l.count[t] += v.elements();
    const std::uint32_t last = v.vr + static_cast<std::uint32_t>(v.elements()) - 1;
    if (last > l.max_vr) l.max_vr = last;
  }
  return l;
}

// Everything derived from one table; Rows is the table (a constexpr std::array of VariableDef
// with static storage).
template <const auto& Rows>
struct Table {
  static constexpr std::size_t kRows = std::tuple_size_v<std::remove_cvref_t<decltype(Rows)>>;
  static constexpr const auto& rows = Rows;
  static constexpr Layout<kRows> layout = make_layout(Rows);
  static constexpr std::array<VrEntry, layout.max_vr + 1> make_vr_index() {
    std::array<VrEntry, layout.max_vr + 1> idx{};
    for (std::size_t i = 0; i < kRows; ++i) {
      for (int e = 0; e < Rows[i].elements(); ++e) {
        idx[Rows[i].vr + e] = VrEntry{static_cast<std::int16_t>(i), static_cast<std::int16_t>(e)};
      }
    }
    return idx;
  }
  static constexpr auto vr_index = make_vr_index();

  static constexpr int type_count(VarType t) { return layout.count[static_cast<int>(t)]; }
  static constexpr int slot(RowId id) { return layout.slot[id.value]; }
  static constexpr const VariableDef& var(RowId id) { return Rows[id.value]; }

  // Rows in enum order, no two rows' vr ranges overlap (each vr maps back to exactly one row
  // element), row indices fit the index's int16.
  static constexpr bool consistent() {
    if (kRows > 0x7fff) return false;
    for (std::size_t i = 0; i < kRows; ++i) {
      if (static_cast<std::size_t>(Rows[i].id.value) != i) return false;
    }
    int total = 0;
    for (const auto& v : Rows) total += v.elements();
    int mapped = 0;
    for (const auto& e : vr_index) mapped += e.row >= 0 ? 1 : 0;
    if (mapped != total) return false;
    for (std::size_t i = 0; i < kRows; ++i) {
      for (int e = 0; e < Rows[i].elements(); ++e) {
        const auto& x = vr_index[Rows[i].vr + e];
        if (x.row != static_cast<int>(i) || x.element != e) return false;
      }
    }
    return true;
  }
};

// The typed value storage of one table: every row's elements from its slot.
template <const auto& Rows>
struct Values {
  using T = Table<Rows>;
  std::array<double, T::type_count(VarType::kFloat64)> f64{};
  std::array<std::int32_t, T::type_count(VarType::kInt32)> i32{};
  std::array<bool, T::type_count(VarType::kBoolean)> b{};
  std::array<std::string, T::type_count(VarType::kString)> s{};
};

// Name of one FMI 2 scalar: "q_joint[3]", "f_hat_W[1,2]", or the row name for scalars.
std::string scalar_name(const VariableDef& v, int element);
// Deterministic fingerprint of a table and a format tag (e.g. "footfall-estimator-fmu/1"), as
// the FMI 2 guid / FMI 3 instantiationToken, "{...}": two FNV-1a streams over every field of
// every row.
std::string table_token(std::span<const VariableDef> rows, std::string_view tag);
// Names for the XML.
std::string_view causality_name(Causality c);
std::string_view variability_name(Variability v);

// ---- log categories (the same set for every model; the descriptions are the model's) ----
enum class LogCategory : int {
  kEvents,  // the model's events (the estimator: FSM transitions)
  kCalls,   // every API call
  kStatusWarning,
  kStatusDiscard,
  kStatusError,
  kStatusFatal,
  kCount
};
inline constexpr int kNumLogCategories = static_cast<int>(LogCategory::kCount);
struct LogCategoryDef {
  std::string_view name;
  bool debug;  // only with debug logging on (otherwise on unless switched off)
};
inline constexpr std::array<LogCategoryDef, kNumLogCategories> kLogCategories = {{
    {"logEvents", true},
    {"logCalls", true},
    {"logStatusWarning", false},
    {"logStatusDiscard", false},
    {"logStatusError", false},
    {"logStatusFatal", false},
}};

// What the generator writes for one model besides its table.
struct ModelInfo {
  std::string_view title;        // documentation headings, e.g. "footfall estimator FMU"
  std::string_view description;  // the XML's description attribute, the documentation's summary
  // The documentation's time-convention paragraph (lines ending in '\n').
  std::string_view conventions;
  std::string_view table_source;  // the header holding the table (named in the documentation)
  std::span<const VariableDef> variables;
  std::array<std::string_view, kNumLogCategories> log_descriptions;  // in LogCategory order
  std::string (*instantiation_token)();
  double default_step;      // DefaultExperiment stepSize [s]
  bool direct_feedthrough;  // outputs at t depend on the inputs at t (ModelStructure)
};

namespace detail {
constexpr VarType fmi_type(estimator::ParamKind kind) {
  switch (kind) {
    case estimator::ParamKind::kReal: return VarType::kFloat64;
    case estimator::ParamKind::kBoolean: return VarType::kBoolean;
    case estimator::ParamKind::kInteger:
    case estimator::ParamKind::kChoice: return VarType::kInt32;
  }
  return VarType::kFloat64;
}

// The FMU variable of a parameter table's row (estimator/param_table.hpp): its name, type,
// unit, description and start are the table's; only the id and value reference are the FMU's.
template <class Row>
consteval VariableDef parameter_row(RowId id, const Row& p, std::uint32_t vr) {
  return {id, p.name, vr, Causality::kParameter, Variability::kFixed, fmi_type(p.kind), {0, 0},
          p.unit, p.doc, estimator::default_value(p)};
}

// The robot's leg map (robot.legs, model/leg_map_text.hpp) and the radius of feet without a
// collision sphere: the same two parameters in the plant and the estimator FMU.
consteval VariableDef leg_map_row(RowId id, std::uint32_t vr) {
  return {id, "robot.legs", vr, Causality::kParameter, Variability::kFixed, VarType::kString, {0, 0}, "",
          "Leg map of the urdf: \"\" = the loader's defaults; else LEG=FOOT[:ABAD:HIP:KNEE],... (LEG: FR FL "
          "RR RL; the URDF's link and joint names; model/leg_map_text.hpp), the grammar of footfall's --legs",
          0.0, nullptr, ""};
}
consteval VariableDef default_foot_radius_row(RowId id, std::uint32_t vr) {
  return {id, "robot.default_foot_radius", vr, Causality::kParameter, Variability::kFixed,
          VarType::kFloat64, {0, 0}, "m",
          "Foot sphere radius of a foot link without a <collision><sphere>, in (0, 1] "
          "(model::kMaxFootRadius)", 0.02};
}
consteval VariableDef balance_inertia_row(RowId id, std::uint32_t vr) {
  return {id, "robot.balance_inertia", vr, Causality::kParameter, Variability::kFixed,
          VarType::kBoolean, {0, 0}, "",
          "A moving body of the urdf whose principal moments break the triangle inequality: false "
          "refuses the file, true gives the body their mean (MuJoCo's balanceinertia)", 0.0};
}

}  // namespace detail

}  // namespace footfall::fmu
