// The plant FMU's FMI 2.0 shared library: the generic entry points for PlantModel.
#include "plant_model.hpp"

namespace footfall::fmu {
using ExportedModel = PlantModel;
}  // namespace footfall::fmu

#include "fmi2_api_impl.hpp"
