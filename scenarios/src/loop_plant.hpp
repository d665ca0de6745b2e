// The master loop's plant (private to scenarios/): the in-process unit (model::SampledPlant)
// or the plant FMU through footfall's importer (fmu::FmuPlant), behind one sample / step
// contract (model/sampled_plant.hpp: sample k at t_k = k h; step(tau) holds tau over
// (t_k, t_k+1] and samples t_k+1). The FMU runs byte-identically to the in-process unit
// (tests/scenarios/plant_fmu_loop_test.cpp).
#pragma once

#include <Eigen/Core>
#include <any>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <vector>

#include "footfall/fmu/fmu_plant.hpp"
#include "footfall/model/plant.hpp"
#include "footfall/model/sampled_plant.hpp"
#include "footfall/scenarios/simulation.hpp"

namespace footfall::scenarios::detail {

namespace fm = footfall::model;

// The loop's plant: the in-process unit or the plant FMU, one sample / step contract
// (sampled_plant.hpp, fmu_plant.hpp). One virtual call per sample and step; neither allocates.
class LoopPlant {
 public:
  virtual ~LoopPlant() = default;
  virtual const fm::PlantSample& sample() const = 0;
  virtual void step(const Eigen::VectorXd& tau) = 0;
  virtual fm::IntegratorStats stats() const = 0;
  // The in-process plant's state (the arm's encoders read it); null for the FMU.
  virtual const fm::Plant* plant() const { return nullptr; }
  // The plant's state after its last sample (SampledPlant::save bytes, FmuPlant::Snapshot) and
  // its restore (std::invalid_argument for another backend's state); both need the backend's
  // history kept (SampledPlantOptions::snapshots, FmuPlantSettings::keep_state_history).
  virtual std::any save() = 0;
  virtual void restore(const std::any& state) = 0;
};

class InProcessPlant final : public LoopPlant {
 public:
  InProcessPlant(const fm::RobotModel& model, const Eigen::VectorXd& q0,
                 const fm::IntegratorConfig& integrator, const fm::SensorParams& sensors,
                 const fm::SampledPlantOptions& options)
      : unit_(model, q0, Eigen::VectorXd::Zero(model.nu()), integrator, sensors, options) {}
  const fm::PlantSample& sample() const override { return unit_.sample(); }
  void step(const Eigen::VectorXd& tau) override { unit_.step(tau); }
  fm::IntegratorStats stats() const override { return unit_.plant().stats(); }
  const fm::Plant* plant() const override { return &unit_.plant(); }
  std::any save() override { return unit_.save(); }
  void restore(const std::any& state) override {
    const auto* bytes = std::any_cast<std::vector<std::uint8_t>>(&state);
    if (bytes == nullptr) throw std::invalid_argument("plant: the state is not an in-process plant's");
    unit_.restore(bytes->data(), bytes->size());
  }

 private:
  fm::SampledPlant unit_;
};

class PlantFmu final : public LoopPlant {
 public:
  PlantFmu(const std::string& path, const fmu::FmuPlantSettings& settings) : fmu_(path, settings) {}
  const fm::PlantSample& sample() const override { return fmu_.sample(); }
  void step(const Eigen::VectorXd& tau) override { fmu_.step(tau); }
  fm::IntegratorStats stats() const override { return fmu_.stats(); }
  std::any save() override { return fmu_.save(); }
  void restore(const std::any& state) override {
    const auto* s = std::any_cast<fmu::FmuPlant::Snapshot>(&state);
    if (s == nullptr) throw std::invalid_argument("plant: the state is not a plant FMU's");
    fmu_.restore(*s);
  }

 private:
  fmu::FmuPlant fmu_;
};

// The plant cfg.plant_backend names, started at q0 (at rest). The FMU gets every plant setting
// as a parameter (throws std::invalid_argument for a robot with joints outside the legs), and
// keeps its state history when unit_options.snapshots asks the in-process one to.
std::unique_ptr<LoopPlant> make_loop_plant(const SimulationConfig& cfg,
                                           const fm::RobotDescription& robot,
                                           const fm::RobotModel& plant_model,
                                           const Eigen::VectorXd& q0,
                                           const fm::SampledPlantOptions& unit_options);

}  // namespace footfall::scenarios::detail
