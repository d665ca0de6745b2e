// The FMI 2.0 co-simulation skeleton of footfall's test FMUs (passthrough/, joint_pd/), the
// FMI 2 twin of fmi3_skeleton.hpp: the instance, its modes (instantiated -> initialization ->
// step -> terminated, reset back to instantiated), the error log, and every function of the
// standard's co-simulation interface as footfall declares it (footfall/fmu/footfall_fmi2.h),
// defined once in fmi2_skeleton.cpp. A test FMU supplies only its model: a Model subclass (its
// scalar variables' get/set by value reference, its doStep, its reset), its GUID and
// make_model(). It is independent of footfall's own FMU code (fmu/src).
//
// What the skeleton does for every model:
//  - fmi2Instantiate: NULL unless fmuType is fmi2CoSimulation and the GUID is guid();
//  - SetupExperiment (start time), Enter/ExitInitializationMode, DoStep (step size > 0, in
//    step mode; time = point + step), Terminate, Reset (time 0, Model::reset);
//  - Get/Set Real, Integer, Boolean: the Model's overrides; by default, nvr == 0 is OK and
//    anything else an error "Get<Type>: no <Type> variable"; String likewise;
//  - FMU state, derivatives and the asynchronous-status functions: fmi2Error (capability
//    flags false in the modelDescription).
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "footfall/fmu/footfall_fmi2.h"

namespace footfall::test_fmu::fmi2 {

enum class Mode { kInstantiated, kInitialization, kStep, kTerminated };

class Model;

struct Instance {
  std::string name;
  fmi2CallbackFunctions callbacks{};
  Mode mode = Mode::kInstantiated;
  double time = 0.0;
  std::unique_ptr<Model> model;

  // Parameters (causality parameter, variability fixed) are settable until initialization ends.
  bool parameters_settable() const {
    return mode == Mode::kInstantiated || mode == Mode::kInitialization;
  }
};

// Logs `message` as an error through the instance's logger (if any); returns fmi2Error.
inline fmi2Status fail(Instance* in, const char* message) {
  if (in != nullptr && in->callbacks.logger != nullptr)
    in->callbacks.logger(in->callbacks.componentEnvironment, in->name.c_str(), fmi2Error,
                         "logStatusError", "%s", message);
  return fmi2Error;
}

// Whether vr is one of the n value references first, first + 1, ... (an FMI 2 array).
inline bool in_range(fmi2ValueReference vr, fmi2ValueReference first, std::size_t n) {
  return vr >= first && vr < first + n;
}

// A test FMU's model. The get/set functions receive the arguments of the C API's functions of
// the same name (one value per value reference) and the instance (its time, mode, fail).
class Model {
 public:
  Model() = default;
  Model(const Model&) = delete;
  Model& operator=(const Model&) = delete;
  virtual ~Model() = default;

  virtual fmi2Status get_real(Instance& in, const fmi2ValueReference vr[], size_t nvr,
                              fmi2Real value[]);
  virtual fmi2Status set_real(Instance& in, const fmi2ValueReference vr[], size_t nvr,
                              const fmi2Real value[]);
  virtual fmi2Status get_integer(Instance& in, const fmi2ValueReference vr[], size_t nvr,
                                 fmi2Integer value[]);
  virtual fmi2Status set_integer(Instance& in, const fmi2ValueReference vr[], size_t nvr,
                                 const fmi2Integer value[]);
  virtual fmi2Status get_boolean(Instance& in, const fmi2ValueReference vr[], size_t nvr,
                                 fmi2Boolean value[]);
  virtual fmi2Status set_boolean(Instance& in, const fmi2ValueReference vr[], size_t nvr,
                                 const fmi2Boolean value[]);
  // doStep's model part, before time advances (the step's checks have passed).
  virtual void step() {}
  // The FMU state's model part (saved_state.hpp): false (the default) for a model that keeps
  // no states (GetFMUState then fails "not supported"); load false for bytes it did not save.
  virtual bool save(std::vector<unsigned char>& bytes) const {
    (void)bytes;
    return false;
  }
  virtual bool load(const std::vector<unsigned char>& bytes) {
    (void)bytes;
    return false;
  }
  // fmi2Reset: back to the start values.
  virtual void reset() = 0;
};

// Defined by each test FMU.
const char* guid();
std::unique_ptr<Model> make_model();

}  // namespace footfall::test_fmu::fmi2
