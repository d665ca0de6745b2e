#include "loop_plant.hpp"

#include <stdexcept>
#include <string>
#include <variant>

namespace footfall::scenarios::detail {

std::unique_ptr<LoopPlant> make_loop_plant(const SimulationConfig& cfg,
                                           const fm::RobotDescription& robot,
                                           const fm::RobotModel& plant_model,
                                           const Eigen::VectorXd& q0,
                                           const fm::SampledPlantOptions& unit_options) {
  if (cfg.plant_backend == PlantBackend::kInProcess)
    return std::make_unique<InProcessPlant>(plant_model, q0, cfg.plant.integrator, cfg.plant.sensors,
                                            unit_options);
  if (!robot.extra_joints.empty())
    throw std::invalid_argument(
        "scenario '" + cfg.name + "': plant: backend " +
        std::string(plant_backend_name(cfg.plant_backend)) + ": the robot " + robot.source +
        " has " + std::to_string(robot.extra_joints.size()) +
        " revolute joints outside the legs (first '" + robot.extra_joints.front().name +
        "'), the plant FMU only the 12 leg joints: run it with plant: {backend: in_process}");
  fmu::FmuPlantSettings s;
  s.urdf_file = cfg.urdf;
  s.legs = cfg.legs;
  s.params = cfg.plant;
  s.accelerometer_dynamics = unit_options.acceleration;
  for (int j = 0; j < fm::kNumJoints; ++j)
    s.stand_joints[static_cast<std::size_t>(j)] = cfg.nominal_joints[j];
  s.initial_clearance = cfg.initial_clearance;
  s.terrain = cfg.terrain;
  s.keep_state_history = unit_options.snapshots;  // what the FMU's states replay
  return std::make_unique<PlantFmu>(plant_fmu_file(cfg), s);
}

}  // namespace footfall::scenarios::detail
