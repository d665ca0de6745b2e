// The estimator FMU's variables as values of footfall's own types, one mapping for every
// user of the variable table outside the FMU binary: footfall's importer (FmuEstimator sets
// the parameters and sends the inputs this way) and the signal files `footfall run
// --fmu-inputs` writes for other tools (fmusim, FMPy). Element e of a row follows the table's
// element order (variables.hpp): FMI 2 scalar name[e], FMI 3 array element e.
//   Booleans are 0 / 1, Int32 values are exact in a double.
#pragma once

#include <string>
#include <vector>

#include "footfall/estimator/estimator.hpp"
#include "footfall/fmu/sensor_estimator.hpp"
#include "footfall/fmu/variables.hpp"

namespace footfall::fmu {

// Input row `id` (causality input), element e, of a sample.
double input_value(const SensorSample& s, Var id, int e);
// Output row `id` (causality output), element e, of an estimator output.
double output_value(const estimator::EstimatorOutput& out, Var id, int e);

// Every parameter of the table for these estimator parameters (the values FmuEstimator
// sets): number for Float64 / Int32 / Boolean rows, text for the String row.
struct ParameterValue {
  Var id;
  double number = 0.0;
  std::string text;
};
std::vector<ParameterValue> parameter_values(
    const estimator::EstimatorParams& p, double gravity, const std::string& urdf,
    model::RotorModel rotors = model::RotorModel::kArmature);

}  // namespace footfall::fmu
