// The FMI 3.0 co-simulation skeleton of footfall's test FMUs (passthrough/, joint_pd/): the
// instance, its modes (instantiated -> initialization -> step -> terminated, reset back to
// instantiated), the error log, and every function of the standard's C API as footfall declares
// it (footfall/fmu/footfall_fmi3.h), defined once in fmi3_skeleton.cpp. A test FMU supplies
// only its model: a Model subclass (its variables' get/set by value reference, its doStep, its
// reset), its instantiation token and make_model(). It is independent of footfall's own FMU
// code (fmu/src): the test FMUs stand in for FMUs written by a third party.
//
// What the skeleton does for every model:
//  - fmi3InstantiateCoSimulation: NULL unless the token is instantiation_token(); the other
//    interface types' instantiate functions NULL (co-simulation only);
//  - Enter/ExitInitializationMode, DoStep (step size > 0, in step mode; time = point + step,
//    no events, no early return), Terminate, Reset (time 0, Model::reset);
//  - Get/Set Float64, Int32, Boolean: the Model's overrides; by default, nvr == 0 is OK and
//    anything else an error "Get<Type>: no <Type> variable"; String likewise;
//  - FMU state: the instance's mode and time and the model's bytes (saved_state.hpp) when the
//    model saves (Model::save), else refused "not supported" (canGetAndSetFMUState="false");
//    the six functions left out when compiled with FOOTFALL_TEST_FMU_WITHOUT_STATE_FUNCTIONS
//    (an exporter that omitted them);
//  - the other variable types, derivatives, clocks, event mode and model exchange: fmi3Error,
//    "<function>: not supported by this FMU" (no such variables in the modelDescription).
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "footfall/fmu/footfall_fmi3.h"

namespace footfall::test_fmu::fmi3 {

enum class Mode { kInstantiated, kInitialization, kStep, kTerminated };

class Model;

struct Instance {
  std::string name;
  fmi3InstanceEnvironment env = nullptr;
  fmi3LogMessageCallback log = nullptr;
  Mode mode = Mode::kInstantiated;
  double time = 0.0;
  std::unique_ptr<Model> model;

  // Parameters (causality parameter, variability fixed) are settable until initialization ends.
  bool parameters_settable() const {
    return mode == Mode::kInstantiated || mode == Mode::kInitialization;
  }
};

// Logs `message` as an error through the instance's callback (if any); returns fmi3Error.
inline fmi3Status fail(Instance* in, const std::string& message) {
  if (in != nullptr && in->log != nullptr)
    in->log(in->env, fmi3Error, "logStatusError", message.c_str());
  return fmi3Error;
}

// A test FMU's model. The get/set functions receive the arguments of the C API's functions of
// the same name (values: nValues of them) and the instance (its time, mode, fail).
class Model {
 public:
  Model() = default;
  Model(const Model&) = delete;
  Model& operator=(const Model&) = delete;
  virtual ~Model() = default;

  virtual fmi3Status get_float64(Instance& in, const fmi3ValueReference vrs[], size_t nvr,
                                 fmi3Float64 values[], size_t n);
  virtual fmi3Status set_float64(Instance& in, const fmi3ValueReference vrs[], size_t nvr,
                                 const fmi3Float64 values[], size_t n);
  virtual fmi3Status get_int32(Instance& in, const fmi3ValueReference vrs[], size_t nvr,
                               fmi3Int32 values[], size_t n);
  virtual fmi3Status set_int32(Instance& in, const fmi3ValueReference vrs[], size_t nvr,
                               const fmi3Int32 values[], size_t n);
  virtual fmi3Status get_boolean(Instance& in, const fmi3ValueReference vrs[], size_t nvr,
                                 fmi3Boolean values[], size_t n);
  virtual fmi3Status set_boolean(Instance& in, const fmi3ValueReference vrs[], size_t nvr,
                                 const fmi3Boolean values[], size_t n);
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
  // fmi3Reset: back to the start values.
  virtual void reset() = 0;
};

// Defined by each test FMU.
const char* instantiation_token();
std::unique_ptr<Model> make_model();

}  // namespace footfall::test_fmu::fmi3
