estimator: {backend: fmi3, fmu: missing.fmu, observer: continuous}
