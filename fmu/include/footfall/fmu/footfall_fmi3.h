/* FMI 3.0 C interface, declared for footfall from the standard's list of types and functions
 * (FMI 3.0, "fmi3PlatformTypes.h" / "fmi3FunctionTypes.h" / "fmi3Functions.h"). All functions
 * of the standard are declared (and exported by footfall's FMI 3 FMU: the co-simulation ones
 * work, model-exchange / scheduled-execution / clock / derivative ones refuse with fmi3Error
 * and a log message, the instantiate functions of other interface types return NULL).
 *
 * FOOTFALL_FMI3_EXPORT marks the definitions in the FMU. Importers use the typedefs. */
#ifndef FOOTFALL_FMI3_H
#define FOOTFALL_FMI3_H

#include <stddef.h>
#include <stdint.h>
#ifndef __cplusplus
#include <stdbool.h>
#endif

#ifdef __cplusplus
extern "C" {
#endif

#if defined(__GNUC__)
#define FOOTFALL_FMI3_EXPORT __attribute__((visibility("default")))
#else
#define FOOTFALL_FMI3_EXPORT
#endif

#define FOOTFALL_FMI3_VERSION "3.0"

typedef void* fmi3Instance;
typedef void* fmi3InstanceEnvironment;
typedef void* fmi3FMUState;
typedef uint32_t fmi3ValueReference;
typedef float fmi3Float32;
typedef double fmi3Float64;
typedef int8_t fmi3Int8;
typedef uint8_t fmi3UInt8;
typedef int16_t fmi3Int16;
typedef uint16_t fmi3UInt16;
typedef int32_t fmi3Int32;
typedef uint32_t fmi3UInt32;
typedef int64_t fmi3Int64;
typedef uint64_t fmi3UInt64;
typedef bool fmi3Boolean;
typedef char fmi3Char;
typedef const fmi3Char* fmi3String;
typedef uint8_t fmi3Byte;
typedef const fmi3Byte* fmi3Binary;
typedef bool fmi3Clock;

#define fmi3True true
#define fmi3False false
#define fmi3ClockActive true
#define fmi3ClockInactive false

typedef enum { fmi3OK, fmi3Warning, fmi3Discard, fmi3Error, fmi3Fatal } fmi3Status;
typedef enum { fmi3ModelExchange, fmi3CoSimulation, fmi3ScheduledExecution } fmi3InterfaceType;
typedef enum {
  fmi3Independent,
  fmi3Constant,
  fmi3Fixed,
  fmi3Tunable,
  fmi3Discrete,
  fmi3Dependent
} fmi3DependencyKind;
typedef enum {
  fmi3IntervalNotYetKnown,
  fmi3IntervalUnchanged,
  fmi3IntervalChanged
} fmi3IntervalQualifier;

typedef void (*fmi3LogMessageCallback)(fmi3InstanceEnvironment instanceEnvironment,
                                       fmi3Status status, fmi3String category,
                                       fmi3String message);
typedef void (*fmi3ClockUpdateCallback)(fmi3InstanceEnvironment instanceEnvironment);
typedef void (*fmi3IntermediateUpdateCallback)(
    fmi3InstanceEnvironment instanceEnvironment, fmi3Float64 intermediateUpdateTime,
    fmi3Boolean intermediateVariableSetRequested, fmi3Boolean intermediateVariableGetAllowed,
    fmi3Boolean intermediateStepFinished, fmi3Boolean canReturnEarly,
    fmi3Boolean* earlyReturnRequested, fmi3Float64* earlyReturnTime);
typedef void (*fmi3LockPreemptionCallback)(void);
typedef void (*fmi3UnlockPreemptionCallback)(void);

/* ---- common ---- */
typedef const char* fmi3GetVersionTYPE(void);
typedef fmi3Status fmi3SetDebugLoggingTYPE(fmi3Instance instance, fmi3Boolean loggingOn,
                                           size_t nCategories, const fmi3String categories[]);
typedef fmi3Instance fmi3InstantiateModelExchangeTYPE(
    fmi3String instanceName, fmi3String instantiationToken, fmi3String resourcePath,
    fmi3Boolean visible, fmi3Boolean loggingOn, fmi3InstanceEnvironment instanceEnvironment,
    fmi3LogMessageCallback logMessage);
typedef fmi3Instance fmi3InstantiateCoSimulationTYPE(
    fmi3String instanceName, fmi3String instantiationToken, fmi3String resourcePath,
    fmi3Boolean visible, fmi3Boolean loggingOn, fmi3Boolean eventModeUsed,
    fmi3Boolean earlyReturnAllowed, const fmi3ValueReference requiredIntermediateVariables[],
    size_t nRequiredIntermediateVariables, fmi3InstanceEnvironment instanceEnvironment,
    fmi3LogMessageCallback logMessage, fmi3IntermediateUpdateCallback intermediateUpdate);
typedef fmi3Instance fmi3InstantiateScheduledExecutionTYPE(
    fmi3String instanceName, fmi3String instantiationToken, fmi3String resourcePath,
    fmi3Boolean visible, fmi3Boolean loggingOn, fmi3InstanceEnvironment instanceEnvironment,
    fmi3LogMessageCallback logMessage, fmi3ClockUpdateCallback clockUpdate,
    fmi3LockPreemptionCallback lockPreemption, fmi3UnlockPreemptionCallback unlockPreemption);
typedef void fmi3FreeInstanceTYPE(fmi3Instance instance);
typedef fmi3Status fmi3EnterInitializationModeTYPE(fmi3Instance instance,
                                                   fmi3Boolean toleranceDefined,
                                                   fmi3Float64 tolerance, fmi3Float64 startTime,
                                                   fmi3Boolean stopTimeDefined,
                                                   fmi3Float64 stopTime);
typedef fmi3Status fmi3ExitInitializationModeTYPE(fmi3Instance instance);
typedef fmi3Status fmi3EnterEventModeTYPE(fmi3Instance instance);
typedef fmi3Status fmi3TerminateTYPE(fmi3Instance instance);
typedef fmi3Status fmi3ResetTYPE(fmi3Instance instance);

#define FOOTFALL_FMI3_GETSET(T, N)                                                          \
  typedef fmi3Status fmi3Get##N##TYPE(fmi3Instance instance,                                \
                                      const fmi3ValueReference valueReferences[],           \
                                      size_t nValueReferences, T values[], size_t nValues); \
  typedef fmi3Status fmi3Set##N##TYPE(fmi3Instance instance,                                \
                                      const fmi3ValueReference valueReferences[],           \
                                      size_t nValueReferences, const T values[],            \
                                      size_t nValues);
FOOTFALL_FMI3_GETSET(fmi3Float32, Float32)
FOOTFALL_FMI3_GETSET(fmi3Float64, Float64)
FOOTFALL_FMI3_GETSET(fmi3Int8, Int8)
FOOTFALL_FMI3_GETSET(fmi3UInt8, UInt8)
FOOTFALL_FMI3_GETSET(fmi3Int16, Int16)
FOOTFALL_FMI3_GETSET(fmi3UInt16, UInt16)
FOOTFALL_FMI3_GETSET(fmi3Int32, Int32)
FOOTFALL_FMI3_GETSET(fmi3UInt32, UInt32)
FOOTFALL_FMI3_GETSET(fmi3Int64, Int64)
FOOTFALL_FMI3_GETSET(fmi3UInt64, UInt64)
FOOTFALL_FMI3_GETSET(fmi3Boolean, Boolean)
FOOTFALL_FMI3_GETSET(fmi3String, String)
#undef FOOTFALL_FMI3_GETSET

typedef fmi3Status fmi3GetBinaryTYPE(fmi3Instance instance,
                                     const fmi3ValueReference valueReferences[],
                                     size_t nValueReferences, size_t valueSizes[],
                                     fmi3Binary values[], size_t nValues);
typedef fmi3Status fmi3SetBinaryTYPE(fmi3Instance instance,
                                     const fmi3ValueReference valueReferences[],
                                     size_t nValueReferences, const size_t valueSizes[],
                                     const fmi3Binary values[], size_t nValues);
typedef fmi3Status fmi3GetClockTYPE(fmi3Instance instance,
                                    const fmi3ValueReference valueReferences[],
                                    size_t nValueReferences, fmi3Clock values[]);
typedef fmi3Status fmi3SetClockTYPE(fmi3Instance instance,
                                    const fmi3ValueReference valueReferences[],
                                    size_t nValueReferences, const fmi3Clock values[]);

typedef fmi3Status fmi3GetNumberOfVariableDependenciesTYPE(fmi3Instance instance,
                                                           fmi3ValueReference valueReference,
                                                           size_t* nDependencies);
typedef fmi3Status fmi3GetVariableDependenciesTYPE(
    fmi3Instance instance, fmi3ValueReference dependent, size_t elementIndicesOfDependent[],
    fmi3ValueReference independents[], size_t elementIndicesOfIndependents[],
    fmi3DependencyKind dependencyKinds[], size_t nDependencies);

typedef fmi3Status fmi3GetFMUStateTYPE(fmi3Instance instance, fmi3FMUState* FMUState);
typedef fmi3Status fmi3SetFMUStateTYPE(fmi3Instance instance, fmi3FMUState FMUState);
typedef fmi3Status fmi3FreeFMUStateTYPE(fmi3Instance instance, fmi3FMUState* FMUState);
typedef fmi3Status fmi3SerializedFMUStateSizeTYPE(fmi3Instance instance, fmi3FMUState FMUState,
                                                  size_t* size);
typedef fmi3Status fmi3SerializeFMUStateTYPE(fmi3Instance instance, fmi3FMUState FMUState,
                                             fmi3Byte serializedState[], size_t size);
typedef fmi3Status fmi3DeserializeFMUStateTYPE(fmi3Instance instance,
                                               const fmi3Byte serializedState[], size_t size,
                                               fmi3FMUState* FMUState);

typedef fmi3Status fmi3GetDirectionalDerivativeTYPE(
    fmi3Instance instance, const fmi3ValueReference unknowns[], size_t nUnknowns,
    const fmi3ValueReference knowns[], size_t nKnowns, const fmi3Float64 seed[], size_t nSeed,
    fmi3Float64 sensitivity[], size_t nSensitivity);
typedef fmi3Status fmi3GetAdjointDerivativeTYPE(
    fmi3Instance instance, const fmi3ValueReference unknowns[], size_t nUnknowns,
    const fmi3ValueReference knowns[], size_t nKnowns, const fmi3Float64 seed[], size_t nSeed,
    fmi3Float64 sensitivity[], size_t nSensitivity);

typedef fmi3Status fmi3EnterConfigurationModeTYPE(fmi3Instance instance);
typedef fmi3Status fmi3ExitConfigurationModeTYPE(fmi3Instance instance);

/* ---- clocks ---- */
typedef fmi3Status fmi3GetIntervalDecimalTYPE(fmi3Instance instance,
                                              const fmi3ValueReference valueReferences[],
                                              size_t nValueReferences, fmi3Float64 intervals[],
                                              fmi3IntervalQualifier qualifiers[]);
typedef fmi3Status fmi3GetIntervalFractionTYPE(fmi3Instance instance,
                                               const fmi3ValueReference valueReferences[],
                                               size_t nValueReferences, fmi3UInt64 counters[],
                                               fmi3UInt64 resolutions[],
                                               fmi3IntervalQualifier qualifiers[]);
typedef fmi3Status fmi3GetShiftDecimalTYPE(fmi3Instance instance,
                                           const fmi3ValueReference valueReferences[],
                                           size_t nValueReferences, fmi3Float64 shifts[]);
typedef fmi3Status fmi3GetShiftFractionTYPE(fmi3Instance instance,
                                            const fmi3ValueReference valueReferences[],
                                            size_t nValueReferences, fmi3UInt64 counters[],
                                            fmi3UInt64 resolutions[]);
typedef fmi3Status fmi3SetIntervalDecimalTYPE(fmi3Instance instance,
                                              const fmi3ValueReference valueReferences[],
                                              size_t nValueReferences,
                                              const fmi3Float64 intervals[]);
typedef fmi3Status fmi3SetIntervalFractionTYPE(fmi3Instance instance,
                                               const fmi3ValueReference valueReferences[],
                                               size_t nValueReferences,
                                               const fmi3UInt64 counters[],
                                               const fmi3UInt64 resolutions[]);
typedef fmi3Status fmi3SetShiftDecimalTYPE(fmi3Instance instance,
                                           const fmi3ValueReference valueReferences[],
                                           size_t nValueReferences, const fmi3Float64 shifts[]);
typedef fmi3Status fmi3SetShiftFractionTYPE(fmi3Instance instance,
                                            const fmi3ValueReference valueReferences[],
                                            size_t nValueReferences,
                                            const fmi3UInt64 counters[],
                                            const fmi3UInt64 resolutions[]);
typedef fmi3Status fmi3EvaluateDiscreteStatesTYPE(fmi3Instance instance);
typedef fmi3Status fmi3UpdateDiscreteStatesTYPE(fmi3Instance instance,
                                                fmi3Boolean* discreteStatesNeedUpdate,
                                                fmi3Boolean* terminateSimulation,
                                                fmi3Boolean* nominalsOfContinuousStatesChanged,
                                                fmi3Boolean* valuesOfContinuousStatesChanged,
                                                fmi3Boolean* nextEventTimeDefined,
                                                fmi3Float64* nextEventTime);

/* ---- model exchange ---- */
typedef fmi3Status fmi3EnterContinuousTimeModeTYPE(fmi3Instance instance);
typedef fmi3Status fmi3CompletedIntegratorStepTYPE(fmi3Instance instance,
                                                   fmi3Boolean noSetFMUStatePriorToCurrentPoint,
                                                   fmi3Boolean* enterEventMode,
                                                   fmi3Boolean* terminateSimulation);
typedef fmi3Status fmi3SetTimeTYPE(fmi3Instance instance, fmi3Float64 time);
typedef fmi3Status fmi3SetContinuousStatesTYPE(fmi3Instance instance,
                                               const fmi3Float64 continuousStates[],
                                               size_t nContinuousStates);
typedef fmi3Status fmi3GetContinuousStateDerivativesTYPE(fmi3Instance instance,
                                                         fmi3Float64 derivatives[],
                                                         size_t nContinuousStates);
typedef fmi3Status fmi3GetEventIndicatorsTYPE(fmi3Instance instance,
                                              fmi3Float64 eventIndicators[],
                                              size_t nEventIndicators);
typedef fmi3Status fmi3GetContinuousStatesTYPE(fmi3Instance instance,
                                               fmi3Float64 continuousStates[],
                                               size_t nContinuousStates);
typedef fmi3Status fmi3GetNominalsOfContinuousStatesTYPE(fmi3Instance instance,
                                                         fmi3Float64 nominals[],
                                                         size_t nContinuousStates);
typedef fmi3Status fmi3GetNumberOfEventIndicatorsTYPE(fmi3Instance instance,
                                                      size_t* nEventIndicators);
typedef fmi3Status fmi3GetNumberOfContinuousStatesTYPE(fmi3Instance instance,
                                                       size_t* nContinuousStates);

/* ---- co-simulation ---- */
typedef fmi3Status fmi3EnterStepModeTYPE(fmi3Instance instance);
typedef fmi3Status fmi3GetOutputDerivativesTYPE(fmi3Instance instance,
                                                const fmi3ValueReference valueReferences[],
                                                size_t nValueReferences,
                                                const fmi3Int32 orders[], fmi3Float64 values[],
                                                size_t nValues);
typedef fmi3Status fmi3DoStepTYPE(fmi3Instance instance, fmi3Float64 currentCommunicationPoint,
                                  fmi3Float64 communicationStepSize,
                                  fmi3Boolean noSetFMUStatePriorToCurrentPoint,
                                  fmi3Boolean* eventHandlingNeeded,
                                  fmi3Boolean* terminateSimulation, fmi3Boolean* earlyReturn,
                                  fmi3Float64* lastSuccessfulTime);

/* ---- scheduled execution ---- */
typedef fmi3Status fmi3ActivateModelPartitionTYPE(fmi3Instance instance,
                                                  fmi3ValueReference clockReference,
                                                  fmi3Float64 activationTime);

/* The exported functions. */
#define FOOTFALL_FMI3_DECLARE(name) FOOTFALL_FMI3_EXPORT name##TYPE name;
FOOTFALL_FMI3_DECLARE(fmi3GetVersion)
FOOTFALL_FMI3_DECLARE(fmi3SetDebugLogging)
FOOTFALL_FMI3_DECLARE(fmi3InstantiateModelExchange)
FOOTFALL_FMI3_DECLARE(fmi3InstantiateCoSimulation)
FOOTFALL_FMI3_DECLARE(fmi3InstantiateScheduledExecution)
FOOTFALL_FMI3_DECLARE(fmi3FreeInstance)
FOOTFALL_FMI3_DECLARE(fmi3EnterInitializationMode)
FOOTFALL_FMI3_DECLARE(fmi3ExitInitializationMode)
FOOTFALL_FMI3_DECLARE(fmi3EnterEventMode)
FOOTFALL_FMI3_DECLARE(fmi3Terminate)
FOOTFALL_FMI3_DECLARE(fmi3Reset)
FOOTFALL_FMI3_DECLARE(fmi3GetFloat32)
FOOTFALL_FMI3_DECLARE(fmi3GetFloat64)
FOOTFALL_FMI3_DECLARE(fmi3GetInt8)
FOOTFALL_FMI3_DECLARE(fmi3GetUInt8)
FOOTFALL_FMI3_DECLARE(fmi3GetInt16)
FOOTFALL_FMI3_DECLARE(fmi3GetUInt16)
FOOTFALL_FMI3_DECLARE(fmi3GetInt32)
FOOTFALL_FMI3_DECLARE(fmi3GetUInt32)
FOOTFALL_FMI3_DECLARE(fmi3GetInt64)
FOOTFALL_FMI3_DECLARE(fmi3GetUInt64)
FOOTFALL_FMI3_DECLARE(fmi3GetBoolean)
FOOTFALL_FMI3_DECLARE(fmi3GetString)
FOOTFALL_FMI3_DECLARE(fmi3GetBinary)
FOOTFALL_FMI3_DECLARE(fmi3GetClock)
FOOTFALL_FMI3_DECLARE(fmi3SetFloat32)
FOOTFALL_FMI3_DECLARE(fmi3SetFloat64)
FOOTFALL_FMI3_DECLARE(fmi3SetInt8)
FOOTFALL_FMI3_DECLARE(fmi3SetUInt8)
FOOTFALL_FMI3_DECLARE(fmi3SetInt16)
FOOTFALL_FMI3_DECLARE(fmi3SetUInt16)
FOOTFALL_FMI3_DECLARE(fmi3SetInt32)
FOOTFALL_FMI3_DECLARE(fmi3SetUInt32)
FOOTFALL_FMI3_DECLARE(fmi3SetInt64)
FOOTFALL_FMI3_DECLARE(fmi3SetUInt64)
FOOTFALL_FMI3_DECLARE(fmi3SetBoolean)
FOOTFALL_FMI3_DECLARE(fmi3SetString)
FOOTFALL_FMI3_DECLARE(fmi3SetBinary)
FOOTFALL_FMI3_DECLARE(fmi3SetClock)
FOOTFALL_FMI3_DECLARE(fmi3GetNumberOfVariableDependencies)
FOOTFALL_FMI3_DECLARE(fmi3GetVariableDependencies)
FOOTFALL_FMI3_DECLARE(fmi3GetFMUState)
FOOTFALL_FMI3_DECLARE(fmi3SetFMUState)
FOOTFALL_FMI3_DECLARE(fmi3FreeFMUState)
FOOTFALL_FMI3_DECLARE(fmi3SerializedFMUStateSize)
FOOTFALL_FMI3_DECLARE(fmi3SerializeFMUState)
FOOTFALL_FMI3_DECLARE(fmi3DeserializeFMUState)
FOOTFALL_FMI3_DECLARE(fmi3GetDirectionalDerivative)
FOOTFALL_FMI3_DECLARE(fmi3GetAdjointDerivative)
FOOTFALL_FMI3_DECLARE(fmi3EnterConfigurationMode)
FOOTFALL_FMI3_DECLARE(fmi3ExitConfigurationMode)
FOOTFALL_FMI3_DECLARE(fmi3GetIntervalDecimal)
FOOTFALL_FMI3_DECLARE(fmi3GetIntervalFraction)
FOOTFALL_FMI3_DECLARE(fmi3GetShiftDecimal)
FOOTFALL_FMI3_DECLARE(fmi3GetShiftFraction)
FOOTFALL_FMI3_DECLARE(fmi3SetIntervalDecimal)
FOOTFALL_FMI3_DECLARE(fmi3SetIntervalFraction)
FOOTFALL_FMI3_DECLARE(fmi3SetShiftDecimal)
FOOTFALL_FMI3_DECLARE(fmi3SetShiftFraction)
FOOTFALL_FMI3_DECLARE(fmi3EvaluateDiscreteStates)
FOOTFALL_FMI3_DECLARE(fmi3UpdateDiscreteStates)
FOOTFALL_FMI3_DECLARE(fmi3EnterContinuousTimeMode)
FOOTFALL_FMI3_DECLARE(fmi3CompletedIntegratorStep)
FOOTFALL_FMI3_DECLARE(fmi3SetTime)
FOOTFALL_FMI3_DECLARE(fmi3SetContinuousStates)
FOOTFALL_FMI3_DECLARE(fmi3GetContinuousStateDerivatives)
FOOTFALL_FMI3_DECLARE(fmi3GetEventIndicators)
FOOTFALL_FMI3_DECLARE(fmi3GetContinuousStates)
FOOTFALL_FMI3_DECLARE(fmi3GetNominalsOfContinuousStates)
FOOTFALL_FMI3_DECLARE(fmi3GetNumberOfEventIndicators)
FOOTFALL_FMI3_DECLARE(fmi3GetNumberOfContinuousStates)
FOOTFALL_FMI3_DECLARE(fmi3EnterStepMode)
FOOTFALL_FMI3_DECLARE(fmi3GetOutputDerivatives)
FOOTFALL_FMI3_DECLARE(fmi3DoStep)
FOOTFALL_FMI3_DECLARE(fmi3ActivateModelPartition)
#undef FOOTFALL_FMI3_DECLARE

#ifdef __cplusplus
}
#endif

#endif /* FOOTFALL_FMI3_H */
