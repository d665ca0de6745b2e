// The closed loop's probe (private to scenarios/; loop_units.hpp has the wiring): it reads the
// ground truth and every unit's output at t_k and
//   - records the trace sample (simulation.hpp Sample), the controller FMU's trace and the
//     estimator's inputs with the true contact, as the run asks;
//   - keeps the per-leg sequences and masks the detection and force metrics are computed from
//     after the run (metrics.hpp), and the locomotion and trunk-state metrics as it goes;
//   - counts the estimator's refused samples and resyncs, and the joint-limit hits;
//   - ends the run (TickResult::kStop) when the robot falls (trunk below fall_height over the
//     ground, or |roll| / |pitch| over fall_angle_deg): a fall is a regular end of a run.
// finish() computes the metrics of the samples seen into the result.
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

#include "footfall/control/locomotion.hpp"
#include "footfall/estimator/estimator.hpp"
#include "footfall/fmu/sensor_estimator.hpp"
#include "footfall/model/plant.hpp"
#include "footfall/model/sampled_plant.hpp"
#include "footfall/model/terrain.hpp"
#include "footfall/scenarios/robot_defaults.hpp"
#include "footfall/scenarios/simulation.hpp"
#include "footfall/scenarios/unit.hpp"

namespace footfall::scenarios::detail {

class LoopProbe final : public Unit {
 public:
  // z0: the trunk's initial height over the ground [m]; n: the last sample.
  LoopProbe(const SimulationConfig& cfg, const model::RobotDescription& robot,
            const model::Terrain& terrain, double z0, bool fmu_controller, long long n,
            SimulationResult& res);
  TickResult output(long long k) override;
  std::unique_ptr<UnitState> save() override;
  void restore(const UnitState& state) override;
  // The metrics over the samples seen (after the run, whatever ended it).
  void finish();
  const JointLimitHits& limit_hits() const { return limit_hits_; }

 private:
  void record(long long k, double t, const Sample& sample);
  void accumulate(double t, const Sample& sample, const Eigen::Vector3d& p_WB, double ground);

  const SimulationConfig& cfg_;
  const model::RobotDescription& robot_;
  const model::Terrain& terrain_;
  double z0_;
  bool fmu_controller_;
  long long n_;
  int settle_samples_;
  SimulationResult& res_;

  std::array<std::vector<bool>, kNumLegs> s_true_, s_hat_seq_, s_phi_seq_, swing_mask_,
      settled_mask_, stance_mask_;
  std::array<long long, kNumLegs> last_contact_{};
  std::array<bool, kNumLegs> prev_s_phi_{};
  std::array<std::array<std::vector<Eigen::Vector3d>, estimator::kNumObserverKinds>, kNumLegs>
      f_obs_;
  std::array<std::vector<Eigen::Vector3d>, kNumLegs> f_true_;
  double x_settle_ = 0, t_settle_ = -1;
  Eigen::Vector3d se_p2_ = Eigen::Vector3d::Zero(), se_v2_ = Eigen::Vector3d::Zero();
  JointLimitHits limit_hits_;
  Eigen::VectorXd leg_joints_;

  const model::PlantSample* truth_ = nullptr;
  const model::MeasuredSample* measured_ = nullptr;
  const model::MeasuredSample* held_ = nullptr;
  const bool* faulted_ = nullptr;
  const control::GaitState* gait_ = nullptr;
  const estimator::EstimatorOutput* estimate_ = nullptr;
  const fmu::SensorSample* sensed_ = nullptr;
  const estimator::DynamicsTerms* const* terms_ = nullptr;
  const estimator::ObserverBank* bank_ = nullptr;
  const control::ControllerOutput* controller_ = nullptr;
  const fmu::JointVector* fmu_tau_ = nullptr;
  const int* clipped_ = nullptr;
};

}  // namespace footfall::scenarios::detail
