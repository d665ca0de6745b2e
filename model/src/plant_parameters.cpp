// The plant's parameter table (plant_parameters.hpp): the rule across rows and validate().
#include "footfall/model/plant_parameters.hpp"

#include <stdexcept>
#include <string>

namespace footfall::model {

ModelOptions PlantParams::model_options(double gravity) const {
  ModelOptions o;
  o.gravity = gravity;
  o.joint_friction = joint_friction;
  o.rotors = rotors;
  o.actuator = actuator;
  o.joint_limit_scale = joint_limit_scale;
  return o;
}

void PlantParams::use_stated_encoder_counts(int stated) {
  if (!encoder_counts_given && stated > 0) sensors.encoder_counts_per_motor_rev = stated;
}

std::optional<PlantParamProblem> find_problem(const PlantParams& params) {
  if (auto problem = estimator::row_problem(plant_parameters(), params, std::optional<PlantGroup>{}))
    return problem;
  return find_cross_problem(params);
}

std::optional<PlantParamProblem> find_cross_problem(const PlantParams& params) {
  // The joint rates' low-pass: below Nyquist of the sample period (0 = off).
  const double f_max = 0.5 / params.sensors.dt;
  const double cutoff = params.sensors.velocity_cutoff_hz;
  if (!(cutoff < f_max)) {
    std::string rule = "< 0.5 / sample_period = ";
    rule += estimator::detail::format_number(f_max);
    rule += " Hz (Nyquist)";
    return PlantParamProblem{find_plant_parameter("sensors.velocity_cutoff_hz"), cutoff, rule};
  }
  return std::nullopt;
}

bool uniform_gear_ratios(const SensorParams& sensors) {
  for (std::size_t j = kJointsPerLeg; j < sensors.gear_ratio.size(); ++j)
    if (sensors.gear_ratio[j] != sensors.gear_ratio[j % kJointsPerLeg]) return false;
  return true;
}

void validate(const PlantParams& params) {
  std::string msg = "footfall::model: parameter ";
  if (const auto problem = find_problem(params)) {
    msg += problem->param->name;
    msg += " = ";
    msg += estimator::value_text(*problem->param, problem->value);
    msg += " is invalid: must be ";
    msg += problem->rule;
    throw std::invalid_argument(msg);
  }
  if (const auto bad = find_vector_problem(params)) {
    msg += *bad;
    throw std::invalid_argument(msg);
  }
}

std::optional<std::string> find_vector_problem(const PlantParams& params) {
  for (const PlantVectorDef& row : plant_vector_parameters()) {
    if (const auto bad = estimator::vector_problem(row, params)) {
      std::string msg(row.name);
      msg += '[';
      msg += std::to_string(bad->first);
      msg += "] = ";
      msg += estimator::detail::format_number(bad->second);
      msg += " is invalid: must be ";
      msg += estimator::detail::rule_text(estimator::ParamKind::kReal, row.range, row.unit, {});
      return msg;
    }
  }
  return std::nullopt;
}

}  // namespace footfall::model
