/* FMI 2.0 co-simulation C interface, declared for footfall from the standard's list of types
 * and functions (FMI 2.0.x, "fmi2TypesPlatform.h" / "fmi2FunctionTypes.h" / "fmi2Functions.h").
 * Only the common and co-simulation functions are declared; footfall's FMU exports exactly
 * these, unprefixed (FMI 2 shared-library convention).
 *
 * FOOTFALL_FMI2_EXPORT marks the definitions in the FMU (default visibility; the FMU is built
 * with -fvisibility=hidden). Importers include this header only for the types and the
 * function-pointer typedefs (they dlsym the functions). */
#ifndef FOOTFALL_FMI2_H
#define FOOTFALL_FMI2_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

#if defined(__GNUC__)
#define FOOTFALL_FMI2_EXPORT __attribute__((visibility("default")))
#else
#define FOOTFALL_FMI2_EXPORT
#endif

/* Platform types ("default" platform). */
typedef void* fmi2Component;
typedef void* fmi2ComponentEnvironment;
typedef void* fmi2FMUstate;
typedef unsigned int fmi2ValueReference;
typedef double fmi2Real;
typedef int fmi2Integer;
typedef int fmi2Boolean;
typedef char fmi2Char;
typedef const fmi2Char* fmi2String;
typedef char fmi2Byte;

#define fmi2True 1
#define fmi2False 0
#define FOOTFALL_FMI2_TYPES_PLATFORM "default"
#define FOOTFALL_FMI2_VERSION "2.0"

typedef enum { fmi2OK, fmi2Warning, fmi2Discard, fmi2Error, fmi2Fatal, fmi2Pending } fmi2Status;
typedef enum { fmi2ModelExchange, fmi2CoSimulation } fmi2Type;
typedef enum {
  fmi2DoStepStatus,
  fmi2PendingStatus,
  fmi2LastSuccessfulTime,
  fmi2Terminated
} fmi2StatusKind;

typedef void (*fmi2CallbackLogger)(fmi2ComponentEnvironment componentEnvironment,
                                   fmi2String instanceName, fmi2Status status,
                                   fmi2String category, fmi2String message, ...);
typedef void* (*fmi2CallbackAllocateMemory)(size_t nobj, size_t size);
typedef void (*fmi2CallbackFreeMemory)(void* obj);
typedef void (*fmi2StepFinished)(fmi2ComponentEnvironment componentEnvironment,
                                 fmi2Status status);

typedef struct {
  fmi2CallbackLogger logger;
  fmi2CallbackAllocateMemory allocateMemory;
  fmi2CallbackFreeMemory freeMemory;
  fmi2StepFinished stepFinished;
  fmi2ComponentEnvironment componentEnvironment;
} fmi2CallbackFunctions;

/* Function-pointer types (for importers). */
typedef const char* fmi2GetTypesPlatformTYPE(void);
typedef const char* fmi2GetVersionTYPE(void);
typedef fmi2Status fmi2SetDebugLoggingTYPE(fmi2Component c, fmi2Boolean loggingOn,
                                           size_t nCategories, const fmi2String categories[]);
typedef fmi2Component fmi2InstantiateTYPE(fmi2String instanceName, fmi2Type fmuType,
                                          fmi2String fmuGUID, fmi2String fmuResourceLocation,
                                          const fmi2CallbackFunctions* functions,
                                          fmi2Boolean visible, fmi2Boolean loggingOn);
typedef void fmi2FreeInstanceTYPE(fmi2Component c);
typedef fmi2Status fmi2SetupExperimentTYPE(fmi2Component c, fmi2Boolean toleranceDefined,
                                           fmi2Real tolerance, fmi2Real startTime,
                                           fmi2Boolean stopTimeDefined, fmi2Real stopTime);
typedef fmi2Status fmi2EnterInitializationModeTYPE(fmi2Component c);
typedef fmi2Status fmi2ExitInitializationModeTYPE(fmi2Component c);
typedef fmi2Status fmi2TerminateTYPE(fmi2Component c);
typedef fmi2Status fmi2ResetTYPE(fmi2Component c);
typedef fmi2Status fmi2GetRealTYPE(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                   fmi2Real value[]);
typedef fmi2Status fmi2GetIntegerTYPE(fmi2Component c, const fmi2ValueReference vr[],
                                      size_t nvr, fmi2Integer value[]);
typedef fmi2Status fmi2GetBooleanTYPE(fmi2Component c, const fmi2ValueReference vr[],
                                      size_t nvr, fmi2Boolean value[]);
typedef fmi2Status fmi2GetStringTYPE(fmi2Component c, const fmi2ValueReference vr[],
                                     size_t nvr, fmi2String value[]);
typedef fmi2Status fmi2SetRealTYPE(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                   const fmi2Real value[]);
typedef fmi2Status fmi2SetIntegerTYPE(fmi2Component c, const fmi2ValueReference vr[],
                                      size_t nvr, const fmi2Integer value[]);
typedef fmi2Status fmi2SetBooleanTYPE(fmi2Component c, const fmi2ValueReference vr[],
                                      size_t nvr, const fmi2Boolean value[]);
typedef fmi2Status fmi2SetStringTYPE(fmi2Component c, const fmi2ValueReference vr[],
                                     size_t nvr, const fmi2String value[]);
typedef fmi2Status fmi2GetFMUstateTYPE(fmi2Component c, fmi2FMUstate* FMUstate);
typedef fmi2Status fmi2SetFMUstateTYPE(fmi2Component c, fmi2FMUstate FMUstate);
typedef fmi2Status fmi2FreeFMUstateTYPE(fmi2Component c, fmi2FMUstate* FMUstate);
typedef fmi2Status fmi2SerializedFMUstateSizeTYPE(fmi2Component c, fmi2FMUstate FMUstate,
                                                  size_t* size);
typedef fmi2Status fmi2SerializeFMUstateTYPE(fmi2Component c, fmi2FMUstate FMUstate,
                                             fmi2Byte serializedState[], size_t size);
typedef fmi2Status fmi2DeSerializeFMUstateTYPE(fmi2Component c,
                                               const fmi2Byte serializedState[], size_t size,
                                               fmi2FMUstate* FMUstate);
typedef fmi2Status fmi2GetDirectionalDerivativeTYPE(fmi2Component c,
                                                    const fmi2ValueReference vUnknown_ref[],
                                                    size_t nUnknown,
                                                    const fmi2ValueReference vKnown_ref[],
                                                    size_t nKnown, const fmi2Real dvKnown[],
                                                    fmi2Real dvUnknown[]);
/* Co-simulation. */
typedef fmi2Status fmi2SetRealInputDerivativesTYPE(fmi2Component c,
                                                   const fmi2ValueReference vr[], size_t nvr,
                                                   const fmi2Integer order[],
                                                   const fmi2Real value[]);
typedef fmi2Status fmi2GetRealOutputDerivativesTYPE(fmi2Component c,
                                                    const fmi2ValueReference vr[], size_t nvr,
                                                    const fmi2Integer order[],
                                                    fmi2Real value[]);
typedef fmi2Status fmi2DoStepTYPE(fmi2Component c, fmi2Real currentCommunicationPoint,
                                  fmi2Real communicationStepSize,
                                  fmi2Boolean noSetFMUStatePriorToCurrentPoint);
typedef fmi2Status fmi2CancelStepTYPE(fmi2Component c);
typedef fmi2Status fmi2GetStatusTYPE(fmi2Component c, const fmi2StatusKind s,
                                     fmi2Status* value);
typedef fmi2Status fmi2GetRealStatusTYPE(fmi2Component c, const fmi2StatusKind s,
                                         fmi2Real* value);
typedef fmi2Status fmi2GetIntegerStatusTYPE(fmi2Component c, const fmi2StatusKind s,
                                            fmi2Integer* value);
typedef fmi2Status fmi2GetBooleanStatusTYPE(fmi2Component c, const fmi2StatusKind s,
                                            fmi2Boolean* value);
typedef fmi2Status fmi2GetStringStatusTYPE(fmi2Component c, const fmi2StatusKind s,
                                           fmi2String* value);

/* The exported functions (declared with the types above). */
FOOTFALL_FMI2_EXPORT fmi2GetTypesPlatformTYPE fmi2GetTypesPlatform;
FOOTFALL_FMI2_EXPORT fmi2GetVersionTYPE fmi2GetVersion;
FOOTFALL_FMI2_EXPORT fmi2SetDebugLoggingTYPE fmi2SetDebugLogging;
FOOTFALL_FMI2_EXPORT fmi2InstantiateTYPE fmi2Instantiate;
FOOTFALL_FMI2_EXPORT fmi2FreeInstanceTYPE fmi2FreeInstance;
FOOTFALL_FMI2_EXPORT fmi2SetupExperimentTYPE fmi2SetupExperiment;
FOOTFALL_FMI2_EXPORT fmi2EnterInitializationModeTYPE fmi2EnterInitializationMode;
FOOTFALL_FMI2_EXPORT fmi2ExitInitializationModeTYPE fmi2ExitInitializationMode;
FOOTFALL_FMI2_EXPORT fmi2TerminateTYPE fmi2Terminate;
FOOTFALL_FMI2_EXPORT fmi2ResetTYPE fmi2Reset;
FOOTFALL_FMI2_EXPORT fmi2GetRealTYPE fmi2GetReal;
FOOTFALL_FMI2_EXPORT fmi2GetIntegerTYPE fmi2GetInteger;
FOOTFALL_FMI2_EXPORT fmi2GetBooleanTYPE fmi2GetBoolean;
FOOTFALL_FMI2_EXPORT fmi2GetStringTYPE fmi2GetString;
FOOTFALL_FMI2_EXPORT fmi2SetRealTYPE fmi2SetReal;
FOOTFALL_FMI2_EXPORT fmi2SetIntegerTYPE fmi2SetInteger;
FOOTFALL_FMI2_EXPORT fmi2SetBooleanTYPE fmi2SetBoolean;
FOOTFALL_FMI2_EXPORT fmi2SetStringTYPE fmi2SetString;
FOOTFALL_FMI2_EXPORT fmi2GetFMUstateTYPE fmi2GetFMUstate;
FOOTFALL_FMI2_EXPORT fmi2SetFMUstateTYPE fmi2SetFMUstate;
FOOTFALL_FMI2_EXPORT fmi2FreeFMUstateTYPE fmi2FreeFMUstate;
FOOTFALL_FMI2_EXPORT fmi2SerializedFMUstateSizeTYPE fmi2SerializedFMUstateSize;
FOOTFALL_FMI2_EXPORT fmi2SerializeFMUstateTYPE fmi2SerializeFMUstate;
FOOTFALL_FMI2_EXPORT fmi2DeSerializeFMUstateTYPE fmi2DeSerializeFMUstate;
FOOTFALL_FMI2_EXPORT fmi2GetDirectionalDerivativeTYPE fmi2GetDirectionalDerivative;
FOOTFALL_FMI2_EXPORT fmi2SetRealInputDerivativesTYPE fmi2SetRealInputDerivatives;
FOOTFALL_FMI2_EXPORT fmi2GetRealOutputDerivativesTYPE fmi2GetRealOutputDerivatives;
FOOTFALL_FMI2_EXPORT fmi2DoStepTYPE fmi2DoStep;
FOOTFALL_FMI2_EXPORT fmi2CancelStepTYPE fmi2CancelStep;
FOOTFALL_FMI2_EXPORT fmi2GetStatusTYPE fmi2GetStatus;
FOOTFALL_FMI2_EXPORT fmi2GetRealStatusTYPE fmi2GetRealStatus;
FOOTFALL_FMI2_EXPORT fmi2GetIntegerStatusTYPE fmi2GetIntegerStatus;
FOOTFALL_FMI2_EXPORT fmi2GetBooleanStatusTYPE fmi2GetBooleanStatus;
FOOTFALL_FMI2_EXPORT fmi2GetStringStatusTYPE fmi2GetStringStatus;

#ifdef __cplusplus
}
#endif

#endif /* FOOTFALL_FMI2_H */
