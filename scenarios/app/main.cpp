// footfall: command-line entry point.
//   footfall stand [--duration S] [--drop M] [--urdf FILE] [--out FILE.csv]
//   footfall main  [--out DIR]      the README's main job on the embedded Cheetah 3 model
// Every option value is checked before anything runs (footfall/scenarios/cli_options.hpp:
// options that set a simulation parameter go through the scenario file parser under their
// scenario key; output paths must be new files or regular files). Exit codes: 0 success
// (also --help), 1 a run failed, 2 a usage error (CLI11's own parse errors included, and
// `footfall` alone, which prints the help on stderr), 128 + N interrupted by signal N.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>
#include <limits>
#include <map>
#include <thread>

#include "footfall/scenarios/cli_options.hpp"
#include "footfall/scenarios/interrupt.hpp"
#include "footfall/scenarios/progress.hpp"
#include "footfall/scenarios/build_info.hpp"
#include "footfall/scenarios/output.hpp"

#include "footfall/model/data_paths.hpp"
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

namespace fsc = footfall::scenarios;

namespace {

// "T:N" -> a burst of N samples from time T on all sensor groups (T in [0, duration] s,
// N in [1, 10^6]).
footfall::model::SensorFaultEvent parse_burst(std::string_view option, const std::string& text,
                                              footfall::model::SensorFaultKind kind,
                                              double duration) {
  const auto colon = text.find(':');
  if (colon == std::string::npos)
    throw fsc::UsageError(std::string(option) + ": expected TIME:SAMPLES, e.g. 1.5:10, got '" + text + "'");
  footfall::model::SensorFaultEvent e;
  e.kind = kind;
  const std::string o = std::string(option) + " (" + text + ")";
  e.t_start_s = fsc::cli_number(o + " TIME", text.substr(0, colon), 0, duration, "s");
  e.samples = static_cast<int>(fsc::cli_integer(o + " SAMPLES", text.substr(colon + 1), 1, 1'000'000));
  return e;
}

// The options of `command` that set scenario keys (cli_option_table()), as text.
struct TableOptions {
  std::map<std::string, std::string> values;  // option name -> text (stable addresses)
  std::vector<std::pair<std::string, CLI::Option*>> options;
  std::map<std::string, std::string> given() const {
    std::map<std::string, std::string> out;
    for (const auto& [name, opt] : options)
      if (opt->count() > 0) {
        const auto v = values.find(name);  // a flag has no text: "true" or "false" (--flag=false)
        out[name] = v != values.end() ? v->second : (opt->as<bool>() ? "true" : "false");
      }
    return out;
  }
};

void add_table_options(CLI::App* cmd, std::string_view command, TableOptions& t) {
  for (const auto& o : fsc::cli_option_table()) {
    if (o.command != command) continue;
    const std::string name(o.name);
    const std::string help = std::string(o.help) + " [scenario key " + std::string(o.key) + "]";
    CLI::Option* opt = o.flag ? cmd->add_flag(name, help) : cmd->add_option(name, t.values[name], help);
    t.options.emplace_back(name, opt);
  }
}

// CLI11 converts an empty value ("-j ''") to 0 for a number, which would then mean "the
// default": refused here, naming the option.
const CLI::Validator kNotEmpty(
    [](std::string& s) { return s.empty() ? std::string("empty value") : std::string(); }, "",
    "NOT_EMPTY");

// --progress / --no-progress: +1 / -1; neither: 0 (only on a terminal).
void add_progress_flags(CLI::App* cmd, int& flag) {
  cmd->add_flag_function("--progress", [&flag](std::int64_t) { flag = 1; },
                         "progress on stderr even when it is not a terminal");
  cmd->add_flag_function("--no-progress", [&flag](std::int64_t) { flag = -1; },
                         "no progress on stderr");
}

// Where CVODE's steps were limited: each sample's last step's BDF order, and the state
// components with the largest weighted local error (model::IntegratorStats, the top three).
void print_step_limits(const footfall::model::IntegratorStats& st,
                       const std::vector<std::pair<std::string, long>>& limits) {
  const long n = st.samples();
  if (n <= 0) return;
  const auto pct = [n](long c) { return 100.0 * static_cast<double>(c) / static_cast<double>(n); };
  long higher = 0;
  for (std::size_t k = 2; k < st.bdf_order.size(); ++k) higher += st.bdf_order[k];
  std::printf("  CVODE steps limited by:");
  for (std::size_t i = 0; i < limits.size() && i < 3; ++i)
    std::printf("%s %s %.0f %%", i ? "," : "", limits[i].first.c_str(), pct(limits[i].second));
  std::printf(" of samples; BDF order 1 / 2 / 3+ in %.0f / %.0f / %.0f %%\n", pct(st.bdf_order[0]),
              pct(st.bdf_order[1]), pct(higher));
}

void print_stand(const fsc::StandSummary& s, double duration) {
  std::printf("stand: %d samples, robot mass %.3f kg, m g = %.2f N\n", s.samples, s.total_mass,
              s.total_mass * 9.81);
  for (const auto& w : s.warnings) std::printf("  warning: %s\n", w.c_str());
  std::printf("  legs FR, FL, RR, RL named as: %s | %s | %s | %s\n", s.leg_naming[0].c_str(),
              s.leg_naming[1].c_str(), s.leg_naming[2].c_str(), s.leg_naming[3].c_str());
  std::printf("  nominal joints (FR) %.4f %.4f %.4f rad, kp %.4g N m/rad, kd %.4g N m s/rad, "
              "contact stiffness %.4g N/m\n",
              s.nominal_joints[0], s.nominal_joints[1], s.nominal_joints[2], s.kp, s.kd,
              s.contact_stiffness);
  std::printf("  encoders: %d counts per motor revolution (from the %s)\n", s.encoder_counts,
              s.encoder_counts_source.c_str());
  for (int j = 0; j < s.extra_hold.size(); ++j)
    std::printf(
        "  extra joint '%s': held at %.4f rad, kp %.4g N m/rad, kd %.4g N m s/rad, "
        "feed-forward %.4g N m\n",
        s.extra_hold.names[static_cast<std::size_t>(j)].c_str(), s.extra_hold.q_nominal[j],
        s.extra_hold.kp[j], s.extra_hold.kd[j], s.extra_hold.tau_ff[j]);
  std::printf("  final total normal force %.2f N (%.3f %% of m g)\n", s.final_normal_force,
              100.0 * (s.final_normal_force / (s.total_mass * 9.81) - 1.0));
  std::printf("  trunk height %.4f m, drift over the second half: %.2e m vertical, %.2e m horizontal\n",
              s.final_trunk_height, s.height_drift, s.horizontal_drift);
  if (s.limit_samples > 0)
    std::printf("  joint limits: exceeded in %d samples (first: joint '%s'; soft limits, "
                "robot.joint_limit_scale)\n", s.limit_samples, s.first_limit_joint.c_str());
  else
    std::printf("  joint limits: never exceeded\n");
  std::printf("  CVODE: %ld steps, %ld rhs evaluations, %ld Jacobians; wall %.2f s (%.1fx real time)\n",
              s.stats.steps, s.stats.rhs_evals, s.stats.jac_evals, s.wall_seconds,
              duration / s.wall_seconds);
  print_step_limits(s.stats, s.step_limits);
}

}  // namespace

static int run_cli(int argc, char** argv) {
  CLI::App app{"footfall: contact model fusion for event-based locomotion (MIT Cheetah 3)"};
  app.require_subcommand(1);
  // --version: the version, the git revision it was built from and this binary's build id.
  //   data: where it reads the embedded robot, the FMUs and the suite (data_paths.hpp).
  const std::string& data = footfall::model::installed_data_dir();
  app.set_version_flag("--version", std::string("footfall ") + footfall::build_version() +
                                        " (git " + footfall::build_revision() + ")\nbuild " +
                                        fsc::build_id() + "\ndata " +
                                        (data.empty() ? "build tree" : data));
  // Test hook (hidden): simulate a disk that is full after this many bytes of output.
  long long disk_budget = -1;
  app.add_option("--fault-disk-budget", disk_budget,
                 "fault injection: writes fail with ENOSPC after this many bytes")
      ->group("");

  fsc::StandConfig stand;
  std::string stand_out, stand_kd;
  int stand_progress = 0;
  TableOptions stand_opts;
  auto* cmd_stand = app.add_subcommand("stand", "drop the robot and hold a nominal pose with joint PD");
  add_table_options(cmd_stand, "stand", stand_opts);
  cmd_stand->add_option("--out", stand_out, "CSV trace to write (a new or regular file)");
  cmd_stand->add_option("--kd", stand_kd, "joint PD damping [N m s/rad], [0, 10000] (default 8)");
  std::vector<std::string> stand_set;
  cmd_stand->add_option("--set", stand_set,
                        "KEY=VALUE: set a scenario key the stand uses (robot.*, contact.*, "
                        "integrator.*, sensors.*, terrain.*, duration, dt, seed, "
                        "initial_clearance, fall_height); repeatable");
  add_progress_flags(cmd_stand, stand_progress);

  fsc::SimulationConfig trot;
  std::string trot_out;
  int trot_progress = 0;
  TableOptions trot_opts;
  auto* cmd_trot = app.add_subcommand("trot", "trot with the estimator in the loop (flat ground)");
  add_table_options(cmd_trot, "trot", trot_opts);
  cmd_trot->add_option("--out", trot_out, "CSV trace to write (a new or regular file)");
  add_progress_flags(cmd_trot, trot_progress);
  // Fault injection (no scenario keys: checked here).
  std::vector<std::string> trot_dropouts, trot_nan_bursts;
  std::string trot_fault_rate, trot_fault_max, trot_fault_seed, trot_nan_torque;
  cmd_trot->add_option("--sensor-dropout", trot_dropouts,
                       "fault: all sensors deliver nothing (NaN) for N samples from time T (T:N, repeatable)");
  cmd_trot->add_option("--sensor-nan-burst", trot_nan_bursts,
                       "fault: random sensor values read NaN/inf for N samples from time T (T:N, repeatable)");
  cmd_trot->add_option("--sensor-fault-rate", trot_fault_rate,
                       "fault: random bursts per second (seeded), [0, 1000] (default 0)");
  cmd_trot->add_option("--sensor-fault-max", trot_fault_max,
                       "fault: longest random burst [samples], [1, 10^6] (default 20)");
  cmd_trot->add_option("--sensor-fault-seed", trot_fault_seed,
                       "fault: seed of the random bursts, [0, 2^63 - 1] (default 1)");
  cmd_trot->add_option("--nan-torque-at", trot_nan_torque,
                       "fault: a NaN joint torque is sent to the plant after the sample at this time [s], [0, duration]");

  double cmp_duration = 0.0;  // 0: the paper scenario file's duration
  std::string cmp_out;
  TableOptions cmp_opts;
  auto* cmd_cmp = app.add_subcommand("compare-observers",
                                     "continuous vs discrete vs integral observer, with sweeps");
  add_table_options(cmd_cmp, "compare-observers", cmp_opts);
  cmd_cmp->add_option("--out", cmp_out, "Markdown table to write (a new or regular file)");
  bool cmp_full = false;
  std::string cmp_axes;
  std::string cmp_short_text = "3";
  double cmp_short = 3.0;
  std::vector<fsc::ObserverComparisonJob> cmp_jobs;
  int cmp_progress = 0;
  cmd_cmp->add_flag("--full", cmp_full,
                    "also the long sweeps: swing-speed grid (period x apex height), realistic "
                    "configuration's encoder, torque-noise and friction-mismatch curves");
  cmd_cmp->add_option("--axes", cmp_axes,
                      "only these axes, comma-separated (e.g. baseline,rotors; an unknown name "
                      "lists the axes)");
  cmd_cmp->add_option("--short-duration", cmp_short_text,
                      "simulated time of the default rows of the rotor, friction-compensation, "
                      "trunk-state and swing-speed axes [s], (0, 600]; the others run the "
                      "scenario's duration")
      ->capture_default_str();
  add_progress_flags(cmd_cmp, cmp_progress);

  fsc::SuiteOptions run_opt, suite_opt;
  std::string run_file, suite_dir;
  auto* cmd_run = app.add_subcommand("run", "run one scenario file (all its modes)");
  cmd_run->add_option("FILE", run_file, "scenario file (.yaml)")->required();
  cmd_run->add_option("--out", run_opt.out_dir, "output directory (JSON summaries, traces)");
  cmd_run->add_flag("--traces", run_opt.write_traces, "also write CSV traces into --out");
  cmd_run->add_option("-j,--jobs", run_opt.jobs, "worker threads (0 = all cores)")->check(kNotEmpty)->capture_default_str();
  cmd_run->add_flag("--determinism", run_opt.determinism_check, "repeat one run, compare traces bit for bit");
  int run_progress = 0, suite_progress = 0;
  add_progress_flags(cmd_run, run_progress);
  cmd_run->add_flag("--fresh", run_opt.fresh, "delete earlier results in --out instead of resuming");
  cmd_run->add_option("--fmu-inputs", run_opt.fmu_inputs_dir,
                      "also write each run's estimator input signals (CSV for fmusim / FMPy), "
                      "the in-process estimator's outputs and the FMU parameters into DIR");
  auto* cmd_suite = app.add_subcommand("suite", "run every scenario of DIR in parallel");
  cmd_suite->add_option("DIR", suite_dir, "scenario directory (default: the shipped suite)");
  cmd_suite->add_option("--out", suite_opt.out_dir, "output directory (JSON summaries, traces)");
  cmd_suite->add_flag("--traces", suite_opt.write_traces, "also write CSV traces into --out");
  cmd_suite->add_option("-j,--jobs", suite_opt.jobs, "worker threads (0 = all cores)")->check(kNotEmpty)->capture_default_str();
  cmd_suite->add_flag("--determinism", suite_opt.determinism_check, "repeat one run, compare traces bit for bit");
  cmd_suite->add_option("--determinism-run", suite_opt.determinism_run, "run to repeat: SCENARIO[/MODE] (default: the shortest)");
  cmd_suite->add_option("--only", suite_opt.only, "run only these scenarios (names)");
  add_progress_flags(cmd_suite, suite_progress);
  cmd_suite->add_flag("--fresh", suite_opt.fresh, "delete earlier results in --out instead of resuming");
  std::vector<std::string> run_set, suite_set;
  std::string run_legs;
  for (auto [cmd, opt] : {std::pair{cmd_run, &run_opt}, std::pair{cmd_suite, &suite_opt}})
    cmd->add_option("--junit", opt->junit_path,
                    "also write a JUnit XML report (one test case per scenario x mode) to FILE");
  cmd_run->add_option("--set", run_set,
                      "KEY=VALUE: set a scenario key on the file (e.g. estimator.cutoff_hz=30; "
                      "VALUE is YAML, checked like the file's); repeatable");
  cmd_suite->add_option("--set", suite_set, "KEY=VALUE: set a scenario key on every file; repeatable");
  cmd_run->add_option("--legs", run_legs,
                      "leg map LEG=FOOT[:ABAD:HIP:KNEE],... (robot.legs), replacing the file's");

  fsc::TuneCommandOptions tune;
  std::string tune_alg = "sbplx";
  auto* cmd_tune = app.add_subcommand("tune",
      "optimize the contact-model parameters with the paper's cost J (replayed timed runs)");
  cmd_tune->add_option("--train", tune.train_files, "scenario files to tune on (default: built-in flat, rough, foot bounce)");
  cmd_tune->add_option("--holdout", tune.holdout_files, "held-out scenario files (default: built-in small step, slope)");
  std::string tune_max_duration, tune_evals, tune_wc, tune_wn, tune_jobs;
  cmd_tune->add_option("--out", tune.out, "parameter file to write (a new or regular file)")->capture_default_str();
  cmd_tune->add_option("--max-duration", tune_max_duration, "cap on each run's duration [s], [0, 600] (0: none; default 4)");
  cmd_tune->add_option("--evals", tune_evals, "evaluation budget, [1, 100000] (default 300)");
  cmd_tune->add_option("--wc", tune_wc, "W_c, [0, 10^6] (default 1)");
  cmd_tune->add_option("--wn", tune_wn, "W_n, [0, 10^6] (default 0.1)");
  cmd_tune->add_option("--algorithm", tune_alg, "sbplx, bobyqa or neldermead")
      ->check(CLI::IsMember({"sbplx", "bobyqa", "neldermead"}))->capture_default_str();
  cmd_tune->add_flag("--hysteresis", tune.tune.tune_hysteresis, "also tune on_level and the band");
  cmd_tune->add_flag("--means,!--no-means", tune.tune.tune_means, "tune the models' means too")->capture_default_str();
  cmd_tune->add_flag("--closed-loop,!--no-closed-loop", tune.closed_loop_check, "event-mode check afterwards")->capture_default_str();
  cmd_tune->add_option("--jobs", tune_jobs, "threads for the plant runs, [1, 1024] (default 2)");
  int tune_progress = 0;
  add_progress_flags(cmd_tune, tune_progress);

  std::string plot_trace, plot_event, plot_out = "plots";
  fsc::PlotOptions plot;
  auto* cmd_plots = app.add_subcommand("plots", "PNG figures (paper Figs. 3, 7, 9) from a CSV trace (needs gnuplot)");
  cmd_plots->add_option("TRACE", plot_trace, "CSV trace (timed run)")->required();
  cmd_plots->add_option("--event", plot_event, "event-mode trace of the same scenario: also timed_vs_event.png");
  cmd_plots->add_option("--out", plot_out, "output directory")->capture_default_str();
  cmd_plots->add_option("--leg", plot.leg, "foot of Figs. 3 and 7 (0..3 = FR FL RR RL)")->check(CLI::Range(0, 3));
  std::string plot_t_start;
  cmd_plots->add_option("--t-start", plot_t_start, "choose windows after this time [s], [0, 10^6]");

  fsc::SweepCommandOptions sweep;
  auto* cmd_sweep = app.add_subcommand("sweep", "run a parameter sweep (all runs, one shard, or a Slurm job array)");
  cmd_sweep->add_option("FILE", sweep.file, "sweep file (.yaml)")->required();
  cmd_sweep->add_option("--out", sweep.run.out_dir, "output directory (manifest, runs/, slurm/)")->required();
  cmd_sweep->add_option("-j,--jobs", sweep.run.jobs, "worker threads (0 = all cores)")->check(kNotEmpty)->capture_default_str();
  cmd_sweep->add_option("--shard", sweep.shard, "run shard I of N (I/N; run i is in shard i mod N)")->capture_default_str();
  cmd_sweep->add_flag("--resume", sweep.run.resume, "skip runs whose result has the same id");
  int sweep_progress = 0;
  add_progress_flags(cmd_sweep, sweep_progress);
  cmd_sweep->add_flag("--slurm", sweep.slurm, "write an sbatch job array (one task per shard) and a merge job");
  cmd_sweep->add_option("--shards", sweep.slurm_options.shards, "--slurm: array tasks, [1, 1000000] (default min(runs, 1000))")
      ->check(kNotEmpty & CLI::Range(1, 1'000'000));
  cmd_sweep->add_option("--partition", sweep.slurm_options.partition, "--slurm: partition");
  cmd_sweep->add_option("--array-max", sweep.slurm_options.array_max, "--slurm: tasks running at once (%K)")
      ->check(kNotEmpty);
  cmd_sweep->add_option("--time", sweep.slurm_options.time_limit, "--slurm: time limit per task (Slurm format)");
  cmd_sweep->add_option("--cpus-per-task", sweep.slurm_options.cpus_per_task, "--slurm: threads per task")->capture_default_str();
  cmd_sweep->add_flag("--submit", sweep.slurm_options.submit, "--slurm: submit with sbatch and print the job ids");
  fsc::MergeOptions merge;
  auto* cmd_merge = app.add_subcommand("merge", "merge a sweep's results: table, statistics, plots");
  cmd_merge->add_option("DIR", merge.dir, "the sweep's --out directory")->required();
  cmd_merge->add_flag("!--no-plots", merge.plots, "no plots");
  cmd_merge->add_option("--junit", merge.junit_path,
                        "also write a JUnit XML report (one test case per run) to FILE");

  auto* cmd_params = app.add_subcommand(
      "parameters", "list the estimator's, the plant's and the controller's parameters (scenario key, FMU variable, range), Markdown");

  std::string main_out = "results";
  auto* cmd_main = app.add_subcommand("main", "the main job on the embedded Cheetah 3 model");
  cmd_main->add_option("--out", main_out, "output directory")->capture_default_str();

  // An option given with an empty value (--out "") names nothing to write: refused, not ignored.
  const auto given_nonempty = [](const CLI::App* cmd, const char* option, const std::string& value) {
    if (cmd->count(option) > 0 && value.empty())
      throw fsc::UsageError(std::string(option) + ": empty path");
  };
  // Every value checked, every config built, before anything runs (throws fsc::UsageError).
  auto check_options = [&] {
    if (*cmd_stand) {
      stand = fsc::cli_stand_config(stand_opts.given(), fsc::parse_set_options(stand_set));
      if (!stand_kd.empty() || cmd_stand->count("--kd") > 0)
        stand.kd = fsc::cli_number("--kd", stand_kd, 0, 1e4, "N m s/rad");
      if (!stand_out.empty() || cmd_stand->count("--out") > 0) {
        fsc::check_output_file("--out", stand_out);
        fsc::check_not_an_input("--out", stand_out, {{"--urdf", stand.urdf}});
      }
      try {
        stand.validate();
      } catch (const std::invalid_argument& e) {
        throw fsc::UsageError(e.what());
      }
    } else if (*cmd_trot) {
      trot = fsc::cli_scenario("trot", trot_opts.given()).config;
      const double d = trot.duration;
      for (const auto& b : trot_dropouts)
        trot.faults.sensors.events.push_back(
            parse_burst("--sensor-dropout", b, footfall::model::SensorFaultKind::kDropout, d));
      for (const auto& b : trot_nan_bursts)
        trot.faults.sensors.events.push_back(
            parse_burst("--sensor-nan-burst", b, footfall::model::SensorFaultKind::kNanBurst, d));
      auto& fsn = trot.faults.sensors;
      if (cmd_trot->count("--sensor-fault-rate") > 0)
        fsn.burst_rate_hz = fsc::cli_number("--sensor-fault-rate", trot_fault_rate, 0, 1000, "1/s");
      if (cmd_trot->count("--sensor-fault-max") > 0)
        fsn.burst_max_samples = static_cast<int>(
            fsc::cli_integer("--sensor-fault-max", trot_fault_max, fsn.burst_min_samples, 1'000'000));
      if (cmd_trot->count("--sensor-fault-seed") > 0)
        fsn.seed = static_cast<std::uint64_t>(fsc::cli_integer(
            "--sensor-fault-seed", trot_fault_seed, 0, std::numeric_limits<long long>::max()));
      if (cmd_trot->count("--nan-torque-at") > 0)
        trot.faults.nan_torque_at_s = fsc::cli_number("--nan-torque-at", trot_nan_torque, 0, d, "s");
      if (cmd_trot->count("--out") > 0) {
        fsc::check_output_file("--out", trot_out);
        fsc::check_not_an_input("--out", trot_out, {{"--urdf", trot.urdf}});
      }
      try {
        trot.validate();
      } catch (const std::invalid_argument& e) {
        throw fsc::UsageError(e.what());
      }
    } else if (*cmd_cmp) {
      const auto given = cmp_opts.given();
      const fsc::SimulationConfig c = fsc::cli_scenario("compare-observers", given, {{"settle", "0"}}).config;
      if (given.count("--duration")) cmp_duration = c.duration;
      if (cmd_cmp->count("--out") > 0) fsc::check_output_file("--out", cmp_out);
      if (cmd_cmp->count("--short-duration") > 0)
        cmp_short = fsc::cli_number("--short-duration", cmp_short_text, 1e-3, 600, "s");
      const fsc::SimulationConfig base = fsc::observer_comparison_base(cmp_duration);
      // The comparison keeps the paper scenario's settle: every run must last longer.
      const auto after_settle = [&](const char* option, double duration) {
        if (!(duration > base.settle))
          throw fsc::UsageError(std::string(option) + ": must be more than the paper scenario's settle time " +
                                fsc::format_number(base.settle) + " s (the metrics start there), got " +
                                fsc::format_number(duration) + " s");
      };
      if (given.count("--duration")) after_settle("--duration", cmp_duration);
      if (cmd_cmp->count("--short-duration") > 0 && cmp_short < base.duration)
        after_settle("--short-duration", cmp_short);
      cmp_jobs = fsc::observer_comparison_jobs(base, cmp_full, cmp_short);
      if (!cmp_axes.empty()) {
        try {
          cmp_jobs = fsc::select_axes(std::move(cmp_jobs), cmp_axes);
        } catch (const std::invalid_argument& e) {
          throw fsc::UsageError(e.what());
        }
      }
    } else if (*cmd_run || *cmd_suite) {
      fsc::SuiteOptions& o = *cmd_run ? run_opt : suite_opt;
      if (o.jobs < 0 || o.jobs > 1024)
        throw fsc::UsageError("--jobs: must be an integer in [0, 1024], got " + std::to_string(o.jobs));
      const CLI::App* cmd = *cmd_run ? cmd_run : cmd_suite;
      given_nonempty(cmd, "--out", o.out_dir);
      given_nonempty(cmd, "--junit", o.junit_path);
      if (*cmd_run) given_nonempty(cmd, "--fmu-inputs", o.fmu_inputs_dir);
      fsc::check_output_dir("--out", o.out_dir);
      if (!o.fmu_inputs_dir.empty()) fsc::check_output_dir("--fmu-inputs", o.fmu_inputs_dir);
      if (!o.junit_path.empty()) fsc::check_output_file("--junit", o.junit_path);
      for (auto& kv : fsc::parse_set_options(*cmd_run ? run_set : suite_set))
        o.overrides.push_back(std::move(kv));
      if (*cmd_run && cmd_run->count("--legs") > 0)
        o.overrides.emplace_back("robot.legs", fsc::legs_option_yaml("--legs (robot.legs)", run_legs));
      if (*cmd_run) fsc::check_input_file("FILE", run_file);
      if (*cmd_run && !o.junit_path.empty())
        fsc::check_not_an_input("--junit", o.junit_path, {{"FILE", run_file}});
      if (*cmd_suite && !suite_dir.empty()) fsc::check_input_dir("DIR", suite_dir);
      o.progress = fsc::progress_wanted(*cmd_run ? run_progress : suite_progress);
    } else if (*cmd_tune) {
      if (cmd_tune->count("--max-duration") > 0)
        tune.max_duration = fsc::cli_number("--max-duration", tune_max_duration, 0, 600, "s");
      if (cmd_tune->count("--evals") > 0)
        tune.tune.max_evals = static_cast<int>(fsc::cli_integer("--evals", tune_evals, 1, 100'000));
      if (cmd_tune->count("--wc") > 0) tune.tune.w_c = fsc::cli_number("--wc", tune_wc, 0, 1e6);
      if (cmd_tune->count("--wn") > 0) tune.tune.w_n = fsc::cli_number("--wn", tune_wn, 0, 1e6);
      if (cmd_tune->count("--jobs") > 0)
        tune.jobs = static_cast<int>(fsc::cli_integer("--jobs", tune_jobs, 1, 1024));
      for (const auto& f : tune.train_files) fsc::check_input_file("--train", f);
      for (const auto& f : tune.holdout_files) fsc::check_input_file("--holdout", f);
      fsc::check_output_file("--out", tune.out);
      std::vector<std::pair<std::string, std::string>> tune_inputs;
      for (const auto& f : tune.train_files) tune_inputs.emplace_back("--train", f);
      for (const auto& f : tune.holdout_files) tune_inputs.emplace_back("--holdout", f);
      fsc::check_not_an_input("--out", tune.out, tune_inputs);
      tune.progress = fsc::progress_wanted(tune_progress);
    } else if (*cmd_plots) {
      if (cmd_plots->count("--t-start") > 0)
        plot.t_start = fsc::cli_number("--t-start", plot_t_start, 0, 1e6, "s");
      fsc::check_input_file("TRACE", plot_trace);
      if (!plot_event.empty()) fsc::check_input_file("--event", plot_event);
      fsc::check_output_dir("--out", plot_out);
    } else if (*cmd_main) {
      given_nonempty(cmd_main, "--out", main_out);
      fsc::check_output_dir("--out", main_out);
    } else if (*cmd_merge) {
      if (!merge.junit_path.empty()) fsc::check_output_file("--junit", merge.junit_path);
    }
  };
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help (and --help-all): 0. Every parse error: CLI11's message and 2 (the documented
    // usage-error code; CLI11's own codes would be 104-109). `footfall` alone gets the help.
    if (argc == 1) std::cerr << app.help();
    return app.exit(e) == 0 ? 0 : fsc::kExitBadInput;
  }
  fsc::set_simulated_disk_budget(disk_budget);
  try {
    check_options();
  } catch (const fsc::UsageError& e) {
    std::fprintf(stderr, "footfall: error: %s\n", e.what());
    return fsc::kExitBadInput;
  }
  // SIGINT / SIGTERM: the commands that poll the stop flag finish cleanly (runs stop at their
  // next sample, results so far are kept) and exit 128 + signal; the others (and a second
  // signal) remove the temporaries of the files being written, then die by the signal
  // (interrupt.hpp).
  fsc::install_cleanup_handlers();
  if (*cmd_run || *cmd_suite || *cmd_trot) fsc::install_stop_handlers();
  run_opt.stop = suite_opt.stop = &fsc::stop_flag();
  if (*cmd_sweep) fsc::install_stop_handlers();
  sweep.run.stop = &fsc::stop_flag();
  sweep.run.progress = fsc::progress_wanted(sweep_progress);
  if (*cmd_params) {
    std::cout << fsc::estimator_parameters_markdown() << '\n'
              << fsc::plant_parameters_markdown() << '\n'
              << fsc::controller_parameters_markdown();
    return std::cout.flush() ? 0 : 1;
  }
  if (*cmd_sweep) return fsc::sweep_command(sweep, std::cout, std::cerr);
  if (*cmd_merge) return fsc::merge_command(merge, std::cout, std::cerr);
  if (*cmd_run) return fsc::run_command(run_file, run_opt);
  if (*cmd_suite) return fsc::suite_command(suite_dir, suite_opt);
  try {
    if (*cmd_stand) {
      fsc::ProgressLine progress("stand", fsc::run_sample_count(stand.duration, stand.dt), stand.dt,
                                fsc::progress_wanted(stand_progress));
      const auto s = fsc::run_stand(stand,
                                   stand_out.empty() ? std::nullopt
                                                     : std::optional<std::string>(stand_out),
                                   progress.counter());
      print_stand(s, stand.duration);
      if (!stand_out.empty()) std::printf("  trace: %s\n", stand_out.c_str());
      if (!s.failure.empty()) {
        std::fprintf(stderr, "footfall: error: stand failed: %s\n", s.failure.c_str());
        return 1;
      }
    } else if (*cmd_trot) {
      const std::string trot_mode(
          footfall::scenarios::mode_key(trot.controller.mode));
      fsc::SimulationResult r;
      {
        fsc::ProgressLine progress("trot", fsc::run_sample_count(trot.duration, trot.dt), trot.dt,
                                  fsc::progress_wanted(trot_progress));
        r = fsc::run_simulation(trot, &fsc::stop_flag(), progress.counter());
      }
      std::printf("trot (%s): fell %d at t = %.3f s; height dev %.4f m, roll %.2f deg, pitch %.2f deg, vx %.3f m/s\n",
                  trot_mode.c_str(), r.locomotion.fell, r.locomotion.t_end, r.locomotion.max_height_dev,
                  r.locomotion.max_roll_deg, r.locomotion.max_pitch_deg, r.locomotion.mean_vx);
      if (r.detection.samples == 0) {
        std::printf("  detection: not measured (no sample after the settle time, %.3g s)\n",
                    trot.settle);
      } else {
        std::printf("  detection: accuracy %.2f %%, touchdown delay mean %.1f ms max %.1f ms, lift-off delay mean %.1f ms, missed %d, false %d\n",
                    100 * r.detection.accuracy, 1e3 * r.detection.touchdown_delay.mean_s,
                    1e3 * r.detection.touchdown_delay.max_s, 1e3 * r.detection.liftoff_delay.mean_s,
                    r.detection.missed_contacts, r.detection.false_detections);
      }
      std::printf("  swing RMS force error: continuous %.2f N, discrete %.2f N, integral %.2f N; stance: %.2f / %.2f / %.2f N\n",
                  r.force.swing[0], r.force.swing[1], r.force.swing[2], r.force.stance[0], r.force.stance[1], r.force.stance[2]);
      std::printf("  settled-swing RMS: continuous %.2f N, discrete %.2f N, integral %.2f N (ratio c/d %.2f)\n",
                  r.force.swing_settled[0], r.force.swing_settled[1], r.force.swing_settled[2],
                  r.force.swing_settled[0] / r.force.swing_settled[1]);
      std::printf("  wall %.2f s (%.1fx real time), estimator rejected %d samples\n", r.wall_s,
                  r.locomotion.t_end / r.wall_s, r.estimator_rejected);
      std::printf("  CVODE: %ld steps, %ld rhs evaluations, %ld error-test failures\n",
                  r.integrator.steps, r.integrator.rhs_evals, r.integrator.error_test_fails);
      print_step_limits(r.integrator, r.step_limits);
      if (trot.faults.any())
        std::printf("  faults: %ld corrupted sensor samples, %ld gaps bridged by the estimator\n",
                    r.sensor_faulted_samples, r.estimator_resyncs);
      if (!trot_out.empty()) fsc::write_trace_csv(r, trot_out);
      if (!r.complete) {
        std::fprintf(stderr, "footfall: error: trot stopped at t = %.6g s: %s%s%s\n", r.stop_time,
                     r.stop_reason.c_str(),
                     trot_out.empty() ? "" : "; the trace up to there is in ",
                     trot_out.empty() ? "" : (trot_out + " (marked complete=0)").c_str());
        return r.outcome == fsc::RunOutcome::kInterrupted
                   ? fsc::exit_code_for_signal(fsc::stop_flag().load())
                   : 1;
      }
      if (r.locomotion.fell) {
        std::fflush(stdout);  // the summary first, then the error (also when both are piped)
        std::fprintf(stderr, "footfall: error: the robot fell at t = %.6g s: %s\n",
                     r.locomotion.t_end, r.locomotion.fall_reason.c_str());
        return 1;
      }
    } else if (*cmd_cmp) {
      fsc::ObserverComparisonOptions cmp_run;
      cmp_run.threads = static_cast<int>(std::thread::hardware_concurrency());
      cmp_run.progress = fsc::progress_wanted(cmp_progress);
      const auto rows = fsc::run_observer_comparison(cmp_jobs, cmp_run);
      const std::string table = fsc::observer_comparison_markdown(rows);
      std::fputs(table.c_str(), stdout);
      if (!cmp_out.empty()) {
        fsc::AtomicFile f(cmp_out);
        f.stream() << table;
        f.commit();
      }
    } else if (*cmd_tune) {
      tune.tune.algorithm = tune_alg == "bobyqa"       ? fsc::TuneAlgorithm::kBobyqa
                            : tune_alg == "neldermead" ? fsc::TuneAlgorithm::kNelderMead
                                                       : fsc::TuneAlgorithm::kSbplx;
      return fsc::tune_command(tune, std::cout, std::cerr);
    } else if (*cmd_plots) {
      plot.warnings = &std::cerr;
      for (const auto& f : fsc::render_plots(plot_trace, plot_out, plot))
        std::printf("wrote %s\n", f.c_str());
      if (!plot_event.empty())
        std::printf("wrote %s\n",
                    fsc::render_comparison_plot(
                        plot_trace, plot_event,
                        (std::filesystem::path(plot_out) / "timed_vs_event.png").string(), plot)
                        .c_str());
    } else if (*cmd_main) {
      return fsc::run_main_job(main_out);
    }
  } catch (const fsc::UsageError& e) {
    std::fprintf(stderr, "footfall: error: %s\n", e.what());
    return fsc::kExitBadInput;
  } catch (const fsc::PlotInputError& e) {  // a trace that is not one: bad input
    std::fprintf(stderr, "footfall: error: %s\n", e.what());
    return fsc::kExitBadInput;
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
