// FMI 2.0 co-simulation entry points, written once for any model: C adapters around
// footfall::fmu::Slave<ExportedModel> (slave.hpp). Included by exactly one .cpp per model and
// FMI version, after it declares the model:
//   namespace footfall::fmu { using ExportedModel = EstimatorModel; }
//   #include "fmi2_api_impl.hpp"
// (estimator_fmi2.cpp); that .cpp is the shared library's only source of fmi2* symbols.
// Every function checks its handle, catches every exception (-> fmi2Error + log message, the
// instance enters the Error state) and never lets one cross the C boundary.
#pragma once

#include <cstdarg>
#include <cstring>
#include <string>

#include "footfall/fmu/footfall_fmi2.h"
#include "handles.hpp"
#include "slave.hpp"

using Instance = footfall::fmu::Slave<footfall::fmu::ExportedModel>;
using footfall::fmu::Status;
using footfall::fmu::VarType;

namespace {

// What the Instance's log sink needs to reach the importer's fmi2 logger.
struct Fmi2Context {
  fmi2CallbackLogger logger = nullptr;
  fmi2ComponentEnvironment env = nullptr;
  std::string name;
  std::string escaped;  // scratch
};

// The importer's logger takes a printf format: pass the message with '%' doubled (so that
// importers that format and those that print the format string both show it correctly).
void sink(void* context, Status status, const char* category, const char* message) {
  auto* c = static_cast<Fmi2Context*>(context);
  if (c == nullptr || c->logger == nullptr) return;
  c->escaped.clear();
  for (const char* p = message; *p != '\0'; ++p) {
    c->escaped += *p;
    if (*p == '%') c->escaped += '%';
  }
  c->logger(c->env, c->name.c_str(), static_cast<fmi2Status>(status), category, c->escaped.c_str());
}

// The component: context first (the Instance points into it), then the instance.
struct Component {
  Fmi2Context context;
  Instance instance;
  Component(std::string name, std::string resources, const fmi2CallbackFunctions* f, bool log_on)
      : context{f->logger, f->componentEnvironment, name, {}},
        instance(2, std::move(name), std::move(resources), &sink, &context, log_on) {}
};

Instance* get(fmi2Component c) {
  if (!footfall::fmu::handle_registry().live(c)) return nullptr;
  return &static_cast<Component*>(c)->instance;
}

// A call with a handle that is not a live instance: reported through the logger of the
// freed instance if it was one of ours (e.g. a call after fmi2FreeInstance).
void report_bad_handle(fmi2Component c, const char* fn) {
  if (c == nullptr) return;  // nothing to report to
  footfall::fmu::handle_registry().report_dead(
      c, std::string(fn) + ": the instance was already freed (fmi2FreeInstance)");
}

// Decodes a file: URI (file:///abs, file:/abs, file://localhost/abs) with %XX escapes.
std::string uri_to_path(const char* uri) {
  if (uri == nullptr) return {};
  std::string s(uri);
  if (s.rfind("file://", 0) == 0) {
    s = s.substr(7);
    if (s.rfind("localhost/", 0) == 0) s = s.substr(9);
  } else if (s.rfind("file:", 0) == 0) {
    s = s.substr(5);
  }
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '%' && i + 2 < s.size()) {
      const std::string hex = s.substr(i + 1, 2);
      char* end = nullptr;
      const long v = std::strtol(hex.c_str(), &end, 16);
      if (end == hex.c_str() + 2) {
        out += static_cast<char>(v);
        i += 2;
        continue;
      }
    }
    out += s[i];
  }
  return out;
}

template <class F>
fmi2Status guarded(fmi2Component c, const char* fn, F&& f) {
  Instance* inst = get(c);
  if (inst == nullptr) {
    report_bad_handle(c, fn);
    return fmi2Error;
  }
  try {
    const Status status = f(*inst);
    inst->log_call(fn, status);
    return static_cast<fmi2Status>(status);
  } catch (const std::exception& e) {
    inst->error(fn, std::string("internal error: ") + e.what());
  } catch (...) {
    inst->error(fn, "internal error (unknown exception)");
  }
  inst->enter_error_state();
  inst->log_call(fn, Status::kError);
  return fmi2Error;
}

}  // namespace

extern "C" {

const char* fmi2GetTypesPlatform(void) { return FOOTFALL_FMI2_TYPES_PLATFORM; }
const char* fmi2GetVersion(void) { return FOOTFALL_FMI2_VERSION; }

fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean loggingOn, size_t nCategories,
                               const fmi2String categories[]) {
  return guarded(c, "fmi2SetDebugLogging", [&](Instance& i) {
    if (!i.allowed("fmi2SetDebugLogging", footfall::fmu::kModeAny & ~footfall::fmu::kModeFatal))
      return Status::kError;
    return i.set_debug_logging(loggingOn != fmi2False, nCategories, categories);
  });
}

fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type fmuType, fmi2String fmuGUID,
                              fmi2String fmuResourceLocation,
                              const fmi2CallbackFunctions* functions, fmi2Boolean /*visible*/,
                              fmi2Boolean loggingOn) {
  try {
    const fmi2CallbackLogger logger = functions != nullptr ? functions->logger : nullptr;
    const fmi2ComponentEnvironment env =
        functions != nullptr ? functions->componentEnvironment : nullptr;
    const char* name = instanceName != nullptr ? instanceName : "";
    const auto refuse = [&](const std::string& why) -> fmi2Component {
      if (logger != nullptr) logger(env, name, fmi2Error, "logStatusError", "%s", why.c_str());
      return nullptr;
    };
    if (functions == nullptr) return nullptr;
    if (instanceName == nullptr || instanceName[0] == '\0')
      return refuse("fmi2Instantiate: instanceName is NULL or empty");
    if (fmuType != fmi2CoSimulation)
      return refuse(
          "fmi2Instantiate: this FMU supports co-simulation only (fmuType must be "
          "fmi2CoSimulation)");
    const std::string token = Instance::instantiation_token();
    if (fmuGUID == nullptr || token != fmuGUID)
      return refuse("fmi2Instantiate: fmuGUID '" + std::string(fmuGUID ? fmuGUID : "(null)") +
                    "' does not match this binary's '" + token + "'");
    auto* comp =
        new Component(name, uri_to_path(fmuResourceLocation), functions, loggingOn != fmi2False);
    footfall::fmu::handle_registry().add(comp);
    return comp;
  } catch (...) {
    return nullptr;
  }
}

void fmi2FreeInstance(fmi2Component c) {
  try {
    Instance* inst = get(c);
    if (inst == nullptr) {
      report_bad_handle(c, "fmi2FreeInstance");
      return;
    }
    inst->log_call("fmi2FreeInstance", Status::kOk);
    auto* comp = static_cast<Component*>(c);
    footfall::fmu::handle_registry().retire(
        c, [logger = comp->context.logger, env = comp->context.env,
            name = comp->context.name](const std::string& msg) {
          if (logger != nullptr)
            logger(env, name.c_str(), fmi2Error, "logStatusError", "%s", msg.c_str());
        });
    delete comp;
  } catch (...) {
  }
}

fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean /*toleranceDefined*/,
                               fmi2Real /*tolerance*/, fmi2Real startTime,
                               fmi2Boolean stopTimeDefined, fmi2Real stopTime) {
  return guarded(c, "fmi2SetupExperiment", [&](Instance& i) {
    return i.setup_experiment("fmi2SetupExperiment", startTime, stopTimeDefined != fmi2False,
                              stopTime);
  });
}

fmi2Status fmi2EnterInitializationMode(fmi2Component c) {
  return guarded(c, "fmi2EnterInitializationMode", [&](Instance& i) {
    return i.enter_initialization("fmi2EnterInitializationMode");
  });
}

fmi2Status fmi2ExitInitializationMode(fmi2Component c) {
  return guarded(c, "fmi2ExitInitializationMode",
                 [&](Instance& i) { return i.exit_initialization("fmi2ExitInitializationMode"); });
}

fmi2Status fmi2Terminate(fmi2Component c) {
  return guarded(c, "fmi2Terminate", [&](Instance& i) { return i.terminate("fmi2Terminate"); });
}

fmi2Status fmi2Reset(fmi2Component c) {
  return guarded(c, "fmi2Reset", [&](Instance& i) { return i.reset("fmi2Reset"); });
}

fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                       fmi2Real value[]) {
  return guarded(c, "fmi2GetReal", [&](Instance& i) {
    return i.get<double>("fmi2GetReal", VarType::kFloat64, vr, nvr, value, nvr);
  });
}
fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                          fmi2Integer value[]) {
  return guarded(c, "fmi2GetInteger", [&](Instance& i) {
    return i.get<int>("fmi2GetInteger", VarType::kInt32, vr, nvr, value, nvr);
  });
}
fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                          fmi2Boolean value[]) {
  return guarded(c, "fmi2GetBoolean", [&](Instance& i) {
    return i.get<int>("fmi2GetBoolean", VarType::kBoolean, vr, nvr, value, nvr);
  });
}
fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                         fmi2String value[]) {
  return guarded(c, "fmi2GetString", [&](Instance& i) {
    return i.get<const char*>("fmi2GetString", VarType::kString, vr, nvr, value, nvr);
  });
}
fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                       const fmi2Real value[]) {
  return guarded(c, "fmi2SetReal", [&](Instance& i) {
    return i.set<double>("fmi2SetReal", VarType::kFloat64, vr, nvr, value, nvr);
  });
}
fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                          const fmi2Integer value[]) {
  return guarded(c, "fmi2SetInteger", [&](Instance& i) {
    return i.set<int>("fmi2SetInteger", VarType::kInt32, vr, nvr, value, nvr);
  });
}
fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                          const fmi2Boolean value[]) {
  return guarded(c, "fmi2SetBoolean", [&](Instance& i) {
    return i.set<int>("fmi2SetBoolean", VarType::kBoolean, vr, nvr, value, nvr);
  });
}
fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                         const fmi2String value[]) {
  return guarded(c, "fmi2SetString", [&](Instance& i) {
    return i.set<const char*>("fmi2SetString", VarType::kString, vr, nvr, value, nvr);
  });
}

fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate* FMUstate) {
  return guarded(c, "fmi2GetFMUstate",
                 [&](Instance& i) { return i.get_state("fmi2GetFMUstate", FMUstate); });
}
fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate FMUstate) {
  return guarded(c, "fmi2SetFMUstate",
                 [&](Instance& i) { return i.set_state("fmi2SetFMUstate", FMUstate); });
}
fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate* FMUstate) {
  return guarded(c, "fmi2FreeFMUstate",
                 [&](Instance& i) { return i.free_state("fmi2FreeFMUstate", FMUstate); });
}
fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate FMUstate, size_t* size) {
  return guarded(c, "fmi2SerializedFMUstateSize", [&](Instance& i) {
    return i.serialized_size("fmi2SerializedFMUstateSize", FMUstate, size);
  });
}
fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate FMUstate, fmi2Byte serializedState[],
                                 size_t size) {
  return guarded(c, "fmi2SerializeFMUstate", [&](Instance& i) {
    return i.serialize("fmi2SerializeFMUstate", FMUstate,
                       reinterpret_cast<std::uint8_t*>(serializedState), size);
  });
}
fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte serializedState[], size_t size,
                                   fmi2FMUstate* FMUstate) {
  return guarded(c, "fmi2DeSerializeFMUstate", [&](Instance& i) {
    return i.deserialize("fmi2DeSerializeFMUstate",
                         reinterpret_cast<const std::uint8_t*>(serializedState), size, FMUstate);
  });
}

fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference[], size_t,
                                        const fmi2ValueReference[], size_t, const fmi2Real[],
                                        fmi2Real[]) {
  return guarded(c, "fmi2GetDirectionalDerivative", [&](Instance& i) {
    return i.error("fmi2GetDirectionalDerivative",
                   "not supported (providesDirectionalDerivative=\"false\")");
  });
}
fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference[], size_t,
                                       const fmi2Integer[], const fmi2Real[]) {
  return guarded(c, "fmi2SetRealInputDerivatives", [&](Instance& i) {
    return i.error("fmi2SetRealInputDerivatives", "not supported (canInterpolateInputs=\"false\")");
  });
}
fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference[], size_t,
                                        const fmi2Integer[], fmi2Real[]) {
  return guarded(c, "fmi2GetRealOutputDerivatives", [&](Instance& i) {
    return i.error("fmi2GetRealOutputDerivatives",
                   "not supported (maxOutputDerivativeOrder=\"0\")");
  });
}

fmi2Status fmi2DoStep(fmi2Component c, fmi2Real currentCommunicationPoint,
                      fmi2Real communicationStepSize, fmi2Boolean /*noSetFMUStatePrior*/) {
  return guarded(c, "fmi2DoStep", [&](Instance& i) {
    return i.do_step("fmi2DoStep", currentCommunicationPoint, communicationStepSize);
  });
}

fmi2Status fmi2CancelStep(fmi2Component c) {
  return guarded(c, "fmi2CancelStep", [&](Instance& i) {
    return i.error("fmi2CancelStep", "no asynchronous step is pending (doStep is synchronous)");
  });
}

fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind s, fmi2Status* value) {
  return guarded(c, "fmi2GetStatus", [&](Instance& i) {
    if (value == nullptr) return i.error("fmi2GetStatus", "value is NULL");
    if (s != fmi2DoStepStatus) {
      return i.error("fmi2GetStatus", "only fmi2DoStepStatus is available");
    }
    *value = fmi2OK;  // doStep is synchronous: never pending
    return Status::kOk;
  });
}
fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind s, fmi2Real* value) {
  return guarded(c, "fmi2GetRealStatus", [&](Instance& i) {
    if (value == nullptr) return i.error("fmi2GetRealStatus", "value is NULL");
    if (s != fmi2LastSuccessfulTime) {
      return i.error("fmi2GetRealStatus", "only fmi2LastSuccessfulTime is available");
    }
    *value = i.time();
    return Status::kOk;
  });
}
fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind, fmi2Integer*) {
  return guarded(c, "fmi2GetIntegerStatus", [&](Instance& i) {
    return i.error("fmi2GetIntegerStatus", "no integer status is defined");
  });
}
fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind s, fmi2Boolean* value) {
  return guarded(c, "fmi2GetBooleanStatus", [&](Instance& i) {
    if (value == nullptr) return i.error("fmi2GetBooleanStatus", "value is NULL");
    if (s != fmi2Terminated) {
      return i.error("fmi2GetBooleanStatus", "only fmi2Terminated is available");
    }
    *value = fmi2False;  // the FMU never asks to end the simulation
    return Status::kOk;
  });
}
fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind, fmi2String*) {
  return guarded(c, "fmi2GetStringStatus", [&](Instance& i) {
    return i.error("fmi2GetStringStatus", "no string status is defined");
  });
}

}  // extern "C"
