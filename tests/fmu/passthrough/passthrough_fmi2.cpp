// The schedule pass-through contact estimator (passthrough_model.hpp) as an FMI 2.0
// co-simulation FMU, written against the C API of the standard as footfall declares it
// (footfall/fmu/footfall_fmi2.h); the FMI 2 twin of passthrough_fmi3.cpp.
//
// Variables (modelDescription_fmi2.xml), FMI 2 scalars: vr 0 time, vr 1..4 s_phi[0..3]
// (Boolean inputs), vr 5..8 s_hat[0..3] (Boolean outputs), vr 9 lag_samples (Integer
// parameter, fixed, start 0, >= 0). Every function of the standard's co-simulation interface
// is exported; the FMU-state, derivative and asynchronous-status ones return fmi2Error.
#include <cstring>
#include <new>
#include <string>

#include "footfall/fmu/footfall_fmi2.h"
#include "passthrough_model.hpp"

namespace {

using footfall::test_fmu::Passthrough;

enum class Mode { kInstantiated, kInitialization, kStep, kTerminated };

struct Instance {
  std::string name;
  fmi2CallbackFunctions callbacks{};
  Mode mode = Mode::kInstantiated;
  double time = 0.0;
  Passthrough model;
};

constexpr fmi2ValueReference kTime = 0, kSPhi0 = 1, kSHat0 = 5, kLag = 9;

fmi2Status fail(Instance* in, const char* message) {
  if (in != nullptr && in->callbacks.logger != nullptr)
    in->callbacks.logger(in->callbacks.componentEnvironment, in->name.c_str(), fmi2Error,
                         "logStatusError", "%s", message);
  return fmi2Error;
}

Instance* cast(fmi2Component c) { return static_cast<Instance*>(c); }

bool is_leg(fmi2ValueReference vr, fmi2ValueReference first) {
  return vr >= first && vr < first + footfall::test_fmu::kLegs;
}

}  // namespace

extern "C" {

const char* fmi2GetTypesPlatform(void) { return FOOTFALL_FMI2_TYPES_PLATFORM; }
const char* fmi2GetVersion(void) { return FOOTFALL_FMI2_VERSION; }

fmi2Status fmi2SetDebugLogging(fmi2Component, fmi2Boolean, size_t, const fmi2String[]) {
  return fmi2OK;
}

fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type fmuType, fmi2String fmuGUID,
                              fmi2String, const fmi2CallbackFunctions* functions, fmi2Boolean,
                              fmi2Boolean) {
  const char* guid = "{5b1e0c4a-7d1f-4e8a-9c33-passthrough2}";
  if (fmuType != fmi2CoSimulation || fmuGUID == nullptr || std::strcmp(fmuGUID, guid) != 0)
    return nullptr;
  auto* in = new (std::nothrow) Instance;
  if (in == nullptr) return nullptr;
  in->name = instanceName != nullptr ? instanceName : "";
  if (functions != nullptr) in->callbacks = *functions;
  return in;
}

void fmi2FreeInstance(fmi2Component c) { delete cast(c); }

fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean, fmi2Real, fmi2Real startTime,
                               fmi2Boolean, fmi2Real) {
  Instance* in = cast(c);
  if (in->mode != Mode::kInstantiated) return fail(in, "SetupExperiment: wrong state");
  in->time = startTime;
  return fmi2OK;
}

fmi2Status fmi2EnterInitializationMode(fmi2Component c) {
  Instance* in = cast(c);
  if (in->mode != Mode::kInstantiated) return fail(in, "EnterInitializationMode: wrong state");
  in->mode = Mode::kInitialization;
  return fmi2OK;
}

fmi2Status fmi2ExitInitializationMode(fmi2Component c) {
  Instance* in = cast(c);
  if (in->mode != Mode::kInitialization) return fail(in, "ExitInitializationMode: wrong state");
  in->mode = Mode::kStep;
  return fmi2OK;
}

fmi2Status fmi2Terminate(fmi2Component c) {
  cast(c)->mode = Mode::kTerminated;
  return fmi2OK;
}

fmi2Status fmi2Reset(fmi2Component c) {
  Instance* in = cast(c);
  in->mode = Mode::kInstantiated;
  in->time = 0.0;
  in->model.reset();
  return fmi2OK;
}

fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                       fmi2Real value[]) {
  Instance* in = cast(c);
  for (size_t i = 0; i < nvr; ++i) {
    if (vr[i] != kTime) return fail(in, "GetReal: no Real variable with this vr");
    value[i] = in->time;
  }
  return fmi2OK;
}

fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference[], size_t nvr, const fmi2Real[]) {
  return nvr == 0 ? fmi2OK : fail(cast(c), "SetReal: no settable Real variable");
}

fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                          fmi2Integer value[]) {
  Instance* in = cast(c);
  for (size_t i = 0; i < nvr; ++i) {
    if (vr[i] != kLag) return fail(in, "GetInteger: no Integer variable with this vr");
    value[i] = in->model.lag();
  }
  return fmi2OK;
}

fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                          const fmi2Integer value[]) {
  Instance* in = cast(c);
  for (size_t i = 0; i < nvr; ++i) {
    if (vr[i] != kLag) return fail(in, "SetInteger: no settable Integer variable with this vr");
    if (in->mode != Mode::kInstantiated && in->mode != Mode::kInitialization)
      return fail(in, "SetInteger: lag_samples is fixed after initialization");
    if (value[i] < 0) return fail(in, "SetInteger: lag_samples must be >= 0");
    in->model.set_lag(value[i]);
  }
  return fmi2OK;
}

fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                          fmi2Boolean value[]) {
  Instance* in = cast(c);
  const footfall::test_fmu::Legs s_hat = in->model.s_hat();
  for (size_t i = 0; i < nvr; ++i) {
    if (is_leg(vr[i], kSHat0))
      value[i] = s_hat[vr[i] - kSHat0] ? fmi2True : fmi2False;
    else if (is_leg(vr[i], kSPhi0))
      value[i] = in->model.s_phi()[vr[i] - kSPhi0] ? fmi2True : fmi2False;
    else
      return fail(in, "GetBoolean: no Boolean variable with this vr");
  }
  return fmi2OK;
}

fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                          const fmi2Boolean value[]) {
  Instance* in = cast(c);
  for (size_t i = 0; i < nvr; ++i) {
    if (!is_leg(vr[i], kSPhi0)) return fail(in, "SetBoolean: only s_phi[0..3] are settable");
    in->model.s_phi()[vr[i] - kSPhi0] = value[i] != fmi2False;
  }
  return fmi2OK;
}

fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference[], size_t nvr, fmi2String[]) {
  return nvr == 0 ? fmi2OK : fail(cast(c), "GetString: no String variable");
}

fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference[], size_t nvr,
                         const fmi2String[]) {
  return nvr == 0 ? fmi2OK : fail(cast(c), "SetString: no String variable");
}

fmi2Status fmi2DoStep(fmi2Component c, fmi2Real currentCommunicationPoint,
                      fmi2Real communicationStepSize, fmi2Boolean) {
  Instance* in = cast(c);
  if (in->mode != Mode::kStep) return fail(in, "DoStep: not in step mode");
  if (!(communicationStepSize > 0)) return fail(in, "DoStep: the step size must be > 0");
  in->model.commit();
  in->time = currentCommunicationPoint + communicationStepSize;
  return fmi2OK;
}

// Not supported (capability flags false in modelDescription_fmi2.xml).
fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate*) {
  return fail(cast(c), "GetFMUstate: not supported");
}
fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate) {
  return fail(cast(c), "SetFMUstate: not supported");
}
fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate* state) {
  if (state == nullptr || *state == nullptr) return fmi2OK;
  return fail(cast(c), "FreeFMUstate: not supported");
}
fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate, size_t*) {
  return fail(cast(c), "SerializedFMUstateSize: not supported");
}
fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate, fmi2Byte[], size_t) {
  return fail(cast(c), "SerializeFMUstate: not supported");
}
fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte[], size_t, fmi2FMUstate*) {
  return fail(cast(c), "DeSerializeFMUstate: not supported");
}
fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference[], size_t,
                                        const fmi2ValueReference[], size_t, const fmi2Real[],
                                        fmi2Real[]) {
  return fail(cast(c), "GetDirectionalDerivative: not supported");
}
fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference[], size_t,
                                       const fmi2Integer[], const fmi2Real[]) {
  return fail(cast(c), "SetRealInputDerivatives: not supported");
}
fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference[], size_t,
                                        const fmi2Integer[], fmi2Real[]) {
  return fail(cast(c), "GetRealOutputDerivatives: not supported");
}
fmi2Status fmi2CancelStep(fmi2Component c) { return fail(cast(c), "CancelStep: not supported"); }
fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind, fmi2Status*) {
  return fail(cast(c), "GetStatus: not supported (no asynchronous steps)");
}
fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind, fmi2Real*) {
  return fail(cast(c), "GetRealStatus: not supported");
}
fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind, fmi2Integer*) {
  return fail(cast(c), "GetIntegerStatus: not supported");
}
fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind, fmi2Boolean*) {
  return fail(cast(c), "GetBooleanStatus: not supported");
}
fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind, fmi2String*) {
  return fail(cast(c), "GetStringStatus: not supported");
}

}  // extern "C"
