// The generic part of footfall's FMU slots (the estimator slot, slot_estimator.hpp, and the
// controller slot, slot_controller.hpp): a slot is a table of ports the master OFFERS (FMU
// inputs) and a table it READS (FMU outputs); any FMI 2.0 / FMI 3.0 co-simulation FMU whose
// variables match the tables by name, type and size connects to it.
//
// A port is one variable in FMI 3 (an array of that many elements, a scalar for size 1) and
// scalars "<port>[i]" ("<port>[row,col]" for a matrix, 0-based, row-major) in FMI 2; a scalar
// "<port>[i]" is accepted in either version.
//
// Connection (connect_slot), every refusal an FmuError naming the FMU variable:
//  - each FMU variable of causality "input" must be an offered port (or one element of it) of
//    the same type and size;
//  - each REQUIRED output must exist with an accepted type and size, each present optional
//    output too (an FMI 2 port must have all its elements);
//  - parameters keep their start values unless set by name (SlotParameter): each name must be
//    a scalar FMU parameter (causality "parameter", not constant) of type Float64 / Real,
//    Int32 / Integer (an integral number in range), Boolean or String, and the value's kind
//    must be that type's.
//
// The per-tick plumbing (SlotInstance): the master fills one flat sample per type (the
// offered ports of that type in table order, each port's elements in a row); send() sets
// every value the FMU takes (one call per type: Float64, Int32, Boolean) unless a Float64
// value it takes is non-finite (then nothing is sent and send() returns false); read(o)
// reads output port o (one call) into the read buffer of the FMU's type.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "footfall/fmu/importer.hpp"

namespace footfall::fmu {

enum class SlotType : std::uint8_t { kFloat64, kInt32, kBoolean };
std::string_view slot_type_name(SlotType t);

struct SlotPort {
  std::string_view name;
  SlotType type;
  int rows;  // elements (a matrix: rows x cols)
  int cols;  // 0: a vector (or a scalar when rows == 1)
  bool required;
  bool int32_ok;  // an output that may also be Int32 (nonzero = true)
  std::string_view meaning;
  constexpr int elements() const { return cols == 0 ? rows : rows * cols; }
};

// One slot's tables. `name` ("estimator", "controller") and `order` (how a port's elements
// are laid out, e.g. "FR, FL, RR, RL") appear in the refusals.
struct SlotSpec {
  std::string_view name;
  std::span<const SlotPort> inputs;
  std::span<const SlotPort> outputs;
  std::string_view order;
};

// Offset of the offered port in its type's flat sample (the ports of that type before it).
int slot_flat_offset(const SlotSpec& spec, const SlotPort& port);
// Size of the flat sample of one type.
int slot_flat_size(const SlotSpec& spec, SlotType type);

// A parameter value given by name (a scenario's estimator.parameters / controller.parameters).
struct SlotParameter {
  enum class Kind : std::uint8_t { kNumber, kBoolean, kString };
  std::string name;
  Kind kind = Kind::kNumber;
  double number = 0.0;
  bool boolean = false;
  std::string text;
};

// The FMU's parameter `name`, if a scenario may set it; otherwise throws FmuError naming it
// (no such variable, listing the FMU's parameters; not a parameter; an array; a type the slot
// does not set).
const ModelVariable& slot_parameter(const ModelDescription& md, std::string_view name);
// The kind of value the parameter takes (Float64/Real, Int32/Integer: kNumber).
SlotParameter::Kind slot_parameter_kind(const ModelVariable& v);

// A scenario's port map: (slot port, FMU variable name) pairs, for an FMU whose variables are
// named otherwise. A mapped FMU variable stands for its port only (also when it has another
// port's name); a mapped port is read from / sent to its FMU variable only. Each port at most
// once, each FMU name at most once, ports of the slot only, whole variables (no "[i]").
using SlotPortMap = std::vector<std::pair<std::string, std::string>>;

// The checked name mapping of one FMU onto a slot.
struct SlotConnection {
  // Value references and, per value, the index into its type's flat sample.
  std::vector<std::uint32_t> in_f64_vrs, in_i32_vrs, in_bool_vrs;
  std::vector<int> in_f64_index, in_i32_index, in_bool_index;
  struct Output {
    bool present = false;
    SlotType fmu_type = SlotType::kFloat64;
    std::vector<std::uint32_t> vrs;  // FMI 3: one array vr; FMI 2: one per element
  };
  std::vector<Output> outputs;  // spec.outputs order
  std::vector<SlotParameter> parameters;
  std::span<const SlotPort> inputs;               // the spec's offered ports (for takes())
  bool takes(std::string_view input_port) const;  // the FMU has (part of) this input
};
// Throws FmuError naming the FMU variable (or parameter, or map entry) on the first refusal.
SlotConnection connect_slot(const ModelDescription& md, const SlotSpec& spec,
                            const std::vector<SlotParameter>& parameters,
                            const SlotPortMap& ports = {});

// One FMU instance connected to a slot: the flat samples, the per-tick set / get calls and
// the parameter setting. The FMU's errors come as FmuError (FmuInstance::check).
class SlotInstance {
 public:
  // Connects the FMU (errors prefixed "FMU '<path>': "), instantiates it and sets the
  // parameters.
  SlotInstance(std::shared_ptr<const Fmu> fmu, const SlotSpec& spec,
               const std::vector<SlotParameter>& parameters, LogHandler log,
               const std::string& instance_name, const SlotPortMap& ports = {});

  // The flat samples the master fills before send().
  std::vector<double>& f64_sample() { return flat_f64_; }
  std::vector<std::int32_t>& i32_sample() { return flat_i32_; }
  std::vector<char>& bool_sample() { return flat_bool_; }
  bool send();  // false: a Float64 value the FMU takes is non-finite (nothing sent)

  // Reads output port o (present) into the buffer of its FMU type; element i then reads as
  // f64(i) (a Float64 port), i32(i) (an Int32 port), flag(i) (Boolean, or Int32 nonzero).
  void read(std::size_t o);
  double f64(std::size_t i) const { return read_f64_[i]; }
  std::int32_t i32(std::size_t i) const { return read_i32_[i]; }
  bool flag(std::size_t i, std::size_t o) const {
    return connection_.outputs[o].fmu_type == SlotType::kInt32 ? read_i32_[i] != 0 : read_bool_[i];
  }
  bool present(std::size_t o) const { return connection_.outputs[o].present; }

  const SlotConnection& connection() const { return connection_; }
  FmuInstance& instance() { return *instance_; }
  const Fmu& fmu() const { return *fmu_; }

  // The FMU's state as bytes and back (FmuInstance::saved_state), for an FMU whose
  // modelDescription.xml declares canGetAndSetFMUState and canSerializeFMUState; otherwise
  // std::logic_error "<who>'s FMU '<path>' cannot save its state: its modelDescription.xml
  // does not declare canGetAndSetFMUState" (or canSerializeFMUState).
  std::vector<std::uint8_t> saved_state(const std::string& who);
  void restore_saved_state(const std::vector<std::uint8_t>& bytes);

 private:
  void set_parameters();

  std::shared_ptr<const Fmu> fmu_;
  SlotSpec spec_;
  SlotConnection connection_;
  std::unique_ptr<FmuInstance> instance_;
  std::vector<double> flat_f64_, f64_values_, read_f64_;
  std::vector<std::int32_t> flat_i32_, i32_values_, read_i32_;
  std::vector<char> flat_bool_;
  std::unique_ptr<bool[]> bool_values_, read_bool_;
};

}  // namespace footfall::fmu
