// The trunk-state source of the estimator box (shared by the in-process estimator, the FMU
// and so the master loop; formerly private to scenarios/): estimator::StateEstimator (a linear
// Kalman filter over trunk position, velocity, foot positions and the accelerometer bias;
// state_estimator.hpp) run on one SensorSample's IMU (quat_WB, w_B, f_B) and encoders (q, qd)
// with each leg trusted by the contact estimator's fused P(c) of the previous tick. Its
// estimate replaces the sample's p_WB, v_WB before the contact estimator sees it, except for
// entries that are already non-finite (a trunk-group sensor fault then still reaches the
// contact estimator as a fault, exactly as without the filter).
//
// Leg kinematics: r_i, rdot_i from the estimator's RigidBodyTerms at the measured attitude
// (the trunk position and velocity do not enter: foot positions relative to the trunk); the
// stance foot point of a foot sphere of radius rho moves at omega_K x (rho z_W) (World z as
// the ground normal: the robot does not know the terrain). A sample without a usable attitude
// (norm outside (0.5, 2), non-finite) or with non-finite encoders is not given to the filter:
// it holds and bridges the gap at the next usable sample.
//
// Value type: a copy is a full snapshot (for checkpoints); serialize() / deserialize() carry
// the filter's state and the trust of the next tick.
#pragma once

#include <Eigen/Core>
#include <array>
#include <span>
#include <vector>

#include "footfall/estimator/dynamics_terms.hpp"
#include "footfall/estimator/estimator.hpp"
#include "footfall/estimator/state_estimator.hpp"
#include "footfall/fmu/sensor_estimator.hpp"
#include "footfall/model/rigid_body_terms.hpp"
#include "footfall/model/robot_description.hpp"

namespace footfall::fmu {

class TrunkStateFilter {
 public:
  // robot: the estimator's description (its rotors do not matter: kinematics only);
  // p_WB0: the odometry origin (the robot starts where its estimate says, at rest) [m].
  TrunkStateFilter(const model::RobotDescription& robot,
                   const estimator::StateEstimatorParams& params, double gravity,
                   const Eigen::Vector3d& p_WB0);

  // One sample at t_s: runs the filter, then replaces sample.p_WB, sample.v_WB by its
  // estimate (finite entries only; header).
  void apply(double t_s, SensorSample& sample);
  // The contact estimator's output of this tick: its P(c) becomes the next tick's trust.
  void set_trust(const estimator::EstimatorOutput& est);
  // The same from a trust per leg in [0, 1] (an estimator without P(c): its s_hat as 0 / 1).
  void set_trust(const std::array<double, estimator::kNumLegs>& trust) { trust_ = trust; }

  const estimator::StateEstimator& filter() const { return filter_; }

  // The filter's state (StateEstimator::serialize) followed by the four trusts.
  std::vector<double> serialize() const;
  // Throws std::invalid_argument on a snapshot of another size or parameters.
  void deserialize(std::span<const double> state);

 private:
  void rolling_velocities(const Eigen::Quaterniond& quat_WB, const JointVector& q,
                          const JointVector& qd, const Eigen::Vector3d& w_W);
  struct LegChain {
    std::array<Eigen::Matrix3d, 3> R_PJ;
    std::array<Eigen::Vector3d, 3> axis;
  };  // (each foot's radius: in_.foot_radius)
  bool rolling_ = false;  // the legs are chains trunk -> abad -> hip -> knee
  std::array<LegChain, estimator::kNumLegs> chains_{};
  model::RigidBodyTerms terms_;
  estimator::StateEstimator filter_;
  estimator::DynamicsTerms dyn_;
  estimator::StateEstimatorInput in_;
  Eigen::VectorXd q_, u_, tau_;
  std::array<double, estimator::kNumLegs> trust_{};
};

}  // namespace footfall::fmu
