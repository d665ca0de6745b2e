// The stand scenario: joint PD (plus a constant feed-forward that carries a quarter of the
// weight on each foot) holds the nominal pose while the robot drops from a small height onto
// the terrain and settles. The PD acts on the *measured* joint angles and differenced
// velocities (model/sensors.hpp), so it also exercises the sensor chain.
//
// Robot-derived defaults (robot_defaults.hpp): for a URDF other than the embedded Cheetah 3,
// every value left unset (std::nullopt) below is derived from the robot: the nominal joints,
// kp, kd and the contact stiffness. Cheetah 3 keeps its
// hand-set values (0, -0.8, 1.6), 300 N m/rad, 8 N m s/rad, 1e5 N/m (which the scale laws
// reproduce).
//
// Pass/fail (StandSummary::failure, empty when it stood): at the end of the run
//  - the trunk is level (|roll|, |pitch| <= max_tilt_deg) and above fall_height over the
//    ground (the robot did not fall),
//  - every foot is in contact (the robot did not leave the ground),
//  - |sum f_z - m g| <= force_tolerance m g.
// The drift over the second half is reported, not judged (a short stand is still landing).
// The CLI exits 1 with the message when any fails.
#pragma once

#include <array>
#include <atomic>

#include <Eigen/Core>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "footfall/model/plant_parameters.hpp"
#include "footfall/model/contact.hpp"
#include "footfall/model/plant.hpp"
#include "footfall/model/sensors.hpp"
#include "footfall/model/terrain.hpp"
#include "footfall/scenarios/robot_defaults.hpp"

namespace footfall::scenarios {

struct StandConfig {
  std::string urdf;            // empty: the embedded Cheetah 3 model
  model::LegMapConfig legs;    // leg-map overrides (--legs)
  double duration = 5.0;       // [s]
  double dt = 1e-3;            // sample period [s]
  double drop_height = 0.05;   // initial foot clearance above the ground [m]
  // (abad, hip, knee) per leg, leg-major [rad]; nullopt: Cheetah 3's (0, -0.8, 1.6), or derived.
  std::optional<Eigen::Matrix<double, 12, 1>> nominal_joints;
  std::optional<double> kp;    // joint PD stiffness [N m/rad]; nullopt: 300, or derived
  std::optional<double> kd;    // joint PD damping [N m s/rad]; nullopt: 8, or derived
  // Joints outside the legs (an arm): held by their own PD (robot_defaults.hpp, extra_joint_hold).
  ExtraJointSettings extra_joints;
  double force_tolerance = 0.01;  // |sum f_z - m g| / (m g) at the end [-]
  double max_tilt_deg = 10.0;     // |roll|, |pitch| at the end [deg]
  std::optional<double> fall_height;  // trunk origin above the ground [m]; nullopt: derived
  // The plant's settings (plant_parameters.hpp: robot drives, contact, sensors, integrator).
  // The contact stiffness is derived from another robot unless contact_stiffness_given; the
  // encoders follow PlantParams' rule (given, else the URDF's, else 4096).
  model::PlantParams plant;
  bool contact_stiffness_given = false;
  model::TerrainSpec terrain;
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
  double ground_height = 0;           // terrain under the trunk at the end [m]
  double max_tilt_deg = 0;            // max(|roll|, |pitch|) at the end [deg]
  int feet_in_contact = 0;            // at the end
  // Joint limits (URDF <limit>, soft in the plant: model::JointLimit): samples with any joint
  // outside its limits, and the first such joint ("" if none).
  int limit_samples = 0;
  std::string first_limit_joint;
  double force_error = 0;             // (sum f_z - m g) / (m g) at the end [-]
  std::string failure;                // empty: stood; else what failed (the pass/fail above)
  Eigen::Matrix<double, 12, 1> nominal_joints = Eigen::Matrix<double, 12, 1>::Zero();  // used
  double kp = 0, kd = 0;              // used [N m/rad], [N m s/rad]
  control::JointHoldParams extra_hold;  // the extra joints' hold used (empty without any)
  double contact_stiffness = 0;       // used [N/m]
  int encoder_counts = 0;             // used, counts per motor revolution
  std::string encoder_counts_source;  // "scenario", "urdf" or "default" (robot_defaults.hpp)
  std::array<std::string, 4> leg_naming;  // per leg (RobotDescription::leg_naming)
  std::vector<std::string> warnings;  // the loader's
  double wall_seconds = 0;            // [s]
  model::IntegratorStats stats;
  std::vector<std::pair<std::string, long>> step_limits;  // model::named_step_limits
  std::vector<Eigen::VectorXd> q_history;  // when StandConfig::record_q
};

// Runs the scenario; writes the CSV trace to `trace_path` (atomically) when given.
// `samples_done` (may be null): samples simulated so far, for a progress display.
StandSummary run_stand(const StandConfig& config, const std::optional<std::string>& trace_path,
                       std::atomic<long long>* samples_done = nullptr);

}  // namespace footfall::scenarios
