// The estimator FMU's FMI 2.0 shared library: the generic entry points for EstimatorModel.
#include "estimator_model.hpp"

namespace footfall::fmu {
using ExportedModel = EstimatorModel;
}  // namespace footfall::fmu

#include "fmi2_api_impl.hpp"
