// The plant as a unit of the master (unit.hpp, master.hpp; private to scenarios/), and the
// small torque units around it.
//
// PlantUnit: the loop's plant (loop_plant.hpp: the in-process model::SampledPlant or the
// plant FMU), no feedthrough.
//   outputs  measured  model::MeasuredSample  what the sensors read at t_k
//            truth     model::PlantSample     ground truth at t_k (and the measurement)   [truth]
//            state     model::Plant           the in-process plant itself (its q, u,
//                                             contacts() on demand; not with the FMU)     [truth]
//            arm       ArmEncoderSample       encoders of the joints outside the legs (a robot
//                                             with an arm, in process only; else empty)
//            tau_held  VectorXd[nj] in N m    the torques held over (t_k-1, t_k] (0 at k = 0)
//   input    tau       VectorXd[nj] in N m    held over (t_k, t_k+1] (read in update(k))
// (nj = 12 + n_arm: every joint of the model, legs first.)
// update(k) steps the plant: the next output(k + 1) is sample k + 1.
//
// TorqueMux: legs (VectorXd[12]) and arm (VectorXd[n_arm], n_arm >= 0) -> tau (VectorXd[nj])
// with the legs first, as the plant orders its joints. JointHoldUnit: the arm's joint PD
// (control::JointHold) on its encoders, arm -> tau (VectorXd[n_arm]).
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "footfall/control/joint_hold.hpp"
#include "footfall/model/plant.hpp"
#include "footfall/model/sampled_plant.hpp"
#include "footfall/model/sensors.hpp"
#include "footfall/scenarios/unit.hpp"
#include "loop_plant.hpp"

namespace footfall::scenarios::detail {

struct ArmEncoderSample {
  Eigen::VectorXd q, qd;  // [rad], [rad/s]
  bool qd_valid = false;  // no rate before the second sample
};

// Port descriptions shared by the units that connect to these.
PortInfo torque_port(int size);  // VectorXd[size] in N m

class PlantUnit final : public Unit {
 public:
  // `arm_encoders`: the encoders of model's joints outside the legs (extra_joint_encoders);
  // with any, the plant must be the in-process one. A failed step (update) rethrows the
  // plant's exception after noting it: step_failed().
  PlantUnit(std::unique_ptr<LoopPlant> plant, const model::RobotModel& model,
            model::JointEncoders arm_encoders, double h);

  TickResult output(long long k) override;
  std::unique_ptr<UnitState> save() override;
  void restore(const UnitState& state) override;
  void update(long long k) override;
  model::IntegratorStats stats() const { return plant_->stats(); }
  // model::named_step_limits of the in-process plant; empty for a plant FMU (which reports
  // only the five counters).
  std::vector<std::pair<std::string, long>> step_limits() const {
    const model::Plant* p = plant_->plant();
    return p ? model::named_step_limits(p->stats(), p->state_names())
             : std::vector<std::pair<std::string, long>>{};
  }
  bool step_failed() const { return step_failed_; }

 private:
  std::unique_ptr<LoopPlant> plant_;
  const model::RobotModel& model_;
  model::JointEncoders arm_encoders_;
  int n_arm_;
  bool step_failed_ = false;
  ArmEncoderSample arm_;
  Eigen::VectorXd tau_held_;
  const Eigen::VectorXd* tau_ = nullptr;
};

class TorqueMux final : public Unit {
 public:
  TorqueMux(int n_arm, double h);
  TickResult output(long long k) override;
  std::unique_ptr<UnitState> save() override;
  void restore(const UnitState& state) override;

 private:
  Eigen::VectorXd tau_;
  const Eigen::VectorXd* legs_ = nullptr;
  const Eigen::VectorXd* arm_ = nullptr;
};

class JointHoldUnit final : public Unit {
 public:
  JointHoldUnit(control::JointHold hold, double h);
  TickResult output(long long k) override;
  std::unique_ptr<UnitState> save() override;
  void restore(const UnitState& state) override;

 private:
  control::JointHold hold_;
  Eigen::VectorXd tau_;
  const ArmEncoderSample* arm_ = nullptr;
};

}  // namespace footfall::scenarios::detail
