// Plots: PNGs of Figs. 3, 7 (and 9 when the trace has an early contact) and the timed-vs-event
// comparison are produced, non-empty, with no temporaries left; a missing tool is a clear
// error. Skipped when gnuplot is not installed.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "footfall/scenarios/plots.hpp"
#include "footfall/scenarios/scenario_file.hpp"
#include "footfall/scenarios/simulation.hpp"

namespace fsc = footfall::scenarios;
namespace fsys = std::filesystem;

namespace {

std::string trace(footfall::control::ControlMode mode, const fsys::path& dir, const char* name) {
  fsc::SimulationConfig cfg;
  cfg.name = name;
  cfg.duration = 1.6;
  cfg.settle = 0.3;
  cfg.controller.mode = mode;
  const fsc::SimulationResult r = fsc::run_simulation(cfg);
  const std::string path = (dir / (std::string(name) + ".csv")).string();
  fsc::write_trace_csv(r, path);
  return path;
}

bool is_png(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char sig[8] = {};
  in.read(sig, 8);
  return in && sig[1] == 'P' && sig[2] == 'N' && sig[3] == 'G' && fsys::file_size(path) > 5000;
}

}  // namespace

TEST(Plots, MissingToolIsAClearError) {
  fsc::PlotOptions o;
  o.tool = "/nonexistent/gnuplot";
  EXPECT_FALSE(fsc::plot_tool_available(o.tool));
  // A readable trace (the CSV is read first: bad input is reported whatever the machine has).
  const fsys::path csv = fsys::temp_directory_path() / "footfall_plots_tool_test.csv";
  std::ofstream(csv) << "t[s]\n0\n0.001\n# footfall-trace: complete=1 samples=2\n";
  try {
    fsc::render_plots(csv.string(), "/tmp", o);
    FAIL() << "no error";
  } catch (const fsc::PlotError& e) {
    EXPECT_NE(std::string(e.what()).find("gnuplot-nox"), std::string::npos) << e.what();
  }
  fsys::remove(csv);
}

TEST(Plots, RendersNonEmptyPngs) {
  if (!fsc::plot_tool_available()) GTEST_SKIP() << "gnuplot not installed (apt-get install gnuplot-nox)";
  const fsys::path dir = fsys::temp_directory_path() / "footfall_plots_test";
  fsys::remove_all(dir);
  fsys::create_directories(dir);
  const std::string timed = trace(footfall::control::ControlMode::kTimed, dir, "timed");
  const std::string event = trace(footfall::control::ControlMode::kEventBased, dir, "event");
  fsc::PlotOptions o;
  o.t_start = 0.4;
  o.fig7_span = 1.2;
  const auto files = fsc::render_plots(timed, (dir / "png").string(), o);
  ASSERT_GE(files.size(), 2u);
  EXPECT_EQ(fsys::path(files[0]).filename(), "fig3_force_swing.png");
  EXPECT_EQ(fsys::path(files[1]).filename(), "fig7_contact.png");
  for (const auto& f : files) EXPECT_TRUE(is_png(f)) << f;
  const std::string cmp =
      fsc::render_comparison_plot(timed, event, (dir / "png" / "timed_vs_event.png").string(), o);
  EXPECT_TRUE(is_png(cmp));
  // Nothing but the PNGs in the output directory (no temporaries).
  for (const auto& e : fsys::directory_iterator(dir / "png"))
    EXPECT_EQ(e.path().extension(), ".png") << e.path();
  // A bad trace: an error, and no file for it.
  const std::string bad = (dir / "bad.csv").string();
  std::ofstream(bad) << "a,b\n1,2\n3,4\n";
  EXPECT_THROW(fsc::render_plots(bad, (dir / "bad").string(), o), fsc::PlotInputError);
  EXPECT_TRUE(!fsys::exists(dir / "bad") || fsys::is_empty(dir / "bad"));
  // An incomplete trace (a failed run's: the trailer says complete=0) is drawn, with a warning
  // naming the file and the trailer.
  const std::string partial = (dir / "partial.csv").string();
  {
    std::ifstream in(timed);
    std::ofstream out(partial);
    std::string line;
    while (std::getline(in, line) && line.rfind("# footfall-trace:", 0) != 0) out << line << "\n";
    out << "# footfall-trace: complete=0 samples=1601 t_end=1.6 outcome=integration_failed\n";
  }
  std::ostringstream warnings;
  o.warnings = &warnings;
  EXPECT_GE(fsc::render_plots(partial, (dir / "partial").string(), o).size(), 2u);
  EXPECT_NE(warnings.str().find("partial.csv: the trace is incomplete (footfall-trace: complete=0"),
            std::string::npos)
      << warnings.str();
  warnings.str("");
  (void)fsc::render_plots(timed, (dir / "png2").string(), o);
  EXPECT_EQ(warnings.str(), "");  // a complete trace: nothing to say
  fsys::remove_all(dir);
}

