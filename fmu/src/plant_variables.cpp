// The plant FMU's table-derived data: its instantiation token and the texts the generator
// writes around the table.
#include "footfall/fmu/plant_variables.hpp"

namespace footfall::fmu {

std::string plant_instantiation_token() {
  static const std::string token = table_token(kPlantVariables, "footfall-plant-fmu/1");
  return token;
}

const ModelInfo& plant_model_info() {
  static const ModelInfo info{
      .title = "footfall plant FMU",
      .description =
          "footfall quadruped plant: a Simbody multibody robot from a URDF (rotors, MIT's "
          "actuator model, joint friction and limits), penalty foot contact with Coulomb "
          "friction on flat ground or a terrain file's (steps, slopes, rough ground, boxes), "
          "integrated by SUNDIALS CVODE between samples, and its "
          "sensors (quantized encoders, measured torque, IMU, noisy trunk position and "
          "velocity). Joint torques in, held over each step; sensor signals and ground truth "
          "(true_*) out.",
      .conventions =
          "Time convention (the standard co-simulation model, no direct feedthrough): the\n"
          "outputs at the communication point t = startTime + k * sample_period are sample k\n"
          "of the plant (sample 0 after exitInitializationMode: the robot at rest in the pose\n"
          "stand_joints, its lowest foot initial_clearance above the ground). The torques\n"
          "tau_joint set at t are held over (t, t + h] by doStep(t, h), which integrates the\n"
          "plant and samples it at t + h. h must equal the parameter sample_period (fixed\n"
          "step) and t the previous point plus its step; otherwise an error with a message.\n"
          "Rows named true_* are ground truth, for validation only. The FMU state holds the\n"
          "torque history since the start (replayed on restore) unless\n"
          "integrator.restart_at_samples is true.\n",
      .table_source = "fmu/include/footfall/fmu/plant_variables.hpp",
      .variables = kPlantVariables,
      .log_descriptions = {"(none: the plant has no events)",
                           "Every FMI call on an instance, by function name", "Warnings",
                           "Discarded steps",
                           "Errors: refused calls, bad arguments, failed "
                           "initialization, failed integration",
                           "Fatal errors"},
      .instantiation_token = &plant_instantiation_token,
      .default_step = plant_var(PlantVar::kSamplePeriod).start,
      .direct_feedthrough = false,
  };
  return info;
}

}  // namespace footfall::fmu
