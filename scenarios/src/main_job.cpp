#include "footfall/scenarios/main_job.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>

#include "footfall/scenarios/compare_observers.hpp"
#include "footfall/scenarios/output.hpp"
#include "footfall/scenarios/plots.hpp"
#include "footfall/scenarios/progress.hpp"
#include "footfall/scenarios/suite.hpp"
#include "footfall/scenarios/simulation.hpp"
#include "footfall/scenarios/stand.hpp"
#include "parallel.hpp"
#include "text_format.hpp"

namespace footfall::scenarios {
namespace {

// The paper scenario (scenarios/suite/paper_flat_trot.yaml, the same file the suite runs).
SimulationConfig paper_trot(control::ControlMode mode, EstimatorBackend backend) {
  SimulationConfig c = paper_scenario_config(mode);
  c.estimator_backend = backend;
  c.record_trace = true;
  return c;
}


}  // namespace

int run_main_job(const std::string& out_dir) {
  std::filesystem::create_directories(out_dir);
  const int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::printf("footfall main job -> %s/\n", out_dir.c_str());

  StandConfig stand;
  const StandSummary st = run_stand(stand, out_dir + "/stand.csv");
  std::printf("  stand: normal force %.2f N vs m g %.2f N, %.1fx real time\n",
              st.final_normal_force, st.total_mass * 9.81, stand.duration / st.wall_seconds);

  // The paper-like trot in both modes, and timed once more through the FMI 3 FMU.
  SimulationResult runs[3];
  const SimulationConfig cfgs[3] = {
      paper_trot(control::ControlMode::kTimed, EstimatorBackend::kInProcess),
      paper_trot(control::ControlMode::kEventBased, EstimatorBackend::kInProcess),
      paper_trot(control::ControlMode::kTimed, EstimatorBackend::kFmi3)};
  {
    std::string errors[3];
    detail::parallel_for(3, 3, [&](std::size_t i, int /*slot*/) {
      try {
        runs[i] = run_simulation(cfgs[i]);
      } catch (const std::exception& e) {
        errors[i] = e.what();
      }
    });
    for (int i = 0; i < 3; ++i) {
      if (!errors[i].empty()) throw std::runtime_error(errors[i]);
      require_complete(runs[i]);
    }
  }
  write_trace_csv(runs[0], out_dir + "/paper_trot_timed.csv");
  write_trace_csv(runs[1], out_dir + "/paper_trot_event.csv");
  write_trace_csv(runs[2], out_dir + "/paper_trot_timed_fmi3.csv");
  const bool fmu_identical = read_file_bytes(out_dir + "/paper_trot_timed.csv") ==
                             read_file_bytes(out_dir + "/paper_trot_timed_fmi3.csv");

  std::printf("  observer comparison on %d threads...\n", threads);
  const auto rows = compare_observers(observer_comparison_base(), threads);

  const SimulationResult& t = runs[0];
  const SimulationResult& e = runs[1];
  std::string table;
  table += "| result | paper | footfall (timed) | footfall (event) |\n|---|---|---|---|\n";
  table += "| contact detection accuracy | 99.3 % (hardware) | " + fmt("%.2f %%", 100 * t.detection.accuracy) +
           " | " + fmt("%.2f %%", 100 * e.detection.accuracy) + " |\n";
  table += "| accuracy in +-0.2 s of each true touchdown (paper-like, metrics.hpp) | 99.3 % | " +
           fmt("%.2f %%", 100 * t.detection.paper_accuracy) + " | " +
           fmt("%.2f %%", 100 * e.detection.paper_accuracy) + " |\n";
  table += "| mean touchdown delay | 4-5 ms | " + fmt("%.1f ms", 1e3 * t.detection.touchdown_delay.mean_s) +
           " | " + fmt("%.1f ms", 1e3 * e.detection.touchdown_delay.mean_s) + " |\n";
  table += "| mean lift-off delay | | " + fmt("%.1f ms", 1e3 * t.detection.liftoff_delay.mean_s) +
           " | " + fmt("%.1f ms", 1e3 * e.detection.liftoff_delay.mean_s) + " |\n";
  table += "| true touchdown / lift-off - schedule (mean) | | " +
           fmt("%.1f", 1e3 * t.detection.touchdown_vs_schedule.mean_s) + " / " +
           fmt("%.1f ms", 1e3 * t.detection.liftoff_vs_schedule.mean_s) + " | " +
           fmt("%.1f", 1e3 * e.detection.touchdown_vs_schedule.mean_s) + " / " +
           fmt("%.1f ms", 1e3 * e.detection.liftoff_vs_schedule.mean_s) + " |\n";
  table += "| touchdown bounces (lift-off < 50 ms after touchdown) | | " +
           std::to_string(t.locomotion.touchdown_bounces) + " | " +
           std::to_string(e.locomotion.touchdown_bounces) + " |\n";
  table += "| swing RMS force error, continuous obs. | 8.7 N | " + fmt("%.2f N", t.force.swing[0]) +
           " (settled " + fmt("%.2f N", t.force.swing_settled[0]) + ") | " +
           fmt("%.2f N", e.force.swing[0]) + " |\n";
  table += "| swing RMS force error, discrete obs. | 4.1 N | " + fmt("%.2f N", t.force.swing[1]) +
           " (settled " + fmt("%.2f N", t.force.swing_settled[1]) + ") | " +
           fmt("%.2f N", e.force.swing[1]) + " |\n";
  table += "| continuous / discrete (settled swing) | 2.1 | " +
           fmt("%.2f", t.force.swing_settled[0] / t.force.swing_settled[1]) + " | " +
           fmt("%.2f", e.force.swing_settled[0] / e.force.swing_settled[1]) + " |\n";
  auto ratio = [&](const std::string& value) {
    for (const auto& r : rows)
      if (r.value == value) return r.force.swing_settled[0] / r.force.swing_settled[1];
    return std::numeric_limits<double>::quiet_NaN();
  };
  table += "| same, ideal sensors and no joint friction | | " +
           fmt("%.2f", ratio("no sensor noise, no joint friction")) + " (15 Hz), " +
           fmt("%.2f", ratio("no noise, no friction, 60 Hz cutoff")) + " (60 Hz) | |\n";
  table += "| falls | 0 | " + std::to_string(int(t.locomotion.fell)) + " | " +
           std::to_string(int(e.locomotion.fell)) + " |\n";
  table += "| estimator through the FMI 3 FMU | | trace byte-identical: " +
           std::string(fmu_identical ? "yes" : "NO") + " | |\n";
  std::printf("\n%s\n", table.c_str());

  AtomicFile report(out_dir + "/report.md");
  report.stream() << "# footfall report\n\nThe paper scenario (" << paper_scenario_path()
                  << "): slow trot in place on flat ground, " << fmt("%.1f", cfgs[0].duration)
                  << " s, gait period " << fmt("%.2f", cfgs[0].controller.gait.period_s)
                  << " s, metrics after " << fmt("%.1f", cfgs[0].settle)
                  << " s; default sensors (see README).\n\n"
                  << table << "\n## Observer comparison\n\n"
                  << observer_comparison_markdown(rows)
                  << "\nTraces: stand.csv, paper_trot_timed.csv, paper_trot_event.csv, "
                     "paper_trot_timed_fmi3.csv\n";
  // Figures (paper Figs. 3, 7, 9 and timed vs event) from the paper-like traces.
  std::vector<std::string> figures;
  if (plot_tool_available()) {
    figures = render_plots(out_dir + "/paper_trot_timed.csv", out_dir + "/figures");
    figures.push_back(render_comparison_plot(out_dir + "/paper_trot_timed.csv",
                                             out_dir + "/paper_trot_event.csv",
                                             out_dir + "/figures/timed_vs_event.png"));
  } else {
    std::printf("  (gnuplot not found: no figures; bash .ci/setup.sh installs gnuplot-nox)\n");
  }
  for (const auto& f : figures)
    report.stream() << "![" << std::filesystem::path(f).stem().string() << "](figures/"
                    << std::filesystem::path(f).filename().string() << ")\n";

  // The regression suite (scenarios/suite/*.yaml), in parallel; its table goes to stdout.
  std::printf("\n  regression suite:\n");
  SuiteOptions suite;
  suite.out_dir = out_dir + "/suite";
  suite.determinism_check = true;
  suite.fresh = true;  // the main job regenerates everything
  suite.progress = progress_wanted(0);  // as every command: only on a terminal
  const int suite_rc = suite_command("", suite);
  report.stream() << "\nRegression suite: summaries in suite/ (exit code " << suite_rc << ").\n";
  report.commit();
  std::printf("  report: %s/report.md\n", out_dir.c_str());
  return fmu_identical && suite_rc == 0 ? 0 : 1;
}

}  // namespace footfall::scenarios
