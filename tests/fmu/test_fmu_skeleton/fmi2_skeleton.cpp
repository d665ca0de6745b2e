// The FMI 2.0 API of the test FMUs' skeleton (fmi2_skeleton.hpp): the functions every test FMU
// exports, forwarding the typed get/set, doStep and reset to the FMU's Model.
#include "fmi2_skeleton.hpp"
#include "saved_state.hpp"

#include <cstring>
#include <new>

namespace footfall::test_fmu::fmi2 {

fmi2Status Model::get_real(Instance& in, const fmi2ValueReference[], size_t nvr, fmi2Real[]) {
  return nvr == 0 ? fmi2OK : fail(&in, "GetReal: no Real variable");
}
fmi2Status Model::set_real(Instance& in, const fmi2ValueReference[], size_t nvr, const fmi2Real[]) {
  return nvr == 0 ? fmi2OK : fail(&in, "SetReal: no Real variable");
}
fmi2Status Model::get_integer(Instance& in, const fmi2ValueReference[], size_t nvr, fmi2Integer[]) {
  return nvr == 0 ? fmi2OK : fail(&in, "GetInteger: no Integer variable");
}
fmi2Status Model::set_integer(Instance& in, const fmi2ValueReference[], size_t nvr,
                              const fmi2Integer[]) {
  return nvr == 0 ? fmi2OK : fail(&in, "SetInteger: no Integer variable");
}
fmi2Status Model::get_boolean(Instance& in, const fmi2ValueReference[], size_t nvr, fmi2Boolean[]) {
  return nvr == 0 ? fmi2OK : fail(&in, "GetBoolean: no Boolean variable");
}
fmi2Status Model::set_boolean(Instance& in, const fmi2ValueReference[], size_t nvr,
                              const fmi2Boolean[]) {
  return nvr == 0 ? fmi2OK : fail(&in, "SetBoolean: no Boolean variable");
}

}  // namespace footfall::test_fmu::fmi2

namespace {

using footfall::test_fmu::fmi2::fail;
using footfall::test_fmu::fmi2::Instance;
using footfall::test_fmu::fmi2::Mode;
using footfall::test_fmu::SavedState;
using footfall::test_fmu::deserialize;
using footfall::test_fmu::serialize;
using footfall::test_fmu::serialized_size;

Instance* cast(fmi2Component c) { return static_cast<Instance*>(c); }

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
  const char* guid = footfall::test_fmu::fmi2::guid();
  if (fmuType != fmi2CoSimulation || fmuGUID == nullptr || std::strcmp(fmuGUID, guid) != 0)
    return nullptr;
  auto* in = new (std::nothrow) Instance;
  if (in == nullptr) return nullptr;
  in->model = footfall::test_fmu::fmi2::make_model();
  if (in->model == nullptr) {
    delete in;
    return nullptr;
  }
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
  in->model->reset();
  return fmi2OK;
}

fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                       fmi2Real value[]) {
  Instance* in = cast(c);
  return in->model->get_real(*in, vr, nvr, value);
}

fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                       const fmi2Real value[]) {
  Instance* in = cast(c);
  return in->model->set_real(*in, vr, nvr, value);
}

fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                          fmi2Integer value[]) {
  Instance* in = cast(c);
  return in->model->get_integer(*in, vr, nvr, value);
}

fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                          const fmi2Integer value[]) {
  Instance* in = cast(c);
  return in->model->set_integer(*in, vr, nvr, value);
}

fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                          fmi2Boolean value[]) {
  Instance* in = cast(c);
  return in->model->get_boolean(*in, vr, nvr, value);
}

fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                          const fmi2Boolean value[]) {
  Instance* in = cast(c);
  return in->model->set_boolean(*in, vr, nvr, value);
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
  in->model->step();
  in->time = currentCommunicationPoint + communicationStepSize;
  return fmi2OK;
}

// The FMU state (saved_state.hpp) when the model saves, else "not supported" (the capability
// flags false in modelDescription_fmi2.xml).
fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate* state) {
  Instance* in = cast(c);
  SavedState s;
  s.mode = static_cast<std::int32_t>(in->mode);
  s.time = in->time;
  if (state == nullptr || !in->model->save(s.model)) return fail(in, "GetFMUstate: not supported");
  if (*state != nullptr) {  // the standard: overwrite the state given
    *static_cast<SavedState*>(*state) = std::move(s);
    return fmi2OK;
  }
  *state = new (std::nothrow) SavedState(std::move(s));
  return *state != nullptr ? fmi2OK : fail(in, "GetFMUstate: out of memory");
}
fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate state) {
  Instance* in = cast(c);
  if (state == nullptr) return fail(in, "SetFMUstate: no state");
  const auto& s = *static_cast<const SavedState*>(state);
  if (!in->model->load(s.model))
    return fail(in, "SetFMUstate: not supported, or not a state of this model");
  in->mode = static_cast<Mode>(s.mode);
  in->time = s.time;
  return fmi2OK;
}
fmi2Status fmi2FreeFMUstate(fmi2Component, fmi2FMUstate* state) {
  if (state == nullptr || *state == nullptr) return fmi2OK;
  delete static_cast<SavedState*>(*state);
  *state = nullptr;
  return fmi2OK;
}
fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate state, size_t* size) {
  if (state == nullptr || size == nullptr) return fail(cast(c), "SerializedFMUstateSize: no state");
  *size = serialized_size(*static_cast<const SavedState*>(state));
  return fmi2OK;
}
fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate state, fmi2Byte bytes[],
                                 size_t size) {
  if (state == nullptr || bytes == nullptr) return fail(cast(c), "SerializeFMUstate: no state");
  const auto& s = *static_cast<const SavedState*>(state);
  if (size != serialized_size(s))
    return fail(cast(c), "SerializeFMUstate: size is not SerializedFMUstateSize's");
  serialize(s, reinterpret_cast<unsigned char*>(bytes));
  return fmi2OK;
}
fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte bytes[], size_t size,
                                   fmi2FMUstate* state) {
  SavedState s;
  if (state == nullptr ||
      !deserialize(reinterpret_cast<const unsigned char*>(bytes), size, 4, s))
    return fail(cast(c), "DeSerializeFMUstate: not a serialized state of this FMU");
  *state = new (std::nothrow) SavedState(std::move(s));
  return *state != nullptr ? fmi2OK : fail(cast(c), "DeSerializeFMUstate: out of memory");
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
