// Signal files for checking the estimator FMU in another tool (`footfall run FILE
// --fmu-inputs DIR`): per run (scenario x mode) of a simulation that recorded its estimator
// inputs (SimulationConfig::record_estimator_inputs), in the formats fmusim (Reference-FMUs)
// and FMPy read, all numbers with round-trip precision (%.17g), time k * dt exactly as the
// master loop samples:
//   <stem>.fmi2.csv        time, then one column per FMI 2 input scalar (q_joint[0], ...,
//                          s_phi[3] as 0 / 1), one row per sample
//   <stem>.fmi3.csv        the same with one column per FMI 3 input array (its elements
//                          separated by spaces, as fmusim reads arrays)
//   <stem>.outputs.csv     time, then every output scalar (FMI 2 names) of the in-process
//                          estimator on those samples: what the FMU must give at each t
//   <stem>.parameters.txt  name = value of every FMU parameter for this run (start values
//                          for the importer; e.g. start_in_stance = 1: the robot starts
//                          standing), as fmusim --start-value / FMPy start_values take them
// Only runs whose estimator model the FMU holds can be checked this way: the embedded
// Cheetah 3 URDF without a model mismatch (fmu_signals_supported says why not).
#pragma once

#include <string>
#include <vector>

#include "footfall/scenarios/simulation.hpp"

namespace footfall::scenarios {

// "" if the FMU computes this run's estimator; otherwise the reason it cannot.
std::string fmu_signals_unsupported(const SimulationConfig& cfg);

// Writes the four files (each whole or absent) and returns their paths. Throws
// std::runtime_error naming the path on a write error, std::invalid_argument if the result
// has no recorded estimator inputs.
std::vector<std::string> write_fmu_signals(const SimulationConfig& cfg, const SimulationResult& res,
                                           const std::string& dir, const std::string& stem);

}  // namespace footfall::scenarios
