// The plant FMU (footfall_plant.fmu / footfall_plant_fmi3.fmu, plant_variables.hpp) on the
// importer side, with the loop's shape of model::SampledPlant (sampled_plant.hpp): a master
// steps it in place of the in-process unit.
//
// Time convention (the FMI co-simulation one, as the plant FMU documents it):
//   sample()   sample k at the communication point t_k = k h (h = sensors.dt), read from the
//              FMU's outputs after exitInitializationMode (k = 0) or after doStep(t_k-1, h):
//              measured = the sensor rows (q_joint, qd_joint, qd_valid, tau_measured, quat_WB,
//              w_B, f_B, p_WB, v_WB); truth = the true_* rows (truth.tau_cmd: the torques set
//              for the step that ended at t_k; truth.a_WB is not an output and stays 0);
//              contacts: f_W = true_f_W, normal_force = true_normal_force, penetration =
//              true_penetration, in_contact = penetration > 0 (contact.hpp's d > 0; the other
//              FootContact fields stay at their defaults); p_WF = true_p_WF. truth.t =
//              measured.t = k h, computed as SampledPlant computes it.
//   step(tau)  sets tau_joint (the 12 leg torques), calls doStep(t_k, h): the torques are held
//              over (t_k, t_k+1] and the outputs become sample k+1. Non-finite or missized
//              torques throw std::invalid_argument before the FMU is called (as the unit
//              refuses them); a step the FMU refuses throws FmuError quoting its message.
// stats(): the FMU's integrator_stats row (CVODE's counters since the start) at sample k.
//
// Parameters: every one of the FMU's is set by name from the settings (the plant table's rows
// by a loop over the table; a wrong or missing name, or a row of the wrong size, is an
// FmuError naming the FMU and the variable); what the parameters cannot say (gear ratios that
// differ between legs, the estimator-only armature rotors) is std::invalid_argument naming the
// field. The robot: urdf_file "" is the
// FMU's own resources/cheetah3.urdf; another file is copied into the unzipped resources/
// folder (as footfall_robot.urdf) and named by the urdf parameter; so is a terrain other than flat
// (footfall_terrain.txt, the terrain parameter). The FMU refuses robots with
// joints outside the 12 leg joints (its message is quoted). Construction ends in step mode.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "footfall/fmu/importer.hpp"
#include "footfall/model/contact.hpp"
#include "footfall/model/robot_description.hpp"
#include "footfall/model/plant.hpp"
#include "footfall/model/plant_parameters.hpp"
#include "footfall/model/terrain.hpp"
#include "footfall/model/sampled_plant.hpp"
#include "footfall/model/sensors.hpp"

namespace footfall::fmu {

struct FmuPlantSettings {
  std::string urdf_file;  // "" : the FMU's embedded Cheetah 3 (resources/cheetah3.urdf)
  // The FMU's robot.legs (as text, model/leg_map_text.hpp) and robot.default_foot_radius.
  model::LegMapConfig legs;
  // The plant table's rows (model/plant_parameters.hpp), each the FMU variable of its name;
  // params.sensors.dt is the FMU's sample_period, .seed its seed, .gravity its gravity.
  model::PlantParams params;
  bool accelerometer_dynamics = true;  // SampledPlantOptions::acceleration
  std::array<double, 12> stand_joints{0, -0.8, 1.6, 0, -0.8, 1.6, 0, -0.8, 1.6, 0, -0.8, 1.6};
  double initial_clearance = 0.001;  // [m]
  // The ground: flat is the FMU's ground_height; any other kind is written into the unzipped
  // resources/ folder as footfall_terrain.txt (model/terrain_text.hpp) and named by the FMU's
  // terrain parameter.
  model::TerrainSpec terrain;
  // The FMU's keep_state_history: needed by save() (the FMU's state replays its torque
  // history); off by default, so that memory does not grow with the run (the outputs are the
  // same either way).
  bool keep_state_history = false;
};

class FmuPlant {
 public:
  // Loads the FMU, instantiates it, sets its parameters, initializes it: sample 0.
  FmuPlant(const std::string& fmu_path, const FmuPlantSettings& settings);
  ~FmuPlant();
  FmuPlant(const FmuPlant&) = delete;
  FmuPlant& operator=(const FmuPlant&) = delete;

  double period() const { return h_; }
  int fmi_version() const;
  const std::string& path() const;
  const model::PlantSample& sample() const { return sample_; }
  void step(const Eigen::VectorXd& tau);
  const model::IntegratorStats& stats() const { return stats_; }

  // The FMU's state (FMI get + serialize: it also restores into another instance of the same
  // FMU with the same parameters) and this wrapper's last sample, stats and torques. save()
  // needs keep_state_history (else the FMU refuses: FmuError with its message).
  struct Snapshot {
    std::vector<std::uint8_t> fmu_state;
    model::PlantSample sample;
    model::IntegratorStats stats;
    std::vector<double> tau;
  };
  Snapshot save();
  void restore(const Snapshot& snapshot);

 private:
  void resolve_vrs();
  void set_parameters(const FmuPlantSettings& s);
  void read_sample(long long k);

  std::shared_ptr<const Fmu> fmu_;
  std::unique_ptr<FmuInstance> instance_;
  double h_ = 0;
  std::vector<std::uint32_t> tau_vrs_, out_f64_vrs_, qd_valid_vr_;
  std::vector<double> tau_values_, out_f64_;
  model::PlantSample sample_;
  model::IntegratorStats stats_;
};

}  // namespace footfall::fmu
