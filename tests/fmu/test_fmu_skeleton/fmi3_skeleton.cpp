// The FMI 3.0 API of the test FMUs' skeleton (fmi3_skeleton.hpp): the functions every test FMU
// exports, forwarding the typed get/set, doStep and reset to the FMU's Model.
#include "fmi3_skeleton.hpp"
#include "saved_state.hpp"

#include <cstring>
#include <new>

namespace footfall::test_fmu::fmi3 {

fmi3Status Model::get_float64(Instance& in, const fmi3ValueReference[], size_t nvr, fmi3Float64[],
                              size_t) {
  return nvr == 0 ? fmi3OK : fail(&in, "GetFloat64: no Float64 variable");
}
fmi3Status Model::set_float64(Instance& in, const fmi3ValueReference[], size_t nvr,
                              const fmi3Float64[], size_t) {
  return nvr == 0 ? fmi3OK : fail(&in, "SetFloat64: no Float64 variable");
}
fmi3Status Model::get_int32(Instance& in, const fmi3ValueReference[], size_t nvr, fmi3Int32[],
                            size_t) {
  return nvr == 0 ? fmi3OK : fail(&in, "GetInt32: no Int32 variable");
}
fmi3Status Model::set_int32(Instance& in, const fmi3ValueReference[], size_t nvr, const fmi3Int32[],
                            size_t) {
  return nvr == 0 ? fmi3OK : fail(&in, "SetInt32: no Int32 variable");
}
fmi3Status Model::get_boolean(Instance& in, const fmi3ValueReference[], size_t nvr, fmi3Boolean[],
                              size_t) {
  return nvr == 0 ? fmi3OK : fail(&in, "GetBoolean: no Boolean variable");
}
fmi3Status Model::set_boolean(Instance& in, const fmi3ValueReference[], size_t nvr,
                              const fmi3Boolean[], size_t) {
  return nvr == 0 ? fmi3OK : fail(&in, "SetBoolean: no Boolean variable");
}

}  // namespace footfall::test_fmu::fmi3

namespace {

using footfall::test_fmu::fmi3::fail;
using footfall::test_fmu::fmi3::Instance;
using footfall::test_fmu::fmi3::Mode;
using footfall::test_fmu::SavedState;
using footfall::test_fmu::deserialize;
using footfall::test_fmu::serialize;
using footfall::test_fmu::serialized_size;

Instance* cast(fmi3Instance instance) { return static_cast<Instance*>(instance); }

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
  const char* token = footfall::test_fmu::fmi3::instantiation_token();
  if (instantiationToken == nullptr || std::strcmp(instantiationToken, token) != 0) return nullptr;
  auto* in = new (std::nothrow) Instance;
  if (in == nullptr) return nullptr;
  in->model = footfall::test_fmu::fmi3::make_model();
  if (in->model == nullptr) {
    delete in;
    return nullptr;
  }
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
  in->model->step();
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
  in->model->reset();
  return fmi3OK;
}

FOOTFALL_FMI3_EXPORT fmi3Status fmi3GetFloat64(fmi3Instance instance,
                                               const fmi3ValueReference vrs[], size_t nvr,
                                               fmi3Float64 values[], size_t n) {
  Instance* in = cast(instance);
  return in->model->get_float64(*in, vrs, nvr, values, n);
}

FOOTFALL_FMI3_EXPORT fmi3Status fmi3SetFloat64(fmi3Instance instance,
                                               const fmi3ValueReference vrs[], size_t nvr,
                                               const fmi3Float64 values[], size_t n) {
  Instance* in = cast(instance);
  return in->model->set_float64(*in, vrs, nvr, values, n);
}

FOOTFALL_FMI3_EXPORT fmi3Status fmi3GetInt32(fmi3Instance instance, const fmi3ValueReference vrs[],
                                             size_t nvr, fmi3Int32 values[], size_t n) {
  Instance* in = cast(instance);
  return in->model->get_int32(*in, vrs, nvr, values, n);
}

FOOTFALL_FMI3_EXPORT fmi3Status fmi3SetInt32(fmi3Instance instance, const fmi3ValueReference vrs[],
                                             size_t nvr, const fmi3Int32 values[], size_t n) {
  Instance* in = cast(instance);
  return in->model->set_int32(*in, vrs, nvr, values, n);
}

FOOTFALL_FMI3_EXPORT fmi3Status fmi3GetBoolean(fmi3Instance instance,
                                               const fmi3ValueReference vrs[], size_t nvr,
                                               fmi3Boolean values[], size_t n) {
  Instance* in = cast(instance);
  return in->model->get_boolean(*in, vrs, nvr, values, n);
}

FOOTFALL_FMI3_EXPORT fmi3Status fmi3SetBoolean(fmi3Instance instance,
                                               const fmi3ValueReference vrs[], size_t nvr,
                                               const fmi3Boolean values[], size_t n) {
  Instance* in = cast(instance);
  return in->model->set_boolean(*in, vrs, nvr, values, n);
}

FOOTFALL_FMI3_EXPORT fmi3Status fmi3GetString(fmi3Instance instance, const fmi3ValueReference[],
                                              size_t nvr, fmi3String[], size_t) {
  return nvr == 0 ? fmi3OK : fail(cast(instance), "GetString: no String variable");
}

FOOTFALL_FMI3_EXPORT fmi3Status fmi3SetString(fmi3Instance instance, const fmi3ValueReference[],
                                              size_t nvr, const fmi3String[], size_t) {
  return nvr == 0 ? fmi3OK : fail(cast(instance), "SetString: no String variable");
}

// Left out with FOOTFALL_TEST_FMU_WITHOUT_STATE_FUNCTIONS (passthrough_contact_fmi3_nostate,
// passthrough/CMakeLists.txt): an FMU whose exporter omitted the FMU-state functions.
#ifndef FOOTFALL_TEST_FMU_WITHOUT_STATE_FUNCTIONS
FOOTFALL_FMI3_EXPORT fmi3Status fmi3GetFMUState(fmi3Instance instance, fmi3FMUState* state) {
  Instance* in = cast(instance);
  SavedState s;
  s.mode = static_cast<std::int32_t>(in->mode);
  s.time = in->time;
  if (state == nullptr || !in->model->save(s.model)) return fail(in, "GetFMUState: not supported");
  if (*state != nullptr) {  // the standard: overwrite the state given
    *static_cast<SavedState*>(*state) = std::move(s);
    return fmi3OK;
  }
  *state = new (std::nothrow) SavedState(std::move(s));
  return *state != nullptr ? fmi3OK : fail(in, "GetFMUState: out of memory");
}
FOOTFALL_FMI3_EXPORT fmi3Status fmi3SetFMUState(fmi3Instance instance, fmi3FMUState state) {
  Instance* in = cast(instance);
  if (state == nullptr) return fail(in, "SetFMUState: no state");
  const auto& s = *static_cast<const SavedState*>(state);
  if (!in->model->load(s.model))
    return fail(in, "SetFMUState: not supported, or not a state of this model");
  in->mode = static_cast<Mode>(s.mode);
  in->time = s.time;
  return fmi3OK;
}
FOOTFALL_FMI3_EXPORT fmi3Status fmi3FreeFMUState(fmi3Instance, fmi3FMUState* state) {
  if (state == nullptr || *state == nullptr) return fmi3OK;
  delete static_cast<SavedState*>(*state);
  *state = nullptr;
  return fmi3OK;
}
FOOTFALL_FMI3_EXPORT fmi3Status fmi3SerializedFMUStateSize(fmi3Instance instance,
                                                           fmi3FMUState state, size_t* size) {
  if (state == nullptr || size == nullptr)
    return fail(cast(instance), "SerializedFMUStateSize: no state");
  *size = serialized_size(*static_cast<const SavedState*>(state));
  return fmi3OK;
}
FOOTFALL_FMI3_EXPORT fmi3Status fmi3SerializeFMUState(fmi3Instance instance, fmi3FMUState state,
                                                      fmi3Byte bytes[], size_t size) {
  if (state == nullptr || bytes == nullptr) return fail(cast(instance), "SerializeFMUState: no state");
  const auto& s = *static_cast<const SavedState*>(state);
  if (size != serialized_size(s))
    return fail(cast(instance), "SerializeFMUState: size is not SerializedFMUStateSize's");
  serialize(s, bytes);
  return fmi3OK;
}
FOOTFALL_FMI3_EXPORT fmi3Status fmi3DeserializeFMUState(fmi3Instance instance,
                                                        const fmi3Byte bytes[], size_t size,
                                                        fmi3FMUState* state) {
  SavedState s;
  if (state == nullptr || !deserialize(bytes, size, 4, s))
    return fail(cast(instance), "DeserializeFMUState: not a serialized state of this FMU");
  *state = new (std::nothrow) SavedState(std::move(s));
  return *state != nullptr ? fmi3OK : fail(cast(instance), "DeserializeFMUState: out of memory");
}
#endif

// ---- the rest of the standard's functions: refused ----
#define TEST_FMU_REFUSE(name) return fail(cast(instance), #name ": not supported by this FMU")
// NOLINTBEGIN(bugprone-macro-parentheses): T is a type in a parameter list, T[] cannot be
// parenthesized.
#define TEST_FMU_GETSET(T, N)                                                                   \
  FOOTFALL_FMI3_EXPORT fmi3Status fmi3Get##N(fmi3Instance instance, const fmi3ValueReference[], \
                                             size_t nvr, T[], size_t) {                         \
    if (nvr == 0) return fmi3OK;                                                                \
    TEST_FMU_REFUSE(fmi3Get##N);                                                                \
  }                                                                                             \
  FOOTFALL_FMI3_EXPORT fmi3Status fmi3Set##N(fmi3Instance instance, const fmi3ValueReference[], \
                                             size_t nvr, const T[], size_t) {                   \
    if (nvr == 0) return fmi3OK;                                                                \
    TEST_FMU_REFUSE(fmi3Set##N);                                                                \
  }
// NOLINTEND(bugprone-macro-parentheses)
TEST_FMU_GETSET(fmi3Float32, Float32)
TEST_FMU_GETSET(fmi3Int8, Int8)
TEST_FMU_GETSET(fmi3UInt8, UInt8)
TEST_FMU_GETSET(fmi3Int16, Int16)
TEST_FMU_GETSET(fmi3UInt16, UInt16)
TEST_FMU_GETSET(fmi3UInt32, UInt32)
TEST_FMU_GETSET(fmi3Int64, Int64)
TEST_FMU_GETSET(fmi3UInt64, UInt64)
#undef TEST_FMU_GETSET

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
  TEST_FMU_REFUSE(fmi3EnterEventMode);
}
FOOTFALL_FMI3_EXPORT fmi3Status fmi3EnterStepMode(fmi3Instance instance) {
  TEST_FMU_REFUSE(fmi3EnterStepMode);
}
FOOTFALL_FMI3_EXPORT fmi3Status fmi3GetBinary(fmi3Instance instance, const fmi3ValueReference[],
                                              size_t, size_t[], fmi3Binary[], size_t) {
  TEST_FMU_REFUSE(fmi3GetBinary);
}
FOOTFALL_FMI3_EXPORT fmi3Status fmi3SetBinary(fmi3Instance instance, const fmi3ValueReference[],
                                              size_t, const size_t[], const fmi3Binary[], size_t) {
  TEST_FMU_REFUSE(fmi3SetBinary);
}
FOOTFALL_FMI3_EXPORT fmi3Status fmi3GetClock(fmi3Instance instance, const fmi3ValueReference[],
                                             size_t, fmi3Clock[]) {
  TEST_FMU_REFUSE(fmi3GetClock);
}
FOOTFALL_FMI3_EXPORT fmi3Status fmi3SetClock(fmi3Instance instance, const fmi3ValueReference[],
                                             size_t, const fmi3Clock[]) {
  TEST_FMU_REFUSE(fmi3SetClock);
}
FOOTFALL_FMI3_EXPORT fmi3Status fmi3GetNumberOfVariableDependencies(fmi3Instance instance,
                                                                    fmi3ValueReference, size_t*) {
  TEST_FMU_REFUSE(fmi3GetNumberOfVariableDependencies);
}
FOOTFALL_FMI3_EXPORT fmi3Status fmi3GetVariableDependencies(fmi3Instance instance,
                                                            fmi3ValueReference, size_t[],
                                                            fmi3ValueReference[], size_t[],
                                                            fmi3DependencyKind[], size_t) {
  TEST_FMU_REFUSE(fmi3GetVariableDependencies);
}
FOOTFALL_FMI3_EXPORT fmi3Status fmi3GetDirectionalDerivative(fmi3Instance instance,
                                                             const fmi3ValueReference[], size_t,
                                                             const fmi3ValueReference[], size_t,
                                                             const fmi3Float64[], size_t,
                                                             fmi3Float64[], size_t) {
  TEST_FMU_REFUSE(fmi3GetDirectionalDerivative);
}
FOOTFALL_FMI3_EXPORT fmi3Status fmi3GetAdjointDerivative(fmi3Instance instance,
                                                         const fmi3ValueReference[], size_t,
                                                         const fmi3ValueReference[], size_t,
                                                         const fmi3Float64[], size_t, fmi3Float64[],
                                                         size_t) {
  TEST_FMU_REFUSE(fmi3GetAdjointDerivative);
}
FOOTFALL_FMI3_EXPORT fmi3Status fmi3EnterConfigurationMode(fmi3Instance instance) {
  TEST_FMU_REFUSE(fmi3EnterConfigurationMode);
}
FOOTFALL_FMI3_EXPORT fmi3Status fmi3ExitConfigurationMode(fmi3Instance instance) {
  TEST_FMU_REFUSE(fmi3ExitConfigurationMode);
}
FOOTFALL_FMI3_EXPORT fmi3Status fmi3GetIntervalDecimal(fmi3Instance instance,
                                                       const fmi3ValueReference[], size_t,
                                                       fmi3Float64[], fmi3IntervalQualifier[]) {
  TEST_FMU_REFUSE(fmi3GetIntervalDecimal);
}
FOOTFALL_FMI3_EXPORT fmi3Status fmi3GetIntervalFraction(fmi3Instance instance,
                                                        const fmi3ValueReference[], size_t,
                                                        fmi3UInt64[], fmi3UInt64[],
                                                        fmi3IntervalQualifier[]) {
  TEST_FMU_REFUSE(fmi3GetIntervalFraction);
}
FOOTFALL_FMI3_EXPORT fmi3Status fmi3GetShiftDecimal(fmi3Instance instance,
                                                    const fmi3ValueReference[], size_t,
                                                    fmi3Float64[]) {
  TEST_FMU_REFUSE(fmi3GetShiftDecimal);
}
FOOTFALL_FMI3_EXPORT fmi3Status fmi3GetShiftFraction(fmi3Instance instance,
                                                     const fmi3ValueReference[], size_t,
                                                     fmi3UInt64[], fmi3UInt64[]) {
  TEST_FMU_REFUSE(fmi3GetShiftFraction);
}
FOOTFALL_FMI3_EXPORT fmi3Status fmi3SetIntervalDecimal(fmi3Instance instance,
                                                       const fmi3ValueReference[], size_t,
                                                       const fmi3Float64[]) {
  TEST_FMU_REFUSE(fmi3SetIntervalDecimal);
}
FOOTFALL_FMI3_EXPORT fmi3Status fmi3SetIntervalFraction(fmi3Instance instance,
                                                        const fmi3ValueReference[], size_t,
                                                        const fmi3UInt64[], const fmi3UInt64[]) {
  TEST_FMU_REFUSE(fmi3SetIntervalFraction);
}
FOOTFALL_FMI3_EXPORT fmi3Status fmi3SetShiftDecimal(fmi3Instance instance,
                                                    const fmi3ValueReference[], size_t,
                                                    const fmi3Float64[]) {
  TEST_FMU_REFUSE(fmi3SetShiftDecimal);
}
FOOTFALL_FMI3_EXPORT fmi3Status fmi3SetShiftFraction(fmi3Instance instance,
                                                     const fmi3ValueReference[], size_t,
                                                     const fmi3UInt64[], const fmi3UInt64[]) {
  TEST_FMU_REFUSE(fmi3SetShiftFraction);
}
FOOTFALL_FMI3_EXPORT fmi3Status fmi3EvaluateDiscreteStates(fmi3Instance instance) {
  TEST_FMU_REFUSE(fmi3EvaluateDiscreteStates);
}
FOOTFALL_FMI3_EXPORT fmi3Status fmi3UpdateDiscreteStates(fmi3Instance instance, fmi3Boolean*,
                                                         fmi3Boolean*, fmi3Boolean*, fmi3Boolean*,
                                                         fmi3Boolean*, fmi3Float64*) {
  TEST_FMU_REFUSE(fmi3UpdateDiscreteStates);
}
FOOTFALL_FMI3_EXPORT fmi3Status fmi3EnterContinuousTimeMode(fmi3Instance instance) {
  TEST_FMU_REFUSE(fmi3EnterContinuousTimeMode);
}
FOOTFALL_FMI3_EXPORT fmi3Status fmi3CompletedIntegratorStep(fmi3Instance instance, fmi3Boolean,
                                                            fmi3Boolean*, fmi3Boolean*) {
  TEST_FMU_REFUSE(fmi3CompletedIntegratorStep);
}
FOOTFALL_FMI3_EXPORT fmi3Status fmi3SetTime(fmi3Instance instance, fmi3Float64) {
  TEST_FMU_REFUSE(fmi3SetTime);
}
FOOTFALL_FMI3_EXPORT fmi3Status fmi3SetContinuousStates(fmi3Instance instance, const fmi3Float64[],
                                                        size_t) {
  TEST_FMU_REFUSE(fmi3SetContinuousStates);
}
FOOTFALL_FMI3_EXPORT fmi3Status fmi3GetContinuousStateDerivatives(fmi3Instance instance,
                                                                  fmi3Float64[], size_t) {
  TEST_FMU_REFUSE(fmi3GetContinuousStateDerivatives);
}
FOOTFALL_FMI3_EXPORT fmi3Status fmi3GetEventIndicators(fmi3Instance instance, fmi3Float64[],
                                                       size_t) {
  TEST_FMU_REFUSE(fmi3GetEventIndicators);
}
FOOTFALL_FMI3_EXPORT fmi3Status fmi3GetContinuousStates(fmi3Instance instance, fmi3Float64[],
                                                        size_t) {
  TEST_FMU_REFUSE(fmi3GetContinuousStates);
}
FOOTFALL_FMI3_EXPORT fmi3Status fmi3GetNominalsOfContinuousStates(fmi3Instance instance,
                                                                  fmi3Float64[], size_t) {
  TEST_FMU_REFUSE(fmi3GetNominalsOfContinuousStates);
}
FOOTFALL_FMI3_EXPORT fmi3Status fmi3GetNumberOfEventIndicators(fmi3Instance instance, size_t*) {
  TEST_FMU_REFUSE(fmi3GetNumberOfEventIndicators);
}
FOOTFALL_FMI3_EXPORT fmi3Status fmi3GetNumberOfContinuousStates(fmi3Instance instance, size_t*) {
  TEST_FMU_REFUSE(fmi3GetNumberOfContinuousStates);
}
FOOTFALL_FMI3_EXPORT fmi3Status fmi3GetOutputDerivatives(fmi3Instance instance,
                                                         const fmi3ValueReference[], size_t,
                                                         const fmi3Int32[], fmi3Float64[], size_t) {
  TEST_FMU_REFUSE(fmi3GetOutputDerivatives);
}
FOOTFALL_FMI3_EXPORT fmi3Status fmi3ActivateModelPartition(fmi3Instance instance,
                                                           fmi3ValueReference, fmi3Float64) {
  TEST_FMU_REFUSE(fmi3ActivateModelPartition);
}
#undef TEST_FMU_REFUSE

}  // extern "C"
