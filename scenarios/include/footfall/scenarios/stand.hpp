// The stand scenario: joint PD (plus a constant feed-forward that carries a quarter of the
// weight on each foot) holds the nominal pose while the robot drops from a small height onto
// the terrain and settles. The PD acts on the *measured* joint angles and differenced
// velocities (model/sensors.hpp), so it also exercises the sensor chain.
#pragma once

#include <atomic>

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "footfall/model/contact.hpp"
#include "footfall/model/plant.hpp"
#include "footfall/model/sensors.hpp"
#include "footfall/model/terrain.hpp"

namespace footfall::scenarios {

struct StandConfig {
  std::string urdf;            // empty: the embedded Cheetah 3 model
  double duration = 5.0;       // [s]
  double dt = 1e-3;            // sample period [s]
  double drop_height = 0.05;   // initial foot clearance above the ground [m]
  Eigen::Vector3d nominal_leg{0.0, -0.8, 1.6};  // (abad, hip, knee) for every leg [rad]
  double kp = 300.0;           // joint PD stiffness [N m/rad]
  double kd = 8.0;             // joint PD damping [N m s/rad]
  model::IntegratorConfig integrator;
  model::ContactParams contact;
  model::TerrainSpec terrain;
  model::SensorParams sensors;
  bool joint_friction = true;  // the URDF <dynamics> in the plant
  bool record_q = false;       // keep q at every sample in StandSummary::q_history
  void validate() const;       // throws std::invalid_argument naming the field
};

struct StandSummary {
  int samples = 0;
  double total_mass = 0;              // [kg]
  double final_normal_force = 0;      // sum of f_z over the feet at the end [N]
  double final_trunk_height = 0;      // [m]
  double height_drift = 0;            // |z(end) - z(settle)| [m], settle = duration / 2
  double horizontal_drift = 0;        // |xy(end) - xy(settle)| [m]
  double wall_seconds = 0;            // [s]
  model::IntegratorStats stats;
  std::vector<Eigen::VectorXd> q_history;  // when StandConfig::record_q
};

// Runs the scenario; writes the CSV trace to `trace_path` (atomically) when given.
// `samples_done` (may be null): samples simulated so far, for a progress display.
StandSummary run_stand(const StandConfig& config, const std::optional<std::string>& trace_path,
                       std::atomic<long long>* samples_done = nullptr);

}  // namespace footfall::scenarios
