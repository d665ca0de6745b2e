// `footfall tune`: offline optimization of the contact models' parameters and covariances
// (paper Section V-A) with the paper's cost
//   J(chi) = (s - s_hat) W_c (s - s_hat) + (s - P(c)) W_n (s - P(c)),   W_c >> W_n,
// averaged over the samples (after each run's settle time) and the legs of a set of runs.
//
// The contact models do not change a timed-mode plant run (the controller follows s_phi), so
// each training run is simulated once in timed mode with record_estimator_inputs and replayed
// through fmu::InProcessEstimator once to get the model inputs of every sample and leg:
// (s_phi, phi, p_z, f_z). Those inputs do not depend on the contact-model parameters either
// (the momentum observer and the force map come before the models), so one evaluation of J
// runs estimator::ContactFusion::evaluate + estimator::Hysteresis over the cached inputs: the
// very functions Estimator::update calls, in the same order, so an evaluation gives the
// estimator's p_contact and s_hat bit for bit (tests/scenarios/tune_test.cpp checks this
// against a full InProcessEstimator replay and against the in-loop trace).
//
// Optimizer: NLopt, derivative-free, local (BOBYQA, Nelder-Mead or Sbplx), in a normalized
// space: each parameter is mapped affinely (means) or logarithmically (variances and
// covariances) onto [0, 1] between bounds; fixed start = the given parameters (Table I and
// the Section V-A covariances by default), fixed evaluation budget, no random restarts:
// deterministic for the same runs, options and binary.
#pragma once

#include <array>
#include <iosfwd>
#include <atomic>
#include <string>
#include <vector>

#include "footfall/estimator/contact_model.hpp"
#include "footfall/scenarios/metrics.hpp"
#include "footfall/scenarios/simulation.hpp"

namespace footfall::scenarios {

// The cached contact-model inputs of one recorded run.
struct TuneRun {
  std::string name;
  double dt = 1e-3;
  int settle_samples = 0;          // cost and metrics ignore samples k < settle_samples
  bool start_in_stance = true;     // initial hysteresis state (as in run_simulation)
  DetectionOptions detection;      // dt set from the run
  std::vector<std::array<bool, kNumLegs>> s_phi;
  std::vector<std::array<double, kNumLegs>> phi, p_z, f_z;
  std::vector<std::array<bool, kNumLegs>> s_true;
  size_t samples() const { return s_true.size(); }
};

// Replays the recorded inputs of `recorded` (run_simulation with record_estimator_inputs) of
// the config `cfg` through an InProcessEstimator built exactly like run_simulation's, and
// keeps the contact-model inputs. Throws std::invalid_argument if nothing was recorded.
TuneRun make_tune_run(const SimulationConfig& cfg, const SimulationResult& recorded);

// run_simulation(cfg) in timed mode with record_estimator_inputs (no trace), then
// make_tune_run.
TuneRun record_tune_run(SimulationConfig cfg);

enum class TuneAlgorithm { kBobyqa, kNelderMead, kSbplx };
std::string_view tune_algorithm_name(TuneAlgorithm a);  // "bobyqa", "neldermead", "sbplx"

struct TuneOptions {
  double w_c = 1.0;    // W_c: weight of the squared classifier error
  double w_n = 0.1;    // W_n: weight of the squared probability error (W_c >> W_n)
  int max_evals = 300; // evaluation budget (including the start)
  TuneAlgorithm algorithm = TuneAlgorithm::kSbplx;
  double initial_step = 0.1;  // in the normalized [0, 1] space
  bool tune_means = true;     // phase, height and force means (else only variances)
  bool tune_hysteresis = false;  // also on_level and the band on_level - off_level
};

struct TunedParams {
  estimator::ContactModelParams contact;
  estimator::HysteresisParams hysteresis;
};

// J and its parts over a set of runs (averaged over all samples after settle and all legs),
// and the detection metrics (after settle, all legs and runs).
struct ContactEvaluation {
  double cost = 0;              // w_c * classifier + w_n * probability
  double classifier_error = 0;  // mean (s - s_hat)^2 = 1 - accuracy
  double probability_error = 0; // mean (s - P(c))^2
  DetectionMetrics detection;
};

ContactEvaluation evaluate_contact(const std::vector<TuneRun>& runs, const TunedParams& params,
                                   const TuneOptions& options = {});

// P(c) and s_hat of every sample of one run (for the bit-for-bit tests and plots).
struct ContactReplay {
  std::vector<std::array<double, kNumLegs>> p_contact;
  std::vector<std::array<bool, kNumLegs>> s_hat;
};
ContactReplay replay_contact(const TuneRun& run, const TunedParams& params);

// One optimized parameter: name, transform and bounds (in the parameter's own units).
struct TuneParameterInfo {
  std::string name;  // e.g. "phase.var_c0"
  bool log_scale = false;
  double lo = 0, hi = 0;
};
std::vector<TuneParameterInfo> tune_parameters(const TuneOptions& options);

struct TuneResult {
  TunedParams start, best;
  ContactEvaluation before, after;  // on the tuning runs
  int evaluations = 0;
  std::string stop_reason;          // NLopt's result
  std::vector<double> cost_history; // J of every evaluation, in order
  double wall_s = 0;
};

// Minimizes J over `runs` from `start`. Throws std::invalid_argument on no runs or bad
// options. The returned `best` never has a higher cost than `start`. `evaluations_done` (may
// be null) counts the optimizer's evaluations as they finish (for a progress display).
TuneResult tune_contact_models(const std::vector<TuneRun>& runs, const TunedParams& start,
                               const TuneOptions& options = {},
                               std::atomic<long long>* evaluations_done = nullptr);

// The parameter file: the `estimator:` section of a scenario file (phase, height, force,
// covariance, hysteresis; see scenario_file.hpp), written atomically; `header` lines become
// comments at the top.
void write_tuned_params(const TunedParams& params, const std::string& path,
                        const std::vector<std::string>& header = {});
// Reads such a file (also a whole scenario file: its `estimator:` section) onto `base`.
// Throws std::runtime_error naming the file and key on anything it does not understand.
TunedParams read_tuned_params(const std::string& path, const TunedParams& base = {});

// ---------------------------------------------------------------------------------------------
// The command.

struct TuneCommandOptions {
  // Scenario files (their timed-mode config; duration capped at max_duration). Empty: the
  // built-in set (train: flat trot in place, rough terrain, foot bounce; hold out: small step
  // up, slope), see tune.cpp.
  std::vector<std::string> train_files, holdout_files;
  double max_duration = 4.0;   // [s], <= 0: the files' durations
  std::string out = "tuned_contact.yaml";
  TuneOptions tune;
  bool closed_loop_check = true;  // one event-mode run of each held-out set with the result
  int jobs = 2;                   // threads for the plant runs
  bool progress = false;          // progress lines on stderr (recording, evaluations, check)
};

// What tune_command computes before it writes and prints: the recorded runs (timed,
// replayed), the tuning result and the held-out set's evaluation at the start and at the
// tuned parameters (cost NaN when there is no held-out set). Throws std::invalid_argument on
// bad options or files, std::runtime_error when a run fails.
struct TuneSetsResult {
  std::vector<SimulationConfig> train, holdout;
  std::vector<TuneRun> train_runs, hold_runs;
  TunedParams start;
  TuneResult result;
  ContactEvaluation hold_before, hold_after;
  double t_record = 0, t_tune = 0;  // wall [s]
};
TuneSetsResult tune_sets(const TuneCommandOptions& options);

// Records, tunes, writes the parameter file and prints the before/after table to `out`.
// Returns 0 on success, 1 on a failure (message on `err`), 2 on bad input.
int tune_command(const TuneCommandOptions& options, std::ostream& out, std::ostream& err);

}  // namespace footfall::scenarios
