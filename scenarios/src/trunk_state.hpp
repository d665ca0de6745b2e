// The master loop's trunk-state source (private to scenarios/): in `kalman` mode the trunk
// position and velocity handed to the contact estimator and the controller come from
// estimator::StateEstimator (IMU + leg kinematics, each leg trusted by the contact
// estimator's P(c) of the previous tick); in `truth_noise` mode they stay the sensors'
// truth-plus-white-noise stand-in (model/sensors.hpp).
#pragma once

#include <Eigen/Core>
#include <array>

#include "footfall/estimator/dynamics_terms.hpp"
#include "footfall/estimator/estimator.hpp"
#include "footfall/estimator/state_estimator.hpp"
#include "footfall/model/rigid_body_terms.hpp"
#include "footfall/model/robot_description.hpp"
#include "footfall/model/sensors.hpp"

namespace footfall::scenarios::detail {

class TrunkStateFilter {
 public:
  // robot: the estimator's (possibly mismatched) description; p_WB0: the odometry origin
  // (the robot starts where its estimate says, at rest).
  TrunkStateFilter(const model::RobotDescription& robot,
                   const estimator::StateEstimatorParams& params, double gravity,
                   const Eigen::Vector3d& p_WB0);

  // One sample: runs the filter on the measured IMU, accelerometer and encoders of `meas`
  // (possibly corrupted by fault injection: the filter then refuses the sample and holds),
  // then replaces meas.p_WB, meas.v_WB by its estimate, except for entries a fault made
  // non-finite (a trunk-group fault still reaches the estimator as a fault).
  void apply(double t_s, model::MeasuredSample& meas);
  // The contact estimator's output of this tick: its P(c) becomes the next tick's trust.
  void set_trust(const estimator::EstimatorOutput& est);

  const estimator::StateEstimator& filter() const { return filter_; }

 private:
  // Rolling foot spheres: the stance foot point moves at omega_K x (rho z_W) (World z as the
  // ground normal: the robot does not know the terrain). Per leg: the three joint bodies'
  // fixed rotations in their parents and axes, the foot radius rho.
  void rolling_velocities(const model::MeasuredSample& meas, const Eigen::Vector3d& w_W);
  struct LegChain {
    std::array<Eigen::Matrix3d, 3> R_PJ;
    std::array<Eigen::Vector3d, 3> axis;
    double radius = 0.0;
  };
  bool rolling_ = false;  // the legs are chains trunk -> abad -> hip -> knee
  std::array<LegChain, estimator::kNumLegs> chains_{};
  model::RigidBodyTerms terms_;
  estimator::StateEstimator filter_;
  estimator::DynamicsTerms dyn_;
  estimator::StateEstimatorInput in_;
  Eigen::VectorXd q_, u_, tau_;
  std::array<double, estimator::kNumLegs> trust_{};
};

}  // namespace footfall::scenarios::detail
