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
#include "footfall/model/robot_description.hpp"

namespace footfall::fmu {

// Input row `id` (causality input), element e, of a sample.
double input_value(const SensorSample& s, Var id, int e);
// Output row `id` (causality output), element e, of an estimator output and the trunk state
// it used (p_hat_WB, v_hat_WB: SensorEstimator::trunk_state()).
double output_value(const estimator::EstimatorOutput& out, const TrunkState& trunk, Var id, int e);

// The trunk-state source of an FMU run: the internal Kalman filter with these parameters (dt
// and gravity come from sample_period and gravity) and this odometry origin.
struct KalmanSetup {
  estimator::StateEstimatorParams params;
  Eigen::Vector3d p_WB0 = Eigen::Vector3d::Zero();  // [m]
};

// Every parameter of the table for these estimator parameters (the values FmuEstimator
// sets): number for Float64 / Int32 / Boolean rows, text for the String row. kalman ==
// nullptr: trunk_state_source = 0 (the inputs) and the filter's rows at their defaults.
struct ParameterValue {
  Var id;
  double number = 0.0;
  std::string text;
};
// `legs`: robot.legs (as text, model/leg_map_text.hpp; throws std::invalid_argument for a map
// the text cannot spell) and robot.default_foot_radius.
std::vector<ParameterValue> parameter_values(
    const estimator::EstimatorParams& p, double gravity, const std::string& urdf,
    model::RotorModel rotors = model::RotorModel::kArmature, const KalmanSetup* kalman = nullptr,
    const model::LegMapConfig& legs = {});

}  // namespace footfall::fmu
