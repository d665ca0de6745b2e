// footfall: command-line entry point.
//   footfall stand [--duration S] [--drop M] [--urdf FILE] [--out FILE.csv]
//   footfall main  [--out DIR]      the README's main job on the embedded Cheetah 3 model
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>
#include <thread>

#include "footfall/scenarios/interrupt.hpp"
#include "footfall/scenarios/output.hpp"

#include "footfall/model/plant.hpp"
#include "footfall/model/robot_description.hpp"
#include "footfall/scenarios/compare_observers.hpp"
#include "footfall/scenarios/main_job.hpp"
#include "footfall/scenarios/plots.hpp"
#include "footfall/scenarios/suite.hpp"
#include "footfall/scenarios/sweep.hpp"
#include "footfall/scenarios/tune.hpp"
#include "footfall/scenarios/simulation.hpp"
#include "footfall/scenarios/stand.hpp"

namespace fs = footfall::scenarios;

namespace {

// "T:N" -> a burst of N samples from time T on all sensor groups.
footfall::model::SensorFaultEvent parse_burst(const std::string& text,
                                              footfall::model::SensorFaultKind kind) {
  const auto colon = text.find(':');
  footfall::model::SensorFaultEvent e;
  e.kind = kind;
  try {
    if (colon == std::string::npos) throw std::invalid_argument("");
    std::size_t used = 0;
    e.t_start_s = std::stod(text.substr(0, colon), &used);
    if (used != colon) throw std::invalid_argument("");
    e.samples = std::stoi(text.substr(colon + 1), &used);
    if (used != text.size() - colon - 1) throw std::invalid_argument("");
  } catch (const std::exception&) {
    throw std::invalid_argument("bad sensor fault '" + text + "': expected TIME:SAMPLES, e.g. 1.5:10");
  }
  return e;
}

void print_stand(const fs::StandSummary& s, double duration) {
  std::printf("stand: %d samples, robot mass %.3f kg, m g = %.2f N\n", s.samples, s.total_mass,
              s.total_mass * 9.81);
  std::printf("  final total normal force %.2f N (%.3f %% of m g)\n", s.final_normal_force,
              100.0 * (s.final_normal_force / (s.total_mass * 9.81) - 1.0));
  std::printf("  trunk height %.4f m, drift over the second half: %.2e m vertical, %.2e m horizontal\n",
              s.final_trunk_height, s.height_drift, s.horizontal_drift);
  std::printf("  CVODE: %ld steps, %ld rhs evaluations, %ld Jacobians; wall %.2f s (%.1fx real time)\n",
              s.stats.steps, s.stats.rhs_evals, s.stats.jac_evals, s.wall_seconds,
              duration / s.wall_seconds);
}

}  // namespace

static int run_cli(int argc, char** argv) {
  CLI::App app{"footfall: contact model fusion for event-based locomotion (MIT Cheetah 3)"};
  app.require_subcommand(1);
  // Test hook (hidden): simulate a disk that is full after this many bytes of output.
  long long disk_budget = -1;
  app.add_option("--fault-disk-budget", disk_budget,
                 "fault injection: writes fail with ENOSPC after this many bytes")
      ->group("");

  fs::StandConfig stand;
  std::string stand_out;
  auto* cmd_stand = app.add_subcommand("stand", "drop the robot and hold a nominal pose with joint PD");
  cmd_stand->add_option("--duration", stand.duration, "simulated time [s]")->capture_default_str();
  cmd_stand->add_option("--drop", stand.drop_height, "initial foot clearance [m]")->capture_default_str();
  cmd_stand->add_option("--urdf", stand.urdf, "robot URDF (default: embedded Cheetah 3)");
  cmd_stand->add_option("--rtol", stand.integrator.rtol, "CVODE relative tolerance")->capture_default_str();
  cmd_stand->add_option("--atol-q", stand.integrator.atol_q, "CVODE absolute tolerance on q")->capture_default_str();
  cmd_stand->add_option("--atol-u", stand.integrator.atol_u, "CVODE absolute tolerance on u")->capture_default_str();
  cmd_stand->add_flag("--restart", stand.integrator.restart_at_samples,
                      "restart CVODE at every sample (reference runs)");
  cmd_stand->add_option("--out", stand_out, "CSV trace to write");
  cmd_stand->add_option("--slip-velocity", stand.contact.slip_velocity,
                        "friction regularization velocity [m/s]")->capture_default_str();
  cmd_stand->add_option("--joint-friction", stand.joint_friction, "URDF joint friction in the plant")
      ->capture_default_str();
  cmd_stand->add_option("--encoder-counts", stand.sensors.encoder_counts_per_motor_rev,
                        "encoder counts per motor revolution")->capture_default_str();
  cmd_stand->add_option("--kd", stand.kd, "joint PD damping [N m s/rad]")->capture_default_str();
  cmd_stand->add_option("--seed", stand.sensors.seed, "sensor noise seed")->capture_default_str();

  fs::SimulationConfig trot;
  std::string trot_out, trot_mode = "timed";
  auto* cmd_trot = app.add_subcommand("trot", "trot with the estimator in the loop (flat ground)");
  cmd_trot->add_option("--duration", trot.duration, "simulated time [s]")->capture_default_str();
  cmd_trot->add_option("--settle", trot.settle, "metrics ignore [0, settle) [s]")->capture_default_str();
  cmd_trot->add_option("--v", trot.command.v_forward, "forward velocity [m/s]")->capture_default_str();
  cmd_trot->add_option("--mode", trot_mode, "timed | event")->capture_default_str();
  std::string trot_backend = "inprocess";
  cmd_trot->add_option("--estimator", trot_backend, "inprocess | fmi2 | fmi3 (run it in the FMU)")
      ->capture_default_str();
  cmd_trot->add_option("--out", trot_out, "CSV trace to write");
  cmd_trot->add_option("--period", trot.controller.gait.period_s, "gait period [s]")->capture_default_str();
  cmd_trot->add_option("--contact-threshold", trot.contact_force_threshold, "true contact above [N]")->capture_default_str();
  cmd_trot->add_option("--on", trot.estimator.hysteresis.on_level, "hysteresis on level")->capture_default_str();
  cmd_trot->add_option("--off", trot.estimator.hysteresis.off_level, "hysteresis off level")->capture_default_str();
  cmd_trot->add_option("--vel-noise", trot.sensors.velocity_noise_std, "trunk velocity noise [m/s]")->capture_default_str();
  cmd_trot->add_option("--gyro-noise", trot.sensors.gyro_noise_std, "gyro noise [rad/s]")->capture_default_str();
  cmd_trot->add_option("--gyro-bias", trot.sensors.gyro_bias_std, "gyro bias [rad/s]")->capture_default_str();
  cmd_trot->add_option("--torque-noise", trot.sensors.tau_noise_std, "torque noise [N m]")->capture_default_str();
  cmd_trot->add_option("--encoder-counts", trot.sensors.encoder_counts_per_motor_rev, "counts per motor rev")->capture_default_str();
  cmd_trot->add_option("--joint-friction", trot.joint_friction, "plant joint friction")->capture_default_str();
  cmd_trot->add_option("--contact-stiffness", trot.contact.stiffness, "plant contact stiffness [N/m]")->capture_default_str();
  cmd_trot->add_option("--max-steps", trot.integrator.max_steps, "CVODE steps per sample before giving up")->capture_default_str();
  // Fault injection.
  std::vector<std::string> trot_dropouts, trot_nan_bursts;
  cmd_trot->add_option("--sensor-dropout", trot_dropouts,
                       "fault: all sensors deliver nothing (NaN) for N samples from time T (T:N, repeatable)");
  cmd_trot->add_option("--sensor-nan-burst", trot_nan_bursts,
                       "fault: random sensor values read NaN/inf for N samples from time T (T:N, repeatable)");
  cmd_trot->add_option("--sensor-fault-rate", trot.faults.sensors.burst_rate_hz,
                       "fault: random bursts per second (seeded)")->capture_default_str();
  cmd_trot->add_option("--sensor-fault-max", trot.faults.sensors.burst_max_samples,
                       "fault: longest random burst [samples]")->capture_default_str();
  cmd_trot->add_option("--sensor-fault-seed", trot.faults.sensors.seed, "fault: seed of the random bursts")
      ->capture_default_str();
  cmd_trot->add_option("--nan-torque-at", trot.faults.nan_torque_at_s,
                       "fault: a NaN joint torque is sent to the plant after the sample at this time [s]");

  double cmp_duration = 0.0;  // 0: the paper scenario file's duration
  std::string cmp_out;
  auto* cmd_cmp = app.add_subcommand("compare-observers",
                                     "continuous vs discrete vs integral observer, with sweeps");
  cmd_cmp->add_option("--duration", cmp_duration,
                      "simulated time per run [s] (0: the paper scenario's, scenarios/suite/paper_flat_trot.yaml)")
      ->capture_default_str();
  cmd_cmp->add_option("--out", cmp_out, "Markdown table to write");

  fs::SuiteOptions run_opt, suite_opt;
  std::string run_file, suite_dir;
  auto* cmd_run = app.add_subcommand("run", "run one scenario file (all its modes)");
  cmd_run->add_option("FILE", run_file, "scenario file (.yaml)")->required();
  cmd_run->add_option("--out", run_opt.out_dir, "output directory (JSON summaries, traces)");
  cmd_run->add_flag("--traces", run_opt.write_traces, "also write CSV traces into --out");
  cmd_run->add_option("-j,--jobs", run_opt.jobs, "worker threads (0 = all cores)")->capture_default_str();
  cmd_run->add_flag("--determinism", run_opt.determinism_check, "repeat one run, compare traces bit for bit");
  cmd_run->add_flag("!--no-progress", run_opt.progress, "no progress line on stderr");
  cmd_run->add_flag("--fresh", run_opt.fresh, "delete earlier results in --out instead of resuming");
  cmd_run->add_option("--fmu-inputs", run_opt.fmu_inputs_dir,
                      "also write each run's estimator input signals (CSV for fmusim / FMPy), "
                      "the in-process estimator's outputs and the FMU parameters into DIR");
  auto* cmd_suite = app.add_subcommand("suite", "run every scenario of DIR in parallel");
  cmd_suite->add_option("DIR", suite_dir, "scenario directory (default: the shipped suite)");
  cmd_suite->add_option("--out", suite_opt.out_dir, "output directory (JSON summaries, traces)");
  cmd_suite->add_flag("--traces", suite_opt.write_traces, "also write CSV traces into --out");
  cmd_suite->add_option("-j,--jobs", suite_opt.jobs, "worker threads (0 = all cores)")->capture_default_str();
  cmd_suite->add_flag("--determinism", suite_opt.determinism_check, "repeat one run, compare traces bit for bit");
  cmd_suite->add_option("--determinism-run", suite_opt.determinism_run, "run to repeat: SCENARIO[/MODE] (default: the shortest)");
  cmd_suite->add_option("--only", suite_opt.only, "run only these scenarios (names)");
  cmd_suite->add_flag("!--no-progress", suite_opt.progress, "no progress line on stderr");
  cmd_suite->add_flag("--fresh", suite_opt.fresh, "delete earlier results in --out instead of resuming");

  fs::TuneCommandOptions tune;
  std::string tune_alg = "sbplx";
  auto* cmd_tune = app.add_subcommand("tune",
      "optimize the contact-model parameters with the paper's cost J (replayed timed runs)");
  cmd_tune->add_option("--train", tune.train_files, "scenario files to tune on (default: built-in flat, rough, foot bounce)");
  cmd_tune->add_option("--holdout", tune.holdout_files, "held-out scenario files (default: built-in small step, slope)");
  cmd_tune->add_option("--out", tune.out, "parameter file to write")->capture_default_str();
  cmd_tune->add_option("--max-duration", tune.max_duration, "cap on each run's duration [s] (<= 0: none)")->capture_default_str();
  cmd_tune->add_option("--evals", tune.tune.max_evals, "evaluation budget")->check(CLI::PositiveNumber)->capture_default_str();
  cmd_tune->add_option("--wc", tune.tune.w_c, "W_c")->capture_default_str();
  cmd_tune->add_option("--wn", tune.tune.w_n, "W_n")->capture_default_str();
  cmd_tune->add_option("--algorithm", tune_alg, "sbplx, bobyqa or neldermead")
      ->check(CLI::IsMember({"sbplx", "bobyqa", "neldermead"}))->capture_default_str();
  cmd_tune->add_flag("--hysteresis", tune.tune.tune_hysteresis, "also tune on_level and the band");
  cmd_tune->add_flag("--means,!--no-means", tune.tune.tune_means, "tune the models' means too")->capture_default_str();
  cmd_tune->add_flag("--closed-loop,!--no-closed-loop", tune.closed_loop_check, "event-mode check afterwards")->capture_default_str();
  cmd_tune->add_option("--jobs", tune.jobs, "threads for the plant runs")->capture_default_str();

  std::string plot_trace, plot_event, plot_out = "plots";
  fs::PlotOptions plot;
  auto* cmd_plots = app.add_subcommand("plots", "PNG figures (paper Figs. 3, 7, 9) from a CSV trace (needs gnuplot)");
  cmd_plots->add_option("TRACE", plot_trace, "CSV trace (timed run)")->required();
  cmd_plots->add_option("--event", plot_event, "event-mode trace of the same scenario: also timed_vs_event.png");
  cmd_plots->add_option("--out", plot_out, "output directory")->capture_default_str();
  cmd_plots->add_option("--leg", plot.leg, "foot of Figs. 3 and 7 (0..3 = FR FL RR RL)")->check(CLI::Range(0, 3));
  cmd_plots->add_option("--t-start", plot.t_start, "choose windows after this time [s]")->capture_default_str();

  fs::SweepCommandOptions sweep;
  auto* cmd_sweep = app.add_subcommand("sweep", "run a parameter sweep (all runs, one shard, or a Slurm job array)");
  cmd_sweep->add_option("FILE", sweep.file, "sweep file (.yaml)")->required();
  cmd_sweep->add_option("--out", sweep.run.out_dir, "output directory (manifest, runs/, slurm/)")->required();
  cmd_sweep->add_option("-j,--jobs", sweep.run.jobs, "worker threads (0 = all cores)")->capture_default_str();
  cmd_sweep->add_option("--shard", sweep.shard, "run shard I of N (I/N; run i is in shard i mod N)")->capture_default_str();
  cmd_sweep->add_flag("--resume", sweep.run.resume, "skip runs whose result has the same id");
  cmd_sweep->add_flag("!--no-progress", sweep.run.progress, "no progress lines on stderr");
  cmd_sweep->add_flag("--slurm", sweep.slurm, "write an sbatch job array (one task per shard) and a merge job");
  cmd_sweep->add_option("--shards", sweep.slurm_options.shards, "--slurm: array tasks (default min(runs, 1000))");
  cmd_sweep->add_option("--partition", sweep.slurm_options.partition, "--slurm: partition");
  cmd_sweep->add_option("--array-max", sweep.slurm_options.array_max, "--slurm: tasks running at once (%K)");
  cmd_sweep->add_option("--time", sweep.slurm_options.time_limit, "--slurm: time limit per task (Slurm format)");
  cmd_sweep->add_option("--cpus-per-task", sweep.slurm_options.cpus_per_task, "--slurm: threads per task")->capture_default_str();
  cmd_sweep->add_flag("--submit", sweep.slurm_options.submit, "--slurm: submit with sbatch and print the job ids");
  fs::MergeOptions merge;
  auto* cmd_merge = app.add_subcommand("merge", "merge a sweep's results: table, statistics, plots");
  cmd_merge->add_option("DIR", merge.dir, "the sweep's --out directory")->required();
  cmd_merge->add_flag("!--no-plots", merge.plots, "no plots");

  std::string main_out = "results";
  auto* cmd_main = app.add_subcommand("main", "the main job on the embedded Cheetah 3 model");
  cmd_main->add_option("--out", main_out, "output directory")->capture_default_str();

  CLI11_PARSE(app, argc, argv);
  fs::set_simulated_disk_budget(disk_budget);
  // SIGINT / SIGTERM: the commands that poll the stop flag finish cleanly (runs stop at their
  // next sample, results so far are kept) and exit 128 + signal; the others keep the default
  // action.
  if (*cmd_run || *cmd_suite || *cmd_trot) fs::install_stop_handlers();
  run_opt.stop = suite_opt.stop = &fs::stop_flag();
  if (*cmd_sweep) fs::install_stop_handlers();
  sweep.run.stop = &fs::stop_flag();
  if (*cmd_sweep) return fs::sweep_command(sweep, std::cout, std::cerr);
  if (*cmd_merge) return fs::merge_command(merge, std::cout, std::cerr);
  if (*cmd_run) return fs::run_command(run_file, run_opt);
  if (*cmd_suite) return fs::suite_command(suite_dir, suite_opt);
  try {
    if (*cmd_stand) {
      const auto s = fs::run_stand(stand, stand_out.empty() ? std::nullopt
                                                            : std::optional<std::string>(stand_out));
      print_stand(s, stand.duration);
      if (!stand_out.empty()) std::printf("  trace: %s\n", stand_out.c_str());
    } else if (*cmd_trot) {
      trot.controller.mode = trot_mode == "event" ? footfall::control::ControlMode::kEventBased
                                                  : footfall::control::ControlMode::kTimed;
      trot.estimator_backend = trot_backend == "fmi2"   ? fs::EstimatorBackend::kFmi2
                               : trot_backend == "fmi3" ? fs::EstimatorBackend::kFmi3
                                                        : fs::EstimatorBackend::kInProcess;
      for (const auto& b : trot_dropouts)
        trot.faults.sensors.events.push_back(parse_burst(b, footfall::model::SensorFaultKind::kDropout));
      for (const auto& b : trot_nan_bursts)
        trot.faults.sensors.events.push_back(parse_burst(b, footfall::model::SensorFaultKind::kNanBurst));
      const auto r = fs::run_simulation(trot, &fs::stop_flag());
      std::printf("trot (%s): fell %d at t = %.3f s; height dev %.4f m, roll %.2f deg, pitch %.2f deg, vx %.3f m/s\n",
                  trot_mode.c_str(), r.locomotion.fell, r.locomotion.t_end, r.locomotion.max_height_dev,
                  r.locomotion.max_roll_deg, r.locomotion.max_pitch_deg, r.locomotion.mean_vx);
      std::printf("  detection: accuracy %.2f %%, touchdown delay mean %.1f ms max %.1f ms, lift-off delay mean %.1f ms, missed %d, false %d\n",
                  100 * r.detection.accuracy, 1e3 * r.detection.touchdown_delay.mean_s,
                  1e3 * r.detection.touchdown_delay.max_s, 1e3 * r.detection.liftoff_delay.mean_s,
                  r.detection.missed_contacts, r.detection.false_detections);
      std::printf("  swing RMS force error: continuous %.2f N, discrete %.2f N, integral %.2f N; stance: %.2f / %.2f / %.2f N\n",
                  r.force.swing[0], r.force.swing[1], r.force.swing[2], r.force.stance[0], r.force.stance[1], r.force.stance[2]);
      std::printf("  settled-swing RMS: continuous %.2f N, discrete %.2f N, integral %.2f N (ratio c/d %.2f)\n",
                  r.force.swing_settled[0], r.force.swing_settled[1], r.force.swing_settled[2],
                  r.force.swing_settled[0] / r.force.swing_settled[1]);
      std::printf("  wall %.2f s (%.1fx real time), estimator rejected %d samples\n", r.wall_s,
                  r.locomotion.t_end / r.wall_s, r.estimator_rejected);
      if (trot.faults.any())
        std::printf("  faults: %ld corrupted sensor samples, %ld gaps bridged by the estimator\n",
                    r.sensor_faulted_samples, r.estimator_resyncs);
      if (!trot_out.empty()) fs::write_trace_csv(r, trot_out);
      if (!r.complete) {
        std::fprintf(stderr, "footfall: error: trot stopped at t = %.6g s: %s%s%s\n", r.stop_time,
                     r.stop_reason.c_str(),
                     trot_out.empty() ? "" : "; the trace up to there is in ",
                     trot_out.empty() ? "" : (trot_out + " (marked complete=0)").c_str());
        return r.outcome == fs::RunOutcome::kInterrupted
                   ? fs::exit_code_for_signal(fs::stop_flag().load())
                   : 1;
      }
    } else if (*cmd_cmp) {
      const auto rows = fs::compare_observers(fs::observer_comparison_base(cmp_duration),
                                              static_cast<int>(std::thread::hardware_concurrency()));
      const std::string table = fs::observer_comparison_markdown(rows);
      std::fputs(table.c_str(), stdout);
      if (!cmp_out.empty()) {
        fs::AtomicFile f(cmp_out);
        f.stream() << table;
        f.commit();
      }
    } else if (*cmd_tune) {
      tune.tune.algorithm = tune_alg == "bobyqa"       ? fs::TuneAlgorithm::kBobyqa
                            : tune_alg == "neldermead" ? fs::TuneAlgorithm::kNelderMead
                                                       : fs::TuneAlgorithm::kSbplx;
      return fs::tune_command(tune, std::cout, std::cerr);
    } else if (*cmd_plots) {
      for (const auto& f : fs::render_plots(plot_trace, plot_out, plot))
        std::printf("wrote %s\n", f.c_str());
      if (!plot_event.empty())
        std::printf("wrote %s\n",
                    fs::render_comparison_plot(
                        plot_trace, plot_event,
                        (std::filesystem::path(plot_out) / "timed_vs_event.png").string(), plot)
                        .c_str());
    } else if (*cmd_main) {
      return fs::run_main_job(main_out);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "footfall: error: %s\n", e.what());
    return 1;
  }
  return 0;
}

// No exception leaves main: anything the command line set-up or a command throws is reported.
int main(int argc, char** argv) {
  try {
    return run_cli(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "footfall: error: %s\n", e.what());
  } catch (...) {
    std::fprintf(stderr, "footfall: error: unknown exception\n");
  }
  return 1;
}
