// The plant FMU's model: the hooks Slave<PlantModel> (slave.hpp) calls, around
// model::SampledPlant (sampled_plant.hpp: Plant + Sensors on the grid t_k = k h).
//
// Time / sample convention (the plant's part of slave.hpp's; also in the FMU's documentation):
//   * No direct feedthrough: the outputs at the communication point t_k = startTime + k h are
//     sample k of the plant (sensors and ground truth); they are available from
//     exitInitializationMode on (sample 0: the robot at rest in its initial pose) and do not
//     change when inputs are set.
//   * doStep(t_k, h) holds the torques set at t_k (tau_joint) over (t_k, t_k+1], integrates
//     the plant to t_k+1 and takes sample k+1. The plant's own clock is k h (it is
//     autonomous: startTime only shifts the FMU's time axis).
//   * An integration failure makes doStep return Error with CVODE's message (the instance is
//     then in the Error state; fmiReset or a saved FMU state recover).
//   * Parameters (robot, initial pose, ground, contact, drives, sensors, integrator) are read
//     by configure at exitInitializationMode; a bad one is an Error naming it. The URDF must
//     describe a quadruped with exactly the 12 leg joints (the FMU has 12 torque inputs).
// FMU state: "bit-identical after restore" is SampledPlant's (sampled_plant.hpp): after
// fmiSetFMUState(S) the outputs equal those at the save, and for the same later inputs and
// doSteps every later output equals the one the saved instance produced or would produce
// (tests/fmu/plant_fmu_test.cpp). The plant's part of the state is its torque history since the
// start, replayed on restore (CVODE's multistep history cannot be read or set through the
// SUNDIALS API): 14 doubles per sample, and a restore costs the simulated time since the
// start; with integrator.restart_at_samples both are one sample.
// keep_state_history = false (for importers that take no FMU states: no memory growing with
// the run) keeps no history, and an initialized plant then has no FMU state: getFMUState is
// refused (Error, logged naming keep_state_history; the instance is unchanged and runs on).
// Why refused and not a weaker state: without the history the only state that could be saved
// is (q, u, torques, sensors) at sample k, and restarting CVODE from it is not the run that
// continues from k (BDF's step-size and order history are lost; plant_snapshot_test shows the
// restart diverges), so the guarantee above would not hold and "restore" would silently mean
// something else. A refusal keeps the one meaning of an FMU state. The outputs do not depend
// on it (the history is only recorded, never read, while stepping). States of an instance not
// yet initialized (nothing configured) are kept either way.
// State blob (format 1): {configured (u8); if so: SampledPlant::save()'s bytes}.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "footfall/fmu/plant_variables.hpp"
#include "footfall/model/sampled_plant.hpp"
#include "slave.hpp"

namespace footfall::fmu {

class PlantModel {
 public:
  static constexpr const auto& kRows = kPlantVariables;
  using Values = PlantValues;
  static constexpr bool kDirectFeedthrough = false;
  static constexpr std::string_view kNoun = "plant";
  static constexpr std::string_view kStepSource = "its parameter sample_period";
  static constexpr std::uint32_t kStateFormat = 1;

  static std::string instantiation_token() { return plant_instantiation_token(); }
  static double step_size(const Values& v) { return v.f64[plant_slot(PlantVar::kSamplePeriod)]; }

  explicit PlantModel(const std::string& resource_dir);
  ~PlantModel();
  PlantModel(const PlantModel&) = delete;
  PlantModel& operator=(const PlantModel&) = delete;

  void configure(const Values& v);  // a fresh plant at sample 0; throws std::invalid_argument
  bool configured() const { return unit_ != nullptr; }
  void unconfigure();
  Status compute(double t, Values& v);  // publishes the current sample
  void uncompute() {}
  Status enter_step_mode(const SlaveBase& log, std::string_view fn, Status computed) const;
  Status step(const SlaveBase& log, std::string_view fn, double t, double h, Values& v);
  // Throws std::invalid_argument when configured with keep_state_history = false.
  void save(std::vector<std::uint8_t>& blob) const;
  void check_state(const Values& v, std::span<const std::uint8_t> blob) const;
  void restore(const Values& v, std::span<const std::uint8_t> blob);
  // Doubles the plant holds for FMU states (Plant::snapshot_history_size; 0 unconfigured).
  std::size_t history_size() const;

 private:
  struct Built;  // the robot model, its terrain and the plant unit for one parameter set
  std::unique_ptr<Built> build(const Values& v) const;  // throws on bad parameters
  bool same_parameters(const Values& v) const;

  std::string resource_dir_;
  std::unique_ptr<Built> built_;
  model::SampledPlant* unit_ = nullptr;  // built_'s unit (null when unconfigured)
};

}  // namespace footfall::fmu
