// The master loop's trunk-state source (private to scenarios/): in `kalman` mode the trunk
// position and velocity handed to the contact estimator and the controller come from
// fmu::TrunkStateFilter (estimator::StateEstimator on the IMU + leg kinematics, each leg
// trusted by the contact estimator's P(c) of the previous tick; the same code the estimator
// FMU runs with trunk_state_source = 1); in `truth_noise` mode they stay the sensors'
// truth-plus-white-noise stand-in (model/sensors.hpp). This adapter only maps the sensors'
// MeasuredSample onto the filter's SensorSample and back.
#pragma once

#include <Eigen/Core>

#include "footfall/estimator/estimator.hpp"
#include "footfall/estimator/state_estimator.hpp"
#include "footfall/fmu/trunk_state_filter.hpp"
#include "footfall/model/robot_description.hpp"
#include "footfall/model/sensors.hpp"

namespace footfall::scenarios::detail {

class TrunkStateFilter {
 public:
  // robot: the estimator's (possibly mismatched) description; p_WB0: the odometry origin
  // (the robot starts where its estimate says, at rest).
  TrunkStateFilter(const model::RobotDescription& robot,
                   const estimator::StateEstimatorParams& params, double gravity,
                   const Eigen::Vector3d& p_WB0)
      : filter_(robot, params, gravity, p_WB0) {}

  // One sample: runs the filter on the measured IMU, accelerometer and encoders of `meas`
  // (possibly corrupted by fault injection: the filter then refuses the sample and holds),
  // then replaces meas.p_WB, meas.v_WB by its estimate, except for entries a fault made
  // non-finite (a trunk-group fault still reaches the estimator as a fault).
  void apply(double t_s, model::MeasuredSample& meas);
  // The contact estimator's output of this tick: its P(c) becomes the next tick's trust.
  void set_trust(const estimator::EstimatorOutput& est) { filter_.set_trust(est); }
  void set_trust(const std::array<double, estimator::kNumLegs>& trust) { filter_.set_trust(trust); }

  const estimator::StateEstimator& filter() const { return filter_.filter(); }

 private:
  fmu::TrunkStateFilter filter_;
  fmu::SensorSample sample_;
};

}  // namespace footfall::scenarios::detail
