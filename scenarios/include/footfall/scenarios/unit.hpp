// A unit of footfall's co-simulation: a part of the closed loop (plant, joint PD, probe, ...)
// with declared ports, stepped by the master (master.hpp) on one fixed grid.
//
// Clock: every unit of a run has the same sample period h; sample k is at t_k = k h (computed
// as k * h, never accumulated). At each k the master calls, for every unit in feedthrough order
// (master.hpp),
//   output(k)   the unit's outputs at t_k, from its state and its *feedthrough* inputs at t_k
//               (those already written by the units before it in the order);
// then, unless the run ends at k, for every unit in the same order
//   update(k)   advance the unit's state over (t_k, t_k+1] from any of its inputs at t_k
//               (the non-feedthrough ones are read only here: e.g. the plant's torques, held
//               over the interval, as an FMU's inputs are over a doStep).
// So a unit without feedthrough (the plant, a scheduler) is a Moore machine, one with
// feedthrough a Mealy machine, and a loop is well posed when no cycle passes only over
// feedthrough inputs (Drake's and FMI's rule; the master refuses such a wiring).
//
// Ports are typed C++ values, not copies: an output is the address of a value the unit owns
// and rewrites in output(k) (stable for the unit's life); an input is a pointer the master
// sets, once, to the output it is wired to. Reading an input is one indirection, and nothing
// is copied or allocated per tick. Each port declares (PortInfo) its type's name and, for a
// vector, its size and SI unit, so that the master can check a wiring before a run; an output
// may be marked ground truth (only probes may read it: an estimator or controller that saw the
// truth would be cheating), and a unit may be a probe (it observes and records, its outputs
// feed nothing).
//
// A unit asks the run to end by returning TickResult::kStop from output(k) (a probe that sees
// the robot fall); the master then finishes sample k's outputs and does not update.
//
// Save / restore (like MuJoCo's mj_getState / mj_setState, FMI's Get/SetFMUState): save() is
// called after output(k) (where Master::run pauses, master.hpp) and returns the unit's state
// there: its outputs' values and everything update(k) and the later ticks read besides its
// inputs (the inputs are other units' outputs, saved by them). restore() of that state into
// the same unit, or one built the same way, makes it equal bit for bit to the unit at the save:
// the same outputs now, and for the same inputs the same outputs at every later sample. A state
// is opaque; restoring it into another kind of unit throws std::invalid_argument naming the
// unit. A unit that cannot save (the default) throws std::logic_error naming itself.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <tuple>
#include <typeindex>
#include <utility>
#include <vector>

namespace footfall::scenarios {

struct PortInfo {
  PortInfo(std::string type_name, int n = -1,
           std::string si_unit = "")  // NOLINT(google-explicit-constructor)
      : type(std::move(type_name)), size(n), unit(std::move(si_unit)) {}
  std::string type;  // the value's type as messages name it ("PlantSample", "VectorXd")
  int size;          // elements of a vector port; -1: a structure (its header documents it)
  std::string unit;  // SI unit of the elements ("N m", "rad"); "" for none or a structure
};

enum class TickResult { kContinue, kStop };

class UnitState {
 public:
  virtual ~UnitState() = default;
};

class Unit {
 public:
  struct Output {
    std::string name;
    PortInfo info;
    std::type_index type;
    const void* value;
    bool truth;  // ground truth: probes only
  };
  struct Input {
    std::string name;
    PortInfo info;
    std::type_index type;
    void* slot;                                   // the unit's `const T*` member
    void (*bind)(void* slot, const void* value);  // sets it to the connected output's value
    bool feedthrough;  // read in output(k) (true) or only in update(k) (false)
  };

  Unit(std::string name, double period, bool probe = false)
      : name_(std::move(name)), period_(period), probe_(probe) {}
  virtual ~Unit() = default;
  Unit(const Unit&) = delete;
  Unit& operator=(const Unit&) = delete;

  const std::string& name() const { return name_; }
  double period() const { return period_; }  // h [s]
  bool is_probe() const { return probe_; }
  const std::vector<Output>& outputs() const { return outputs_; }
  const std::vector<Input>& inputs() const { return inputs_; }

  virtual TickResult output(long long k) = 0;
  virtual void update(long long k) { (void)k; }

  // The unit's state after output(k) (see above); non-const: an FMU's state is taken by a call.
  virtual std::unique_ptr<UnitState> save() {
    throw std::logic_error("unit '" + name_ + "' cannot save its state");
  }
  virtual void restore(const UnitState& state) {
    (void)state;
    throw std::logic_error("unit '" + name_ + "' cannot restore a state");
  }

 protected:
  // A state that is a copy of the given members (values; a reference member copies the object
  // it refers to), and its copy back into them: the save / restore of a unit whose state is
  // plain values.
  template <class... T>
  class CopiedState final : public UnitState {
   public:
    explicit CopiedState(const T&... v) : values(v...) {}
    std::tuple<T...> values;
  };
  template <class... T>
  static std::unique_ptr<UnitState> copy_of(const T&... members) {
    return std::make_unique<CopiedState<T...>>(members...);
  }
  template <class... T>
  void copy_back(const UnitState& state, T&... members) const {
    std::tie(members...) = saved_values(state, members...);
  }
  // The values copy_back(state, members...) would copy, to check before anything changes.
  template <class... T>
  const std::tuple<T...>& saved_values(const UnitState& state, const T&... /*members*/) const {
    return state_of<CopiedState<T...>>(state).values;
  }
  // `state` as the unit's own state type S; std::invalid_argument naming the unit if it is not.
  template <class S>
  const S& state_of(const UnitState& state) const {
    const auto* s = dynamic_cast<const S*>(&state);
    if (s == nullptr)
      throw std::invalid_argument("unit '" + name_ + "': the state to restore is not one it saved");
    return *s;
  }

  // `value` must outlive the unit's runs; output(k) rewrites it in place.
  template <class T>
  void add_output(std::string name, const T* value, PortInfo info, bool truth = false) {
    outputs_.push_back({std::move(name), std::move(info), std::type_index(typeid(T)),
                        static_cast<const void*>(value), truth});
  }
  // `slot` is the unit's `const T*` member; the master points it at the connected output.
  template <class T>
  void add_input(std::string name, const T** slot, PortInfo info, bool feedthrough) {
    inputs_.push_back(
        {std::move(name), std::move(info), std::type_index(typeid(T)), static_cast<void*>(slot),
         [](void* s, const void* v) { *static_cast<const T**>(s) = static_cast<const T*>(v); },
         feedthrough});
  }

 private:
  std::string name_;
  double period_;
  bool probe_;
  std::vector<Output> outputs_;
  std::vector<Input> inputs_;
};

}  // namespace footfall::scenarios
