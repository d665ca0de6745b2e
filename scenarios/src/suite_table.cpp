// The suite's summary table (print_summary): one line per run, then every error and failed
// check, what was resumed, the interruption, the determinism check and the totals.
#include <cmath>
#include <cstdio>
#include <ostream>
#include <string>

#include "footfall/scenarios/suite.hpp"
#include "text_format.hpp"

namespace footfall::scenarios {

namespace {

// A table cell: printf-style, "-" for a value not measured (NaN) or not finite.
std::string cell(const char* f, double v) { return std::isfinite(v) ? fmt(f, v) : "-"; }

}  // namespace

void print_summary(const SuiteReport& report, std::ostream& out) {
  char line[512];
  std::snprintf(line, sizeof line,
                "%-24s %-5s %7s %7s %7s %7s %7s %5s %5s %5s %20s %5s %5s %6s %6s %6s\n", "scenario",
                "mode", "acc[%]", "win[%]", "TDmean", "TDmax", "LOmean", "miss", "false", "bnc",
                "swingRMS c/d/i[N]", "c/d", "falls", "roll", "pitch", "result");
  out << line;
  std::snprintf(line, sizeof line,
                "%-24s %-5s %7s %7s %7s %7s %7s %5s %5s %5s %20s %5s %5s %6s %6s %6s\n", "", "", "",
                "(paper)", "[ms]", "[ms]", "[ms]", "", "", "", "(settled swing)", "", "", "[deg]",
                "[deg]", "");
  out << line;
  constexpr int C = 0, D = 1, I = 2;
  for (const RunReport& run : report.runs) {
    if (run.state == RunState::kNotStarted || run.state == RunState::kRunning) {
      std::snprintf(line, sizeof line,
                    "%-24s %-5s %7s %7s %7s %7s %7s %5s %5s %5s %20s %5s %5s %6s %6s %6s\n",
                    run.scenario.c_str(), std::string(mode_key(run.mode)).c_str(), "-", "-", "-",
                    "-", "-", "-", "-", "-", "-", "-", "-", "-", "-", "NOTRUN");
      out << line;
      continue;
    }
    const SimulationResult& r = run.result;
    const auto& sw = r.force.swing_settled;
    const std::string rms =
        cell("%.1f", sw[C]) + "/" + cell("%.1f", sw[D]) + "/" + cell("%.1f", sw[I]);
    const bool has_td = r.detection.touchdown_delay.count > 0;
    const bool has_lo = r.detection.liftoff_delay.count > 0;
    std::snprintf(
        line, sizeof line, "%-24s %-5s %7s %7s %7s %7s %7s %5d %5d %5d %20s %5s %5d %6s %6s %6s\n",
        run.scenario.c_str(), std::string(mode_key(run.mode)).c_str(),
        cell("%.2f", 100 * r.detection.accuracy).c_str(),
        r.detection.paper_samples ? cell("%.2f", 100 * r.detection.paper_accuracy).c_str() : "-",
        has_td ? cell("%.1f", 1e3 * r.detection.touchdown_delay.mean_s).c_str() : "-",
        has_td ? cell("%.1f", 1e3 * r.detection.touchdown_delay.max_s).c_str() : "-",
        has_lo ? cell("%.1f", 1e3 * r.detection.liftoff_delay.mean_s).c_str() : "-",
        r.detection.missed_contacts, r.detection.false_detections, r.locomotion.touchdown_bounces,
        rms.c_str(), cell("%.2f", sw[C] / sw[D]).c_str(), r.locomotion.fell ? 1 : 0,
        cell("%.2f", r.locomotion.max_roll_deg).c_str(),
        cell("%.2f", r.locomotion.max_pitch_deg).c_str(),
        run.state == RunState::kInterrupted                                     ? "INTR"
        : run.state == RunState::kNotStarted || run.state == RunState::kRunning ? "NOTRUN"
        : !run.error.empty()                                                    ? "ERROR"
        : run.passed()                                                          ? "pass"
                                                                                : "FAIL");
    out << line;
  }
  int failed = 0;
  std::string resumed, unfinished, not_started;
  for (const RunReport& run : report.runs) {
    if (run.state == RunState::kNotStarted || run.state == RunState::kRunning) {
      not_started += (not_started.empty() ? "" : ", ") + run.run_name;
      continue;
    }
    if (run.state == RunState::kInterrupted) {
      unfinished += (unfinished.empty() ? "" : ", ") + run.run_name;
      continue;
    }
    if (run.resumed) resumed += (resumed.empty() ? "" : ", ") + run.run_name;
    if (!run.error.empty()) out << "ERROR " << run.run_name << ": " << run.error << "\n";
    for (const Check& c : run.checks)
      if (!c.passed)
        out << "FAIL  " << run.run_name << ": " << describe_check(c) << "  [" << run.file << ":"
            << c.bound.line << "]\n";
    if (!run.passed()) ++failed;
  }
  if (!resumed.empty())
    out << "resumed (earlier complete results, not re-run): " << resumed << "\n";
  if (report.stop_signal != 0) {
    out << "INTERRUPTED by signal " << report.stop_signal
        << ": unfinished: " << (unfinished.empty() ? "none" : unfinished)
        << "; not started: " << (not_started.empty() ? "none" : not_started)
        << " (run the same command again to resume)\n";
  }
  if (report.determinism_checked)
    out << "determinism (" << report.determinism_run
        << "): " << (report.determinism_ok ? "ok, " : "MISMATCH, ") << report.determinism_detail
        << "\n";
  if (!report.output_error.empty()) out << "outputs: " << report.output_error << "\n";
  std::snprintf(line, sizeof line, "%zu runs, %d failed; wall %.1f s\n", report.runs.size(), failed,
                report.wall_s);
  out << line;
}

}  // namespace footfall::scenarios
