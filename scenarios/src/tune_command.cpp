// The tune command (tune.hpp: tune_sets, tune_command): the training and held-out sets,
// recording, the search (tune.cpp), the report and the closed-loop check.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "footfall/scenarios/output.hpp"
#include "footfall/scenarios/progress.hpp"
#include "footfall/scenarios/scenario_file.hpp"
#include "footfall/scenarios/suite.hpp"
#include "footfall/scenarios/tune.hpp"
#include "parallel.hpp"
#include "text_format.hpp"
#include "tune_space.hpp"

namespace footfall::scenarios {

using tune_detail::check_options;
using tune_detail::ParamSlot;
using tune_detail::slots;

namespace {

// The built-in tuning set: the shipped suite's files (scenarios/suite/), trained on flat
// ground, rough ground and the early-contact bounce, held out on a step up and a slope.
constexpr const char* kBuiltinTrain[] = {"paper_flat_trot.yaml", "rough_terrain.yaml",
                                         "foot_bounce.yaml"};
constexpr const char* kBuiltinHoldout[] = {"small_step.yaml", "slope.yaml"};

std::vector<SimulationConfig> load_set(const std::vector<std::string>& files,
                                       const char* const* builtin, size_t n_builtin,
                                       double max_duration) {
  std::vector<SimulationConfig> v;
  if (files.empty()) {
    for (size_t i = 0; i < n_builtin; ++i)
      v.push_back(load_scenario_file((std::filesystem::path(default_suite_dir()) / builtin[i]).string())
                      .config_for(control::ControlMode::kTimed));
  } else {
    for (const std::string& f : files)
      v.push_back(load_scenario_file(f).config_for(control::ControlMode::kTimed));
  }
  for (SimulationConfig& c : v) {
    if (max_duration > 0 && c.duration > max_duration) c.duration = max_duration;
    if (c.settle >= c.duration) c.settle = 0.5 * c.duration;
    c.record_trace = false;
  }
  return v;
}

std::string row(const std::string& name, const ContactEvaluation& b, const ContactEvaluation& a) {
  return fmt("  %-28s %9.5f %9.5f   %7.3f %7.3f   %7.2f %7.2f\n", name.c_str(), b.cost, a.cost,
             100 * b.detection.accuracy, 100 * a.detection.accuracy,
             1e3 * b.detection.touchdown_delay.mean_s, 1e3 * a.detection.touchdown_delay.mean_s);
}

}  // namespace

TuneSetsResult tune_sets(const TuneCommandOptions& opt) {
  const auto wall0 = std::chrono::steady_clock::now();
  auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  };
  std::vector<SimulationConfig> train, holdout;
  try {
    train = load_set(opt.train_files, kBuiltinTrain, std::size(kBuiltinTrain), opt.max_duration);
    holdout = load_set(opt.holdout_files, kBuiltinHoldout,
                       opt.train_files.empty() || !opt.holdout_files.empty()
                           ? std::size(kBuiltinHoldout) : 0,
                       opt.max_duration);
    check_options(opt.tune);
  } catch (const std::exception& e) {
    throw std::invalid_argument(e.what());
  }
  TuneSetsResult out;
  out.train = train;
  out.holdout = holdout;
  // 1. Record every run once (timed mode), in parallel.
  std::vector<SimulationConfig> all = train;
  all.insert(all.end(), holdout.begin(), holdout.end());
  std::vector<TuneRun> runs(all.size());
  {
    ProgressLine bar("tune: recording", static_cast<long long>(all.size()), "runs", opt.progress);
    detail::parallel_for(all.size(), opt.jobs, [&](size_t i, int /*slot*/) {
      runs[i] = record_tune_run(all[i]);
      bar.counter()->fetch_add(1, std::memory_order_relaxed);
    });
  }
  const auto n_train = static_cast<std::ptrdiff_t>(train.size());
  out.train_runs.assign(runs.begin(), runs.begin() + n_train);
  out.hold_runs.assign(runs.begin() + n_train, runs.end());
  out.t_record = elapsed();
  // 2. Tune from the first training config's parameters (Table I unless the file says).
  out.start = TunedParams{train.front().estimator.contact, train.front().estimator.hysteresis};
  {
    ProgressLine bar("tune: optimizing", opt.tune.max_evals, "evaluations", opt.progress);
    out.result = tune_contact_models(out.train_runs, out.start, opt.tune, bar.counter());
  }
  out.t_tune = elapsed() - out.t_record;
  if (!out.hold_runs.empty()) {
    out.hold_before = evaluate_contact(out.hold_runs, out.start, opt.tune);
    out.hold_after = evaluate_contact(out.hold_runs, out.result.best, opt.tune);
  }
  return out;
}

int tune_command(const TuneCommandOptions& opt, std::ostream& out, std::ostream& err) {
  const auto wall0 = std::chrono::steady_clock::now();
  auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  };
  TuneSetsResult sets;
  try {
    sets = tune_sets(opt);
  } catch (const std::invalid_argument& e) {
    err << "footfall: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    err << "footfall: error: " << e.what() << "\n";
    return 1;
  }
  try {
    const std::vector<SimulationConfig>& train = sets.train;
    const std::vector<SimulationConfig>& holdout = sets.holdout;
    const std::vector<TuneRun>& train_runs = sets.train_runs;
    const std::vector<TuneRun>& hold_runs = sets.hold_runs;
    const TunedParams& start = sets.start;
    const TuneResult& res = sets.result;
    const double t_record = sets.t_record, t_tune = sets.t_tune;

    // 3. Write the parameter file.
    std::vector<std::string> header = {
        "footfall tune: contact-model parameters optimized with the paper's cost J (Section V-A)",
        fmt("W_c = %g, W_n = %g, %s, %d evaluations (%s)", opt.tune.w_c, opt.tune.w_n,
            std::string(tune_algorithm_name(opt.tune.algorithm)).c_str(), res.evaluations,
            res.stop_reason.c_str()),
        fmt("J on the tuning set: %.6f -> %.6f", res.before.cost, res.after.cost)};
    std::string names;
    for (const auto& r : train_runs) names += " " + r.name;
    header.push_back("tuning runs (timed, replayed):" + names);
    header.emplace_back("use: paste the estimator: section into a scenario file");
    write_tuned_params(res.best, opt.out, header);

    // 4. Report.
    out << fmt("footfall tune: %zu tuning + %zu held-out runs recorded in %.1f s; %s, %d evaluations "
               "in %.2f s (%s)\n",
               train_runs.size(), hold_runs.size(), t_record,
               std::string(tune_algorithm_name(opt.tune.algorithm)).c_str(), res.evaluations,
               t_tune, res.stop_reason.c_str());
    out << fmt("  W_c = %g, W_n = %g; J = W_c mean (s - s_hat)^2 + W_n mean (s - P(c))^2\n\n",
               opt.tune.w_c, opt.tune.w_n);
    out << "  replayed (timed)                  J before   J after  acc %  bef   after  td ms bef after\n";
    for (size_t i = 0; i < train_runs.size(); ++i)
      out << row("train " + train_runs[i].name, evaluate_contact({train_runs[i]}, start, opt.tune),
                 evaluate_contact({train_runs[i]}, res.best, opt.tune));
    out << row("tuning set", res.before, res.after);
    if (!hold_runs.empty()) {
      for (size_t i = 0; i < hold_runs.size(); ++i)
        out << row("hold " + hold_runs[i].name, evaluate_contact({hold_runs[i]}, start, opt.tune),
                   evaluate_contact({hold_runs[i]}, res.best, opt.tune));
      out << row("held-out set", sets.hold_before, sets.hold_after);
    }
    out << "\n  parameter            start         tuned\n";
    {
      TuneOptions all_params = opt.tune;
      all_params.tune_means = true;
      for (const ParamSlot& s : slots(all_params)) {
        TunedParams a = start, b = res.best;
        out << fmt("  %-20s %-13.6g %-13.6g\n", s.info.name.c_str(), s.get(a), s.get(b));
      }
      out << fmt("  %-20s %-13.6g %-13.6g\n", "hysteresis.on_level", start.hysteresis.on_level,
                 res.best.hysteresis.on_level);
      out << fmt("  %-20s %-13.6g %-13.6g\n", "hysteresis.off_level", start.hysteresis.off_level,
                 res.best.hysteresis.off_level);
    }
    out << "  wrote " << opt.out << "\n";

    // 5. Closed loop: event mode with the default and the tuned parameters (the estimator's
    //    s_hat now drives the controller, so this is a new plant run).
    if (opt.closed_loop_check) {
      const std::vector<SimulationConfig>& set = holdout.empty() ? train : holdout;
      std::vector<SimulationConfig> jobs;
      for (const SimulationConfig& c : set)
        for (int tuned = 0; tuned < 2; ++tuned) {
          SimulationConfig e = c;
          e.controller.mode = control::ControlMode::kEventBased;
          e.record_trace = false;
          e.record_estimator_inputs = false;
          if (tuned) {
            e.estimator.contact = res.best.contact;
            e.estimator.hysteresis = res.best.hysteresis;
          }
          jobs.push_back(e);
        }
      std::vector<SimulationResult> results(jobs.size());
      const double t0 = elapsed();
      {
        ProgressLine bar("tune: closed-loop check", static_cast<long long>(jobs.size()), "runs",
                         opt.progress);
        detail::parallel_for(jobs.size(), opt.jobs, [&](size_t i, int /*slot*/) {
          results[i] = run_simulation(jobs[i]);
          require_complete(results[i]);
          bar.counter()->fetch_add(1, std::memory_order_relaxed);
        });
      }
      out << fmt("\n  closed loop (event mode, new plant runs, %.1f s):\n", elapsed() - t0);
      out << "  run                     acc % def tuned   td ms def tuned   fell def tuned\n";
      for (size_t i = 0; i + 1 < results.size(); i += 2) {
        const SimulationResult& d = results[i];
        const SimulationResult& t = results[i + 1];
        std::string name = set[i / 2].name;
      if (const auto slash = name.rfind('/'); slash != std::string::npos) name.resize(slash);
      out << fmt("  %-22s %8.3f %7.3f   %7.2f %7.2f   %4s %5s\n", (name + "/event").c_str(),
                   100 * d.detection.accuracy, 100 * t.detection.accuracy,
                   1e3 * d.detection.touchdown_delay.mean_s, 1e3 * t.detection.touchdown_delay.mean_s,
                   d.locomotion.fell ? "yes" : "no", t.locomotion.fell ? "yes" : "no");
      }
    }
    out << fmt("  total wall %.1f s\n", elapsed());
    return 0;
  } catch (const std::exception& e) {
    err << "footfall: error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace footfall::scenarios
