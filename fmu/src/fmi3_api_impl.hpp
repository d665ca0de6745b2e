// FMI 3.0 entry points, written once for any model: C adapters around
// footfall::fmu::Slave<ExportedModel> (slave.hpp), included by one .cpp per model after it
// declares `namespace footfall::fmu { using ExportedModel = ...; }` (estimator_fmi3.cpp).
// Co-simulation only; every other interface type's function exists (the standard's full list
// is exported) and refuses with fmi3Error and a log message. No exception crosses the C
// boundary.
#pragma once

#include <cstring>
#include <string>

#include "footfall/fmu/footfall_fmi3.h"
#include "handles.hpp"
#include "slave.hpp"

using Instance = footfall::fmu::Slave<footfall::fmu::ExportedModel>;
using footfall::fmu::Status;
using footfall::fmu::VarType;

namespace {

struct Fmi3Context {
  fmi3LogMessageCallback logger = nullptr;
  fmi3InstanceEnvironment env = nullptr;
};

void sink(void* context, Status status, const char* category, const char* message) {
  auto* c = static_cast<Fmi3Context*>(context);
  if (c == nullptr || c->logger == nullptr) return;
  c->logger(c->env, static_cast<fmi3Status>(status), category, message);
}

struct Component {
  Fmi3Context context;
  Instance instance;
  Component(std::string name, std::string resources, fmi3LogMessageCallback logger,
            fmi3InstanceEnvironment env, bool log_on)
      : context{logger, env},
        instance(3, std::move(name), std::move(resources), &sink, &context, log_on) {}
};

Instance* get(fmi3Instance c) {
  if (!footfall::fmu::handle_registry().live(c)) return nullptr;
  return &static_cast<Component*>(c)->instance;
}

void report_bad_handle(fmi3Instance c, const char* fn) {
  if (c == nullptr) return;
  footfall::fmu::handle_registry().report_dead(
      c, std::string(fn) + ": the instance was already freed (fmi3FreeInstance)");
}

template <class F>
fmi3Status guarded(fmi3Instance c, const char* fn, F&& f) {
  Instance* inst = get(c);
  if (inst == nullptr) {
    report_bad_handle(c, fn);
    return fmi3Error;
  }
  try {
    const Status status = f(*inst);
    inst->log_call(fn, status);
    return static_cast<fmi3Status>(status);
  } catch (const std::exception& e) {
    inst->error(fn, std::string("internal error: ") + e.what());
  } catch (...) {
    inst->error(fn, "internal error (unknown exception)");
  }
  inst->enter_error_state();
  inst->log_call(fn, Status::kError);
  return fmi3Error;
}

// For the types this FMU declares no variable of: zero references is fine, any reference is
// unknown.
fmi3Status no_such_type(fmi3Instance c, const char* fn, const fmi3ValueReference vrs[], size_t nvr,
                        const char* type) {
  return guarded(c, fn, [&](Instance& i) {
    if (!i.allowed(fn, footfall::fmu::kModeAny & ~footfall::fmu::kModeFatal)) return Status::kError;
    if (nvr == 0) return Status::kOk;
    return i.error(fn, "unknown value reference " + std::to_string(vrs != nullptr ? vrs[0] : 0u) +
                           ": this FMU has no variables of type " + type);
  });
}

fmi3Status unsupported(fmi3Instance c, const char* fn, const char* why) {
  return guarded(c, fn, [&](Instance& i) { return i.error(fn, why); });
}

constexpr const char* kNoME = "not supported: this FMU implements co-simulation only";
constexpr const char* kNoClocks = "not supported: this FMU has no clocks";
constexpr const char* kNoEvents =
    "not supported: this FMU has no event mode (hasEventMode=\"false\")";

fmi3Instance refuse_instantiate(fmi3String name, fmi3InstanceEnvironment env,
                                fmi3LogMessageCallback logger, const char* fn) {
  (void)name;
  if (logger != nullptr) {
    logger(env, fmi3Error, "logStatusError",
           (std::string(fn) + ": this FMU supports co-simulation only").c_str());
  }
  return nullptr;
}

}  // namespace

extern "C" {

const char* fmi3GetVersion(void) { return FOOTFALL_FMI3_VERSION; }

fmi3Status fmi3SetDebugLogging(fmi3Instance c, fmi3Boolean loggingOn, size_t nCategories,
                               const fmi3String categories[]) {
  return guarded(c, "fmi3SetDebugLogging", [&](Instance& i) {
    if (!i.allowed("fmi3SetDebugLogging", footfall::fmu::kModeAny & ~footfall::fmu::kModeFatal))
      return Status::kError;
    return i.set_debug_logging(loggingOn, nCategories, categories);
  });
}

fmi3Instance fmi3InstantiateModelExchange(fmi3String instanceName, fmi3String, fmi3String,
                                          fmi3Boolean, fmi3Boolean,
                                          fmi3InstanceEnvironment instanceEnvironment,
                                          fmi3LogMessageCallback logMessage) {
  return refuse_instantiate(instanceName, instanceEnvironment, logMessage,
                            "fmi3InstantiateModelExchange");
}

fmi3Instance fmi3InstantiateScheduledExecution(fmi3String instanceName, fmi3String, fmi3String,
                                               fmi3Boolean, fmi3Boolean,
                                               fmi3InstanceEnvironment instanceEnvironment,
                                               fmi3LogMessageCallback logMessage,
                                               fmi3ClockUpdateCallback, fmi3LockPreemptionCallback,
                                               fmi3UnlockPreemptionCallback) {
  return refuse_instantiate(instanceName, instanceEnvironment, logMessage,
                            "fmi3InstantiateScheduledExecution");
}

fmi3Instance fmi3InstantiateCoSimulation(
    fmi3String instanceName, fmi3String instantiationToken, fmi3String resourcePath,
    fmi3Boolean /*visible*/, fmi3Boolean loggingOn, fmi3Boolean eventModeUsed,
    fmi3Boolean earlyReturnAllowed, const fmi3ValueReference /*requiredIntermediateVariables*/[],
    size_t nRequiredIntermediateVariables, fmi3InstanceEnvironment instanceEnvironment,
    fmi3LogMessageCallback logMessage, fmi3IntermediateUpdateCallback /*intermediateUpdate*/) {
  try {
    const auto refuse = [&](const std::string& why) -> fmi3Instance {
      if (logMessage != nullptr)
        logMessage(instanceEnvironment, fmi3Error, "logStatusError", why.c_str());
      return nullptr;
    };
    if (instanceName == nullptr || instanceName[0] == '\0')
      return refuse("fmi3InstantiateCoSimulation: instanceName is NULL or empty");
    const std::string token = Instance::instantiation_token();
    if (instantiationToken == nullptr || token != instantiationToken)
      return refuse("fmi3InstantiateCoSimulation: instantiationToken '" +
                    std::string(instantiationToken ? instantiationToken : "(null)") +
                    "' does not match this binary's '" + token + "'");
    if (eventModeUsed)
      return refuse(
          "fmi3InstantiateCoSimulation: eventModeUsed = true but the FMU has no "
          "event mode (hasEventMode=\"false\")");
    if (nRequiredIntermediateVariables != 0)
      return refuse("fmi3InstantiateCoSimulation: intermediate variables are not supported");
    (void)earlyReturnAllowed;  // the FMU never returns early
    auto* comp = new Component(instanceName, resourcePath != nullptr ? resourcePath : "",
                               logMessage, instanceEnvironment, loggingOn);
    footfall::fmu::handle_registry().add(comp);
    return comp;
  } catch (...) {
    return nullptr;
  }
}

void fmi3FreeInstance(fmi3Instance c) {
  try {
    Instance* inst = get(c);
    if (inst == nullptr) {
      report_bad_handle(c, "fmi3FreeInstance");
      return;
    }
    inst->log_call("fmi3FreeInstance", Status::kOk);
    auto* comp = static_cast<Component*>(c);
    footfall::fmu::handle_registry().retire(
        c, [logger = comp->context.logger, env = comp->context.env](const std::string& msg) {
          if (logger != nullptr) logger(env, fmi3Error, "logStatusError", msg.c_str());
        });
    delete comp;
  } catch (...) {
  }
}

fmi3Status fmi3EnterInitializationMode(fmi3Instance c, fmi3Boolean /*toleranceDefined*/,
                                       fmi3Float64 /*tolerance*/, fmi3Float64 startTime,
                                       fmi3Boolean stopTimeDefined, fmi3Float64 stopTime) {
  return guarded(c, "fmi3EnterInitializationMode", [&](Instance& i) {
    const Status st =
        i.setup_experiment("fmi3EnterInitializationMode", startTime, stopTimeDefined, stopTime);
    if (st != Status::kOk) return st;
    return i.enter_initialization("fmi3EnterInitializationMode");
  });
}

fmi3Status fmi3ExitInitializationMode(fmi3Instance c) {
  return guarded(c, "fmi3ExitInitializationMode",
                 [&](Instance& i) { return i.exit_initialization("fmi3ExitInitializationMode"); });
}

fmi3Status fmi3EnterEventMode(fmi3Instance c) {
  return unsupported(c, "fmi3EnterEventMode", kNoEvents);
}

fmi3Status fmi3Terminate(fmi3Instance c) {
  return guarded(c, "fmi3Terminate", [&](Instance& i) { return i.terminate("fmi3Terminate"); });
}

fmi3Status fmi3Reset(fmi3Instance c) {
  return guarded(c, "fmi3Reset", [&](Instance& i) { return i.reset("fmi3Reset"); });
}

// ---- declared types: Float64, Int32, Boolean, String ----
fmi3Status fmi3GetFloat64(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr,
                          fmi3Float64 values[], size_t nValues) {
  return guarded(c, "fmi3GetFloat64", [&](Instance& i) {
    return i.get<double>("fmi3GetFloat64", VarType::kFloat64, vr, nvr, values, nValues);
  });
}
fmi3Status fmi3SetFloat64(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr,
                          const fmi3Float64 values[], size_t nValues) {
  return guarded(c, "fmi3SetFloat64", [&](Instance& i) {
    return i.set<double>("fmi3SetFloat64", VarType::kFloat64, vr, nvr, values, nValues);
  });
}
fmi3Status fmi3GetInt32(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr,
                        fmi3Int32 values[], size_t nValues) {
  return guarded(c, "fmi3GetInt32", [&](Instance& i) {
    return i.get<int>("fmi3GetInt32", VarType::kInt32, vr, nvr, values, nValues);
  });
}
fmi3Status fmi3SetInt32(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr,
                        const fmi3Int32 values[], size_t nValues) {
  return guarded(c, "fmi3SetInt32", [&](Instance& i) {
    return i.set<int>("fmi3SetInt32", VarType::kInt32, vr, nvr, values, nValues);
  });
}
fmi3Status fmi3GetBoolean(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr,
                          fmi3Boolean values[], size_t nValues) {
  return guarded(c, "fmi3GetBoolean", [&](Instance& i) {
    return i.get<bool>("fmi3GetBoolean", VarType::kBoolean, vr, nvr, values, nValues);
  });
}
fmi3Status fmi3SetBoolean(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr,
                          const fmi3Boolean values[], size_t nValues) {
  return guarded(c, "fmi3SetBoolean", [&](Instance& i) {
    return i.set<bool>("fmi3SetBoolean", VarType::kBoolean, vr, nvr, values, nValues);
  });
}
fmi3Status fmi3GetString(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr,
                         fmi3String values[], size_t nValues) {
  return guarded(c, "fmi3GetString", [&](Instance& i) {
    return i.get<const char*>("fmi3GetString", VarType::kString, vr, nvr, values, nValues);
  });
}
fmi3Status fmi3SetString(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr,
                         const fmi3String values[], size_t nValues) {
  return guarded(c, "fmi3SetString", [&](Instance& i) {
    return i.set<const char*>("fmi3SetString", VarType::kString, vr, nvr, values, nValues);
  });
}

// ---- types without variables ----
// (T is a type: T[] cannot be parenthesized.)
// NOLINTBEGIN(bugprone-macro-parentheses)
#define FOOTFALL_NO_TYPE(N, T)                                                                    \
  fmi3Status fmi3Get##N(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr, T[], size_t) { \
    return no_such_type(c, "fmi3Get" #N, vr, nvr, #N);                                            \
  }                                                                                               \
  fmi3Status fmi3Set##N(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr, const T[],     \
                        size_t) {                                                                 \
    return no_such_type(c, "fmi3Set" #N, vr, nvr, #N);                                            \
  }
// NOLINTEND(bugprone-macro-parentheses)
FOOTFALL_NO_TYPE(Float32, fmi3Float32)
FOOTFALL_NO_TYPE(Int8, fmi3Int8)
FOOTFALL_NO_TYPE(UInt8, fmi3UInt8)
FOOTFALL_NO_TYPE(Int16, fmi3Int16)
FOOTFALL_NO_TYPE(UInt16, fmi3UInt16)
FOOTFALL_NO_TYPE(UInt32, fmi3UInt32)
FOOTFALL_NO_TYPE(Int64, fmi3Int64)
FOOTFALL_NO_TYPE(UInt64, fmi3UInt64)
#undef FOOTFALL_NO_TYPE

fmi3Status fmi3GetBinary(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr, size_t[],
                         fmi3Binary[], size_t) {
  return no_such_type(c, "fmi3GetBinary", vr, nvr, "Binary");
}
fmi3Status fmi3SetBinary(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr, const size_t[],
                         const fmi3Binary[], size_t) {
  return no_such_type(c, "fmi3SetBinary", vr, nvr, "Binary");
}
fmi3Status fmi3GetClock(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr, fmi3Clock[]) {
  return no_such_type(c, "fmi3GetClock", vr, nvr, "Clock");
}
fmi3Status fmi3SetClock(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr,
                        const fmi3Clock[]) {
  return no_such_type(c, "fmi3SetClock", vr, nvr, "Clock");
}

fmi3Status fmi3GetNumberOfVariableDependencies(fmi3Instance c, fmi3ValueReference, size_t*) {
  return unsupported(c, "fmi3GetNumberOfVariableDependencies",
                     footfall::fmu::ExportedModel::kDirectFeedthrough
                         ? "not supported: the model structure gives no dependencies (every "
                           "output depends on every input)"
                         : "not supported: the model structure gives no dependencies (no "
                           "output depends on an input at the same communication point)");
}
fmi3Status fmi3GetVariableDependencies(fmi3Instance c, fmi3ValueReference, size_t[],
                                       fmi3ValueReference[], size_t[], fmi3DependencyKind[],
                                       size_t) {
  return unsupported(c, "fmi3GetVariableDependencies",
                     "not supported: the model structure gives no dependencies");
}

// ---- FMU state ----
fmi3Status fmi3GetFMUState(fmi3Instance c, fmi3FMUState* FMUState) {
  return guarded(c, "fmi3GetFMUState",
                 [&](Instance& i) { return i.get_state("fmi3GetFMUState", FMUState); });
}
fmi3Status fmi3SetFMUState(fmi3Instance c, fmi3FMUState FMUState) {
  return guarded(c, "fmi3SetFMUState",
                 [&](Instance& i) { return i.set_state("fmi3SetFMUState", FMUState); });
}
fmi3Status fmi3FreeFMUState(fmi3Instance c, fmi3FMUState* FMUState) {
  return guarded(c, "fmi3FreeFMUState",
                 [&](Instance& i) { return i.free_state("fmi3FreeFMUState", FMUState); });
}
fmi3Status fmi3SerializedFMUStateSize(fmi3Instance c, fmi3FMUState FMUState, size_t* size) {
  return guarded(c, "fmi3SerializedFMUStateSize", [&](Instance& i) {
    return i.serialized_size("fmi3SerializedFMUStateSize", FMUState, size);
  });
}
fmi3Status fmi3SerializeFMUState(fmi3Instance c, fmi3FMUState FMUState, fmi3Byte serializedState[],
                                 size_t size) {
  return guarded(c, "fmi3SerializeFMUState", [&](Instance& i) {
    return i.serialize("fmi3SerializeFMUState", FMUState, serializedState, size);
  });
}
fmi3Status fmi3DeserializeFMUState(fmi3Instance c, const fmi3Byte serializedState[], size_t size,
                                   fmi3FMUState* FMUState) {
  return guarded(c, "fmi3DeserializeFMUState", [&](Instance& i) {
    return i.deserialize("fmi3DeserializeFMUState", serializedState, size, FMUState);
  });
}

fmi3Status fmi3GetDirectionalDerivative(fmi3Instance c, const fmi3ValueReference[], size_t,
                                        const fmi3ValueReference[], size_t, const fmi3Float64[],
                                        size_t, fmi3Float64[], size_t) {
  return unsupported(c, "fmi3GetDirectionalDerivative",
                     "not supported (providesDirectionalDerivatives=\"false\")");
}
fmi3Status fmi3GetAdjointDerivative(fmi3Instance c, const fmi3ValueReference[], size_t,
                                    const fmi3ValueReference[], size_t, const fmi3Float64[], size_t,
                                    fmi3Float64[], size_t) {
  return unsupported(c, "fmi3GetAdjointDerivative",
                     "not supported (providesAdjointDerivatives=\"false\")");
}

fmi3Status fmi3EnterConfigurationMode(fmi3Instance c) {
  return unsupported(c, "fmi3EnterConfigurationMode",
                     "not allowed: this FMU has no structural parameters");
}
fmi3Status fmi3ExitConfigurationMode(fmi3Instance c) {
  return unsupported(c, "fmi3ExitConfigurationMode",
                     "not allowed: this FMU has no structural parameters (never in "
                     "configuration mode)");
}

// ---- clocks ----
fmi3Status fmi3GetIntervalDecimal(fmi3Instance c, const fmi3ValueReference[], size_t, fmi3Float64[],
                                  fmi3IntervalQualifier[]) {
  return unsupported(c, "fmi3GetIntervalDecimal", kNoClocks);
}
fmi3Status fmi3GetIntervalFraction(fmi3Instance c, const fmi3ValueReference[], size_t, fmi3UInt64[],
                                   fmi3UInt64[], fmi3IntervalQualifier[]) {
  return unsupported(c, "fmi3GetIntervalFraction", kNoClocks);
}
fmi3Status fmi3GetShiftDecimal(fmi3Instance c, const fmi3ValueReference[], size_t, fmi3Float64[]) {
  return unsupported(c, "fmi3GetShiftDecimal", kNoClocks);
}
fmi3Status fmi3GetShiftFraction(fmi3Instance c, const fmi3ValueReference[], size_t, fmi3UInt64[],
                                fmi3UInt64[]) {
  return unsupported(c, "fmi3GetShiftFraction", kNoClocks);
}
fmi3Status fmi3SetIntervalDecimal(fmi3Instance c, const fmi3ValueReference[], size_t,
                                  const fmi3Float64[]) {
  return unsupported(c, "fmi3SetIntervalDecimal", kNoClocks);
}
fmi3Status fmi3SetIntervalFraction(fmi3Instance c, const fmi3ValueReference[], size_t,
                                   const fmi3UInt64[], const fmi3UInt64[]) {
  return unsupported(c, "fmi3SetIntervalFraction", kNoClocks);
}
fmi3Status fmi3SetShiftDecimal(fmi3Instance c, const fmi3ValueReference[], size_t,
                               const fmi3Float64[]) {
  return unsupported(c, "fmi3SetShiftDecimal", kNoClocks);
}
fmi3Status fmi3SetShiftFraction(fmi3Instance c, const fmi3ValueReference[], size_t,
                                const fmi3UInt64[], const fmi3UInt64[]) {
  return unsupported(c, "fmi3SetShiftFraction", kNoClocks);
}
fmi3Status fmi3EvaluateDiscreteStates(fmi3Instance c) {
  return unsupported(c, "fmi3EvaluateDiscreteStates", kNoEvents);
}
fmi3Status fmi3UpdateDiscreteStates(fmi3Instance c, fmi3Boolean*, fmi3Boolean*, fmi3Boolean*,
                                    fmi3Boolean*, fmi3Boolean*, fmi3Float64*) {
  return unsupported(c, "fmi3UpdateDiscreteStates", kNoEvents);
}

// ---- model exchange ----
fmi3Status fmi3EnterContinuousTimeMode(fmi3Instance c) {
  return unsupported(c, "fmi3EnterContinuousTimeMode", kNoME);
}
fmi3Status fmi3CompletedIntegratorStep(fmi3Instance c, fmi3Boolean, fmi3Boolean*, fmi3Boolean*) {
  return unsupported(c, "fmi3CompletedIntegratorStep", kNoME);
}
fmi3Status fmi3SetTime(fmi3Instance c, fmi3Float64) { return unsupported(c, "fmi3SetTime", kNoME); }
fmi3Status fmi3SetContinuousStates(fmi3Instance c, const fmi3Float64[], size_t) {
  return unsupported(c, "fmi3SetContinuousStates", kNoME);
}
fmi3Status fmi3GetContinuousStateDerivatives(fmi3Instance c, fmi3Float64[], size_t) {
  return unsupported(c, "fmi3GetContinuousStateDerivatives", kNoME);
}
fmi3Status fmi3GetEventIndicators(fmi3Instance c, fmi3Float64[], size_t) {
  return unsupported(c, "fmi3GetEventIndicators", kNoME);
}
fmi3Status fmi3GetContinuousStates(fmi3Instance c, fmi3Float64[], size_t) {
  return unsupported(c, "fmi3GetContinuousStates", kNoME);
}
fmi3Status fmi3GetNominalsOfContinuousStates(fmi3Instance c, fmi3Float64[], size_t) {
  return unsupported(c, "fmi3GetNominalsOfContinuousStates", kNoME);
}
fmi3Status fmi3GetNumberOfEventIndicators(fmi3Instance c, size_t* n) {
  return guarded(c, "fmi3GetNumberOfEventIndicators", [&](Instance& i) {
    if (n == nullptr) return i.error("fmi3GetNumberOfEventIndicators", "NULL argument");
    *n = 0;
    return Status::kOk;
  });
}
fmi3Status fmi3GetNumberOfContinuousStates(fmi3Instance c, size_t* n) {
  return guarded(c, "fmi3GetNumberOfContinuousStates", [&](Instance& i) {
    if (n == nullptr) return i.error("fmi3GetNumberOfContinuousStates", "NULL argument");
    *n = 0;
    return Status::kOk;
  });
}

// ---- co-simulation ----
fmi3Status fmi3EnterStepMode(fmi3Instance c) {
  return unsupported(c, "fmi3EnterStepMode",
                     "not allowed: without event mode the FMU enters step mode directly from "
                     "fmi3ExitInitializationMode");
}
fmi3Status fmi3GetOutputDerivatives(fmi3Instance c, const fmi3ValueReference[], size_t,
                                    const fmi3Int32[], fmi3Float64[], size_t) {
  return unsupported(c, "fmi3GetOutputDerivatives",
                     "not supported (maxOutputDerivativeOrder=\"0\")");
}

fmi3Status fmi3DoStep(fmi3Instance c, fmi3Float64 currentCommunicationPoint,
                      fmi3Float64 communicationStepSize,
                      fmi3Boolean /*noSetFMUStatePriorToCurrentPoint*/,
                      fmi3Boolean* eventHandlingNeeded, fmi3Boolean* terminateSimulation,
                      fmi3Boolean* earlyReturn, fmi3Float64* lastSuccessfulTime) {
  return guarded(c, "fmi3DoStep", [&](Instance& i) {
    if (eventHandlingNeeded == nullptr || terminateSimulation == nullptr ||
        earlyReturn == nullptr || lastSuccessfulTime == nullptr) {
      return i.error("fmi3DoStep",
                     "an output argument (eventHandlingNeeded, "
                     "terminateSimulation, earlyReturn, lastSuccessfulTime) is NULL");
    }
    const Status st = i.do_step("fmi3DoStep", currentCommunicationPoint, communicationStepSize);
    *eventHandlingNeeded = false;
    *terminateSimulation = false;
    *earlyReturn = false;
    *lastSuccessfulTime = i.time();
    return st;
  });
}

// ---- scheduled execution ----
fmi3Status fmi3ActivateModelPartition(fmi3Instance c, fmi3ValueReference, fmi3Float64) {
  return unsupported(c, "fmi3ActivateModelPartition",
                     "not supported: this FMU implements co-simulation only");
}

}  // extern "C"
