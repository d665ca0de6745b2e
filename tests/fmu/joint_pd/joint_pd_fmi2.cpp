// The joint PD controller (joint_pd_model.hpp) as an FMI 2.0 co-simulation FMU, written
// against the C API of the standard as footfall declares it (footfall/fmu/footfall_fmi2.h);
// the FMI 2 twin of joint_pd_fmi3.cpp.
//
// Variables (modelDescription_fmi2.xml), FMI 2 scalars: vr 0 time, vr 1..12 q_joint[0..11]
// and vr 13..24 qd_joint[0..11] (Real inputs), vr 25..36 tau_joint[0..11] (Real outputs),
// vr 37 kp, vr 38 kd, vr 39..41 q_nom_abad, q_nom_hip, q_nom_knee (Real parameters, fixed).
// Every function of the standard's co-simulation interface is exported; the FMU-state,
// derivative and asynchronous-status ones return fmi2Error.
#include <cstring>
#include <new>
#include <string>

#include "footfall/fmu/footfall_fmi2.h"
#include "joint_pd_model.hpp"

namespace {

using footfall::test_fmu::JointPd;
using footfall::test_fmu::kJoints;

enum class Mode { kInstantiated, kInitialization, kStep, kTerminated };

struct Instance {
  std::string name;
  fmi2CallbackFunctions callbacks{};
  Mode mode = Mode::kInstantiated;
  double time = 0.0;
  JointPd model;
};

constexpr fmi2ValueReference kTime = 0, kQ0 = 1, kQd0 = 13, kTau0 = 25, kKp = 37, kKd = 38,
                             kQNom0 = 39;

fmi2Status fail(Instance* in, const char* message) {
  if (in != nullptr && in->callbacks.logger != nullptr)
    in->callbacks.logger(in->callbacks.componentEnvironment, in->name.c_str(), fmi2Error,
                         "logStatusError", "%s", message);
  return fmi2Error;
}

Instance* cast(fmi2Component c) { return static_cast<Instance*>(c); }

bool in_range(fmi2ValueReference vr, fmi2ValueReference first, std::size_t n) {
  return vr >= first && vr < first + n;
}

// The parameter with this vr (nullptr: none).
double* parameter(Instance* in, fmi2ValueReference vr) {
  if (vr == kKp) return &in->model.kp;
  if (vr == kKd) return &in->model.kd;
  if (in_range(vr, kQNom0, 3)) return &in->model.q_nom[vr - kQNom0];
  return nullptr;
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
  const char* guid = "{8c2f4d1e-3a6b-4f0c-b1d7-jointpd2}";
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
    if (vr[i] == kTime)
      value[i] = in->time;
    else if (in_range(vr[i], kQ0, kJoints))
      value[i] = in->model.q[vr[i] - kQ0];
    else if (in_range(vr[i], kQd0, kJoints))
      value[i] = in->model.qd[vr[i] - kQd0];
    else if (in_range(vr[i], kTau0, kJoints))
      value[i] = in->model.tau(vr[i] - kTau0);
    else if (const double* p = parameter(in, vr[i]))
      value[i] = *p;
    else
      return fail(in, "GetReal: no Real variable with this vr");
  }
  return fmi2OK;
}

fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                       const fmi2Real value[]) {
  Instance* in = cast(c);
  for (size_t i = 0; i < nvr; ++i) {
    if (in_range(vr[i], kQ0, kJoints)) {
      in->model.q[vr[i] - kQ0] = value[i];
    } else if (in_range(vr[i], kQd0, kJoints)) {
      in->model.qd[vr[i] - kQd0] = value[i];
    } else if (double* p = parameter(in, vr[i])) {
      if (in->mode != Mode::kInstantiated && in->mode != Mode::kInitialization)
        return fail(in, "SetReal: the parameters are fixed after initialization");
      *p = value[i];
    } else {
      return fail(in, "SetReal: no settable Real variable with this vr");
    }
  }
  return fmi2OK;
}

fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference[], size_t nvr, fmi2Integer[]) {
  return nvr == 0 ? fmi2OK : fail(cast(c), "GetInteger: no Integer variable");
}

fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference[], size_t nvr,
                          const fmi2Integer[]) {
  return nvr == 0 ? fmi2OK : fail(cast(c), "SetInteger: no Integer variable");
}

fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference[], size_t nvr, fmi2Boolean[]) {
  return nvr == 0 ? fmi2OK : fail(cast(c), "GetBoolean: no Boolean variable");
}

fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference[], size_t nvr,
                          const fmi2Boolean[]) {
  return nvr == 0 ? fmi2OK : fail(cast(c), "SetBoolean: no Boolean variable");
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
