// The joint PD controller (joint_pd_model.hpp) as an FMI 3.0 co-simulation FMU, written
// against the C API of the standard as footfall declares it (footfall/fmu/footfall_fmi3.h). It
// stands in for a third-party controller FMU: it knows nothing of footfall beyond the standard
// and the controller slot's names (footfall/fmu/slot_controller.hpp).
//
// Variables (modelDescription_fmi3.xml): vr 0 time, vr 1 q_joint Float64[12] input, vr 2
// qd_joint Float64[12] input, vr 3 tau_joint Float64[12] output, vr 4 kp, vr 5 kd, vr 6..8
// q_nom_abad, q_nom_hip, q_nom_knee (Float64 parameters, fixed).
// Exports every function of the standard: the co-simulation ones work; FMU state, other
// variable types, derivatives, clocks, event mode and model exchange return fmi3Error
// (canGetAndSetFMUState="false", no such variables), the other interface types' instantiate
// functions NULL.
#include <cstring>
#include <new>
#include <string>

#include "footfall/fmu/footfall_fmi3.h"
#include "joint_pd_model.hpp"

namespace {

using footfall::test_fmu::JointPd;
using footfall::test_fmu::kJoints;

enum class Mode { kInstantiated, kInitialization, kStep, kTerminated };

struct Instance {
  std::string name;
  fmi3InstanceEnvironment env = nullptr;
  fmi3LogMessageCallback log = nullptr;
  Mode mode = Mode::kInstantiated;
  double time = 0.0;
  JointPd model;
};

constexpr fmi3ValueReference kTime = 0, kQ = 1, kQd = 2, kTau = 3, kKp = 4, kKd = 5, kQNom0 = 6;

fmi3Status fail(Instance* in, const std::string& message) {
  if (in != nullptr && in->log != nullptr)
    in->log(in->env, fmi3Error, "logStatusError", message.c_str());
  return fmi3Error;
}

Instance* cast(fmi3Instance instance) { return static_cast<Instance*>(instance); }

// The parameter with this vr (nullptr: none).
double* parameter(Instance* in, fmi3ValueReference vr) {
  if (vr == kKp) return &in->model.kp;
  if (vr == kKd) return &in->model.kd;
  if (vr >= kQNom0 && vr < kQNom0 + 3) return &in->model.q_nom[vr - kQNom0];
  return nullptr;
}

}  // namespace

extern "C" {

FOOTFALL_FMI3_EXPORT const char* fmi3GetVersion(void) { return FOOTFALL_FMI3_VERSION; }

FOOTFALL_FMI3_EXPORT fmi3Status fmi3SetDebugLogging(fmi3Instance, fmi3Boolean, size_t,
                                                    const fmi3String[]) {
  return fmi3OK;
}

FOOTFALL_FMI3_EXPORT fmi3Instance fmi3InstantiateCoSimulation(
    fmi3String instanceName, fmi3String instantiationToken, fmi3String, fmi3Boolean, fmi3Boolean,
    fmi3Boolean, fmi3Boolean, const fmi3ValueReference[], size_t,
    fmi3InstanceEnvironment instanceEnvironment, fmi3LogMessageCallback logMessage,
    fmi3IntermediateUpdateCallback) {
  const char* token = "{8c2f4d1e-3a6b-4f0c-b1d7-jointpd3}";
  if (instantiationToken == nullptr || std::strcmp(instantiationToken, token) != 0) return nullptr;
  auto* in = new (std::nothrow) Instance;
  if (in == nullptr) return nullptr;
  in->name = instanceName != nullptr ? instanceName : "";
  in->env = instanceEnvironment;
  in->log = logMessage;
  return in;
}

FOOTFALL_FMI3_EXPORT void fmi3FreeInstance(fmi3Instance instance) { delete cast(instance); }

FOOTFALL_FMI3_EXPORT fmi3Status fmi3EnterInitializationMode(fmi3Instance instance, fmi3Boolean,
                                                            fmi3Float64, fmi3Float64 startTime,
                                                            fmi3Boolean, fmi3Float64) {
  Instance* in = cast(instance);
  if (in->mode != Mode::kInstantiated) return fail(in, "EnterInitializationMode: wrong state");
  in->mode = Mode::kInitialization;
  in->time = startTime;
  return fmi3OK;
}

FOOTFALL_FMI3_EXPORT fmi3Status fmi3ExitInitializationMode(fmi3Instance instance) {
  Instance* in = cast(instance);
  if (in->mode != Mode::kInitialization) return fail(in, "ExitInitializationMode: wrong state");
  in->mode = Mode::kStep;
  return fmi3OK;
}

FOOTFALL_FMI3_EXPORT fmi3Status fmi3DoStep(
    fmi3Instance instance, fmi3Float64 currentCommunicationPoint, fmi3Float64 communicationStepSize,
    fmi3Boolean, fmi3Boolean* eventHandlingNeeded, fmi3Boolean* terminateSimulation,
    fmi3Boolean* earlyReturn, fmi3Float64* lastSuccessfulTime) {
  Instance* in = cast(instance);
  if (in->mode != Mode::kStep) return fail(in, "DoStep: not in step mode");
  if (!(communicationStepSize > 0)) return fail(in, "DoStep: the step size must be > 0");
  in->time = currentCommunicationPoint + communicationStepSize;
  if (eventHandlingNeeded != nullptr) *eventHandlingNeeded = fmi3False;
  if (terminateSimulation != nullptr) *terminateSimulation = fmi3False;
  if (earlyReturn != nullptr) *earlyReturn = fmi3False;
  if (lastSuccessfulTime != nullptr) *lastSuccessfulTime = in->time;
  return fmi3OK;
}

FOOTFALL_FMI3_EXPORT fmi3Status fmi3Terminate(fmi3Instance instance) {
  cast(instance)->mode = Mode::kTerminated;
  return fmi3OK;
}

FOOTFALL_FMI3_EXPORT fmi3Status fmi3Reset(fmi3Instance instance) {
  Instance* in = cast(instance);
  in->mode = Mode::kInstantiated;
  in->time = 0.0;
  in->model.reset();
  return fmi3OK;
}

// Values: time and the parameters one each, q_joint, qd_joint and tau_joint 12 each, in the
// order of the value references.
FOOTFALL_FMI3_EXPORT fmi3Status fmi3GetFloat64(fmi3Instance instance,
                                               const fmi3ValueReference vrs[], size_t nvr,
                                               fmi3Float64 values[], size_t n) {
  Instance* in = cast(instance);
  size_t k = 0;
  for (size_t i = 0; i < nvr; ++i) {
    const fmi3ValueReference vr = vrs[i];
    const bool array = vr == kQ || vr == kQd || vr == kTau;
    if (k + (array ? kJoints : 1) > n) return fail(in, "GetFloat64: nValues too small");
    if (vr == kTime) {
      values[k++] = in->time;
    } else if (const double* p = parameter(in, vr)) {
      values[k++] = *p;
    } else if (array) {
      for (size_t j = 0; j < kJoints; ++j)
        values[k++] = vr == kQ ? in->model.q[j] : vr == kQd ? in->model.qd[j] : in->model.tau(j);
    } else {
      return fail(in, "GetFloat64: no Float64 variable with this vr");
    }
  }
  return k == n ? fmi3OK : fail(in, "GetFloat64: nValues does not match the variables");
}

FOOTFALL_FMI3_EXPORT fmi3Status fmi3SetFloat64(fmi3Instance instance,
                                               const fmi3ValueReference vrs[], size_t nvr,
                                               const fmi3Float64 values[], size_t n) {
  Instance* in = cast(instance);
  size_t k = 0;
  for (size_t i = 0; i < nvr; ++i) {
    const fmi3ValueReference vr = vrs[i];
    if (vr == kQ || vr == kQd) {
      if (k + kJoints > n) return fail(in, "SetFloat64: nValues too small");
      for (size_t j = 0; j < kJoints; ++j) (vr == kQ ? in->model.q : in->model.qd)[j] = values[k++];
    } else if (double* p = parameter(in, vr)) {
      if (in->mode != Mode::kInstantiated && in->mode != Mode::kInitialization)
        return fail(in, "SetFloat64: the parameters are fixed after initialization");
      if (k + 1 > n) return fail(in, "SetFloat64: nValues too small");
      *p = values[k++];
    } else {
      return fail(in, "SetFloat64: no settable Float64 variable with this vr");
    }
  }
  return k == n ? fmi3OK : fail(in, "SetFloat64: nValues does not match the variables");
}

FOOTFALL_FMI3_EXPORT fmi3Status fmi3GetInt32(fmi3Instance instance, const fmi3ValueReference[],
                                             size_t nvr, fmi3Int32[], size_t) {
  return nvr == 0 ? fmi3OK : fail(cast(instance), "GetInt32: no Int32 variable");
}

FOOTFALL_FMI3_EXPORT fmi3Status fmi3SetInt32(fmi3Instance instance, const fmi3ValueReference[],
                                             size_t nvr, const fmi3Int32[], size_t) {
  return nvr == 0 ? fmi3OK : fail(cast(instance), "SetInt32: no Int32 variable");
}

FOOTFALL_FMI3_EXPORT fmi3Status fmi3GetBoolean(fmi3Instance instance, const fmi3ValueReference[],
                                               size_t nvr, fmi3Boolean[], size_t) {
  return nvr == 0 ? fmi3OK : fail(cast(instance), "GetBoolean: no Boolean variable");
}

FOOTFALL_FMI3_EXPORT fmi3Status fmi3SetBoolean(fmi3Instance instance, const fmi3ValueReference[],
                                               size_t nvr, const fmi3Boolean[], size_t) {
  return nvr == 0 ? fmi3OK : fail(cast(instance), "SetBoolean: no Boolean variable");
}

FOOTFALL_FMI3_EXPORT fmi3Status fmi3GetString(fmi3Instance instance, const fmi3ValueReference[],
                                              size_t nvr, fmi3String[], size_t) {
  return nvr == 0 ? fmi3OK : fail(cast(instance), "GetString: no String variable");
}

FOOTFALL_FMI3_EXPORT fmi3Status fmi3SetString(fmi3Instance instance, const fmi3ValueReference[],
                                              size_t nvr, const fmi3String[], size_t) {
  return nvr == 0 ? fmi3OK : fail(cast(instance), "SetString: no String variable");
}

FOOTFALL_FMI3_EXPORT fmi3Status fmi3GetFMUState(fmi3Instance instance, fmi3FMUState*) {
  return fail(cast(instance), "GetFMUState: not supported");
}
FOOTFALL_FMI3_EXPORT fmi3Status fmi3SetFMUState(fmi3Instance instance, fmi3FMUState) {
  return fail(cast(instance), "SetFMUState: not supported");
}
FOOTFALL_FMI3_EXPORT fmi3Status fmi3FreeFMUState(fmi3Instance instance, fmi3FMUState* state) {
  if (state == nullptr || *state == nullptr) return fmi3OK;
  return fail(cast(instance), "FreeFMUState: not supported");
}
FOOTFALL_FMI3_EXPORT fmi3Status fmi3SerializedFMUStateSize(fmi3Instance instance, fmi3FMUState,
                                                           size_t*) {
  return fail(cast(instance), "SerializedFMUStateSize: not supported");
}
FOOTFALL_FMI3_EXPORT fmi3Status fmi3SerializeFMUState(fmi3Instance instance, fmi3FMUState,
                                                      fmi3Byte[], size_t) {
  return fail(cast(instance), "SerializeFMUState: not supported");
}
FOOTFALL_FMI3_EXPORT fmi3Status fmi3DeserializeFMUState(fmi3Instance instance, const fmi3Byte[],
                                                        size_t, fmi3FMUState*) {
  return fail(cast(instance), "DeserializeFMUState: not supported");
}

// ---- the rest of the standard's functions: refused ----
#define JOINT_PD_REFUSE(name) return fail(cast(instance), #name ": not supported by this FMU")
// NOLINTBEGIN(bugprone-macro-parentheses): T is a type in a parameter list, T[] cannot be
// parenthesized.
#define JOINT_PD_GETSET(T, N)                                                                   \
  FOOTFALL_FMI3_EXPORT fmi3Status fmi3Get##N(fmi3Instance instance, const fmi3ValueReference[], \
                                             size_t nvr, T[], size_t) {                         \
    if (nvr == 0) return fmi3OK;                                                                \
    JOINT_PD_REFUSE(fmi3Get##N);                                                                \
  }                                                                                             \
  FOOTFALL_FMI3_EXPORT fmi3Status fmi3Set##N(fmi3Instance instance, const fmi3ValueReference[], \
                                             size_t nvr, const T[], size_t) {                   \
    if (nvr == 0) return fmi3OK;                                                                \
    JOINT_PD_REFUSE(fmi3Set##N);                                                                \
  }
// NOLINTEND(bugprone-macro-parentheses)
JOINT_PD_GETSET(fmi3Float32, Float32)
JOINT_PD_GETSET(fmi3Int8, Int8)
JOINT_PD_GETSET(fmi3UInt8, UInt8)
JOINT_PD_GETSET(fmi3Int16, Int16)
JOINT_PD_GETSET(fmi3UInt16, UInt16)
JOINT_PD_GETSET(fmi3UInt32, UInt32)
JOINT_PD_GETSET(fmi3Int64, Int64)
JOINT_PD_GETSET(fmi3UInt64, UInt64)
#undef JOINT_PD_GETSET

FOOTFALL_FMI3_EXPORT fmi3Instance fmi3InstantiateModelExchange(fmi3String, fmi3String, fmi3String,
                                                               fmi3Boolean, fmi3Boolean,
                                                               fmi3InstanceEnvironment,
                                                               fmi3LogMessageCallback) {
  return nullptr;  // co-simulation only
}
FOOTFALL_FMI3_EXPORT fmi3Instance fmi3InstantiateScheduledExecution(
    fmi3String, fmi3String, fmi3String, fmi3Boolean, fmi3Boolean, fmi3InstanceEnvironment,
    fmi3LogMessageCallback, fmi3ClockUpdateCallback, fmi3LockPreemptionCallback,
    fmi3UnlockPreemptionCallback) {
  return nullptr;
}
FOOTFALL_FMI3_EXPORT fmi3Status fmi3EnterEventMode(fmi3Instance instance) {
  JOINT_PD_REFUSE(fmi3EnterEventMode);
}
FOOTFALL_FMI3_EXPORT fmi3Status fmi3EnterStepMode(fmi3Instance instance) {
  JOINT_PD_REFUSE(fmi3EnterStepMode);
}
FOOTFALL_FMI3_EXPORT fmi3Status fmi3GetBinary(fmi3Instance instance, const fmi3ValueReference[],
                                              size_t, size_t[], fmi3Binary[], size_t) {
  JOINT_PD_REFUSE(fmi3GetBinary);
}
FOOTFALL_FMI3_EXPORT fmi3Status fmi3SetBinary(fmi3Instance instance, const fmi3ValueReference[],
                                              size_t, const size_t[], const fmi3Binary[], size_t) {
  JOINT_PD_REFUSE(fmi3SetBinary);
}
FOOTFALL_FMI3_EXPORT fmi3Status fmi3GetClock(fmi3Instance instance, const fmi3ValueReference[],
                                             size_t, fmi3Clock[]) {
  JOINT_PD_REFUSE(fmi3GetClock);
}
FOOTFALL_FMI3_EXPORT fmi3Status fmi3SetClock(fmi3Instance instance, const fmi3ValueReference[],
                                             size_t, const fmi3Clock[]) {
  JOINT_PD_REFUSE(fmi3SetClock);
}
FOOTFALL_FMI3_EXPORT fmi3Status fmi3GetNumberOfVariableDependencies(fmi3Instance instance,
                                                                    fmi3ValueReference, size_t*) {
  JOINT_PD_REFUSE(fmi3GetNumberOfVariableDependencies);
}
FOOTFALL_FMI3_EXPORT fmi3Status fmi3GetVariableDependencies(fmi3Instance instance,
                                                            fmi3ValueReference, size_t[],
                                                            fmi3ValueReference[], size_t[],
                                                            fmi3DependencyKind[], size_t) {
  JOINT_PD_REFUSE(fmi3GetVariableDependencies);
}
FOOTFALL_FMI3_EXPORT fmi3Status fmi3GetDirectionalDerivative(fmi3Instance instance,
                                                             const fmi3ValueReference[], size_t,
                                                             const fmi3ValueReference[], size_t,
                                                             const fmi3Float64[], size_t,
                                                             fmi3Float64[], size_t) {
  JOINT_PD_REFUSE(fmi3GetDirectionalDerivative);
}
FOOTFALL_FMI3_EXPORT fmi3Status fmi3GetAdjointDerivative(fmi3Instance instance,
                                                         const fmi3ValueReference[], size_t,
                                                         const fmi3ValueReference[], size_t,
                                                         const fmi3Float64[], size_t, fmi3Float64[],
                                                         size_t) {
  JOINT_PD_REFUSE(fmi3GetAdjointDerivative);
}
FOOTFALL_FMI3_EXPORT fmi3Status fmi3EnterConfigurationMode(fmi3Instance instance) {
  JOINT_PD_REFUSE(fmi3EnterConfigurationMode);
}
FOOTFALL_FMI3_EXPORT fmi3Status fmi3ExitConfigurationMode(fmi3Instance instance) {
  JOINT_PD_REFUSE(fmi3ExitConfigurationMode);
}
FOOTFALL_FMI3_EXPORT fmi3Status fmi3GetIntervalDecimal(fmi3Instance instance,
                                                       const fmi3ValueReference[], size_t,
                                                       fmi3Float64[], fmi3IntervalQualifier[]) {
  JOINT_PD_REFUSE(fmi3GetIntervalDecimal);
}
FOOTFALL_FMI3_EXPORT fmi3Status fmi3GetIntervalFraction(fmi3Instance instance,
                                                        const fmi3ValueReference[], size_t,
                                                        fmi3UInt64[], fmi3UInt64[],
                                                        fmi3IntervalQualifier[]) {
  JOINT_PD_REFUSE(fmi3GetIntervalFraction);
}
FOOTFALL_FMI3_EXPORT fmi3Status fmi3GetShiftDecimal(fmi3Instance instance,
                                                    const fmi3ValueReference[], size_t,
                                                    fmi3Float64[]) {
  JOINT_PD_REFUSE(fmi3GetShiftDecimal);
}
FOOTFALL_FMI3_EXPORT fmi3Status fmi3GetShiftFraction(fmi3Instance instance,
                                                     const fmi3ValueReference[], size_t,
                                                     fmi3UInt64[], fmi3UInt64[]) {
  JOINT_PD_REFUSE(fmi3GetShiftFraction);
}
FOOTFALL_FMI3_EXPORT fmi3Status fmi3SetIntervalDecimal(fmi3Instance instance,
                                                       const fmi3ValueReference[], size_t,
                                                       const fmi3Float64[]) {
  JOINT_PD_REFUSE(fmi3SetIntervalDecimal);
}
FOOTFALL_FMI3_EXPORT fmi3Status fmi3SetIntervalFraction(fmi3Instance instance,
                                                        const fmi3ValueReference[], size_t,
                                                        const fmi3UInt64[], const fmi3UInt64[]) {
  JOINT_PD_REFUSE(fmi3SetIntervalFraction);
}
FOOTFALL_FMI3_EXPORT fmi3Status fmi3SetShiftDecimal(fmi3Instance instance,
                                                    const fmi3ValueReference[], size_t,
                                                    const fmi3Float64[]) {
  JOINT_PD_REFUSE(fmi3SetShiftDecimal);
}
FOOTFALL_FMI3_EXPORT fmi3Status fmi3SetShiftFraction(fmi3Instance instance,
                                                     const fmi3ValueReference[], size_t,
                                                     const fmi3UInt64[], const fmi3UInt64[]) {
  JOINT_PD_REFUSE(fmi3SetShiftFraction);
}
FOOTFALL_FMI3_EXPORT fmi3Status fmi3EvaluateDiscreteStates(fmi3Instance instance) {
  JOINT_PD_REFUSE(fmi3EvaluateDiscreteStates);
}
FOOTFALL_FMI3_EXPORT fmi3Status fmi3UpdateDiscreteStates(fmi3Instance instance, fmi3Boolean*,
                                                         fmi3Boolean*, fmi3Boolean*, fmi3Boolean*,
                                                         fmi3Boolean*, fmi3Float64*) {
  JOINT_PD_REFUSE(fmi3UpdateDiscreteStates);
}
FOOTFALL_FMI3_EXPORT fmi3Status fmi3EnterContinuousTimeMode(fmi3Instance instance) {
  JOINT_PD_REFUSE(fmi3EnterContinuousTimeMode);
}
FOOTFALL_FMI3_EXPORT fmi3Status fmi3CompletedIntegratorStep(fmi3Instance instance, fmi3Boolean,
                                                            fmi3Boolean*, fmi3Boolean*) {
  JOINT_PD_REFUSE(fmi3CompletedIntegratorStep);
}
FOOTFALL_FMI3_EXPORT fmi3Status fmi3SetTime(fmi3Instance instance, fmi3Float64) {
  JOINT_PD_REFUSE(fmi3SetTime);
}
FOOTFALL_FMI3_EXPORT fmi3Status fmi3SetContinuousStates(fmi3Instance instance, const fmi3Float64[],
                                                        size_t) {
  JOINT_PD_REFUSE(fmi3SetContinuousStates);
}
FOOTFALL_FMI3_EXPORT fmi3Status fmi3GetContinuousStateDerivatives(fmi3Instance instance,
                                                                  fmi3Float64[], size_t) {
  JOINT_PD_REFUSE(fmi3GetContinuousStateDerivatives);
}
FOOTFALL_FMI3_EXPORT fmi3Status fmi3GetEventIndicators(fmi3Instance instance, fmi3Float64[],
                                                       size_t) {
  JOINT_PD_REFUSE(fmi3GetEventIndicators);
}
FOOTFALL_FMI3_EXPORT fmi3Status fmi3GetContinuousStates(fmi3Instance instance, fmi3Float64[],
                                                        size_t) {
  JOINT_PD_REFUSE(fmi3GetContinuousStates);
}
FOOTFALL_FMI3_EXPORT fmi3Status fmi3GetNominalsOfContinuousStates(fmi3Instance instance,
                                                                  fmi3Float64[], size_t) {
  JOINT_PD_REFUSE(fmi3GetNominalsOfContinuousStates);
}
FOOTFALL_FMI3_EXPORT fmi3Status fmi3GetNumberOfEventIndicators(fmi3Instance instance, size_t*) {
  JOINT_PD_REFUSE(fmi3GetNumberOfEventIndicators);
}
FOOTFALL_FMI3_EXPORT fmi3Status fmi3GetNumberOfContinuousStates(fmi3Instance instance, size_t*) {
  JOINT_PD_REFUSE(fmi3GetNumberOfContinuousStates);
}
FOOTFALL_FMI3_EXPORT fmi3Status fmi3GetOutputDerivatives(fmi3Instance instance,
                                                         const fmi3ValueReference[], size_t,
                                                         const fmi3Int32[], fmi3Float64[], size_t) {
  JOINT_PD_REFUSE(fmi3GetOutputDerivatives);
}
FOOTFALL_FMI3_EXPORT fmi3Status fmi3ActivateModelPartition(fmi3Instance instance,
                                                           fmi3ValueReference, fmi3Float64) {
  JOINT_PD_REFUSE(fmi3ActivateModelPartition);
}
#undef JOINT_PD_REFUSE

}  // extern "C"
