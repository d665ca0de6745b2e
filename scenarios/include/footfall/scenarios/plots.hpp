// PNG figures from CSV traces (write_trace_csv), rendered by gnuplot (Debian package
// gnuplot-nox, terminal pngcairo):
//   fig3_force_swing.png   the paper's Fig. 3: one foot's vertical force estimate of the
//                          continuous and the discrete observer (and the integral one) with
//                          the true force, over one swing (top: whole step, bottom: zoom on
//                          the swing, where the estimate should be 0)
//   fig7_contact.png       Fig. 7: subphase (with s_phi), foot height p_z, estimated foot force
//                          f_z, P(c) with the true s and the detected s_hat, over a few steps
//   fig9_early_contact.png Fig. 9: an unexpected early contact (true touchdown during the
//                          scheduled swing), preferably one with a bounce: P(c), s, s_hat,
//                          s_phi, and the true and estimated force (only if the trace has one)
//   timed_vs_event.png     (render_comparison_plot) trunk pitch and the peak true foot force
//                          (largest over the legs) of a timed and an event-mode run
// Every PNG is written whole or not at all: gnuplot renders to a temporary name in the output
// directory, which is renamed into place only after gnuplot succeeded and the file is not
// empty.
#pragma once

#include <stdexcept>
#include <ostream>
#include <string>
#include <vector>

namespace footfall::scenarios {

class PlotError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};
// The trace itself is unusable (cannot be read, not a footfall trace, malformed rows, fewer
// than 2 samples): bad input, which `footfall plots` reports with exit code 2.
class PlotInputError : public PlotError {
 public:
  using PlotError::PlotError;
};

struct PlotOptions {
  std::string tool = "gnuplot";  // program name (looked up on PATH) or path
  int leg = 0;                   // 0..3 = FR, FL, RR, RL: the foot of Figs. 3 and 7
  double t_start = 1.0;          // windows are chosen after this time [s]
  double fig7_span = 2.5;        // [s] of Fig. 7
  int width = 1000, height = 900;  // [px]
  // Where to say that a trace is incomplete (its trailer reads complete=0: a run that failed
  // or was interrupted; its samples are drawn); nullptr: not said.
  std::ostream* warnings = nullptr;
};

// Whether `tool` can be run (found on PATH, or an executable path).
bool plot_tool_available(const std::string& tool = "gnuplot");

// Renders fig3, fig7 and (when the trace has an early contact) fig9 from one trace into
// out_dir (created if needed). Returns the PNGs written. Throws PlotInputError when the CSV
// cannot be read, is malformed, has no `# footfall-trace:` trailer or fewer than 2 rows (all
// checked before the tool is looked for), lacks a column or (Fig. 9) a scheduled lift-off, and
// PlotError when the tool is missing (the message says which package to install) or failed
// (its stderr in the message).
std::vector<std::string> render_plots(const std::string& trace_csv, const std::string& out_dir,
                                      const PlotOptions& options = {});

// The timed-vs-event comparison of two traces of the same scenario. Returns out_png.
std::string render_comparison_plot(const std::string& timed_csv, const std::string& event_csv,
                                   const std::string& out_png, const PlotOptions& options = {});

// One metric against one numeric axis (the sweep merge): `rows` are "x mean lo hi" (space
// separated), drawn as points with error bars [lo, hi] joined by a line. Returns out_png.
std::string render_series_plot(const std::vector<std::string>& rows, const std::string& x_label,
                               const std::string& y_label, const std::string& out_png,
                               const PlotOptions& options = {});

}  // namespace footfall::scenarios
