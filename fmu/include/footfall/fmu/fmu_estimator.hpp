// The estimator run through an FMU (either version) with footfall's importer: the same
// per-tick role as the in-process estimator (SensorEstimator), so a scenario can choose
// "estimator: fmu". Inputs are the sensor-level signals (SensorSample), outputs an
// estimator::EstimatorOutput filled from the FMU's outputs (fields the FMU does not export:
// accepted / rejected counters, which are counted here).
//
// Time: the first update(t0) initializes the FMU with startTime = t0 and processes the sample
// in initialization mode; update k (k >= 1) must come at t0 + k * sample_period (within 1e-6
// periods) and runs doStep(t0 + (k - 1) * dt, dt), which the FMU processes as the sample at
// t0 + k * dt. For t0 = 0 the estimator sees exactly the times k * dt that an in-process
// caller passing k * dt uses, so the outputs are bit-identical.
//
// A sample with a non-finite value is not sent (FMI setters refuse NaN): the FMU is stepped
// with a zero quaternion instead, which its estimator refuses like the in-process one refuses
// NaN (status kRejectedNonFinite, outputs held, next sample continues).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "footfall/fmu/importer.hpp"
#include "footfall/fmu/sample_clock.hpp"
#include "footfall/fmu/sensor_estimator.hpp"
#include "footfall/fmu/signals.hpp"

namespace footfall::fmu {

class FmuEstimator final : public SensorEstimator {
 public:
  // Loads the FMU (an .fmu path) and sets every parameter from `params` (nu must be 18),
  // gravity and the URDF file name inside the FMU's resources/.
  FmuEstimator(const std::string& fmu_path, const estimator::EstimatorParams& params,
               double gravity = 9.81, const std::string& urdf = "cheetah3.urdf",
               LogHandler log = {});
  // Shares an already loaded FMU (several instances of one FMU).
  FmuEstimator(std::shared_ptr<const Fmu> fmu, const estimator::EstimatorParams& params,
               double gravity = 9.81, const std::string& urdf = "cheetah3.urdf",
               LogHandler log = {}, const std::string& instance_name = "estimator");
  ~FmuEstimator() override;

  const estimator::EstimatorOutput& update(double t_s, const SensorSample& sample) override;
  const estimator::EstimatorOutput& output() const override { return out_; }
  // Sets trunk_state_source = 1 and the kalman_* parameters (dt = sample_period and gravity
  // as given to the constructor); only before the first update().
  void use_trunk_filter(const estimator::StateEstimatorParams& params,
                        const Eigen::Vector3d& p_WB0) override;
  // The FMU's p_hat_WB, v_hat_WB of the last sample.
  const TrunkState& trunk_state() const override { return trunk_; }

  // The FMU's state (FMI get + serialize, so it also restores into another instance of the
  // same FMU) plus this wrapper's clock and last output.
  struct Snapshot {
    std::vector<std::uint8_t> fmu_state;
    double t0 = 0.0;
    std::uint64_t steps = 0;
    bool initialized = false;
    estimator::EstimatorOutput out;
    TrunkState trunk;
  };
  Snapshot save();
  // Deserializes and sets the FMU state (the FMI mode comes with it).
  void restore(const Snapshot& snapshot);
  // The same as a SensorEstimator::State.
  std::shared_ptr<const State> save_state() override;
  void restore_state(const State& state) override;

  // The FMU's rotor_model parameter (default armature); only before the first update().
  void set_rotor_model(model::RotorModel rotors);
  // Another robot than the FMU's own: `urdf_file` is copied into the unzipped resources/ folder
  // (as footfall_robot.urdf) and named by the urdf parameter ("": the FMU's own URDF), `legs`
  // sets robot.legs (as text) and robot.default_foot_radius. Only before the first update(); FmuError naming what failed.
  void use_robot(const std::string& urdf_file, const model::LegMapConfig& legs);

  FmuInstance& instance() { return *instance_; }
  bool initialized() const { return clock_.initialized; }
  std::uint64_t steps() const { return clock_.steps; }

 private:
  void set_parameters(const estimator::EstimatorParams& params, double gravity,
                      const std::string& urdf);
  void set_parameter(const ParameterValue& pv);
  void resolve_vrs();
  void send_inputs(const SensorSample& sample);
  void read_outputs();
  // FMI 3: the row's vr; FMI 2: vrs of name[0] .. name[n-1] (or name[i,j]).
  void add_vrs(std::vector<std::uint32_t>& vrs, const char* name, int n, int cols = 0) const;

  std::shared_ptr<const Fmu> fmu_;
  std::unique_ptr<FmuInstance> instance_;
  SampleClock clock_;
  estimator::EstimatorOutput out_;
  TrunkState trunk_;
  double gravity_ = 9.81;

  std::vector<std::uint32_t> in_f64_, in_bool_, out_f64_, out_i32_, out_bool_;
  std::vector<double> in_f64_values_, out_f64_values_;
  std::array<bool, 4> in_bool_values_{};
  std::vector<std::int32_t> out_i32_values_;
  std::unique_ptr<bool[]> out_bool_values_;
};

}  // namespace footfall::fmu
