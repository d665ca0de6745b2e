#include "footfall/scenarios/plots.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "text_format.hpp"

extern char** environ;

namespace footfall::scenarios {
namespace {

namespace fsys = std::filesystem;

constexpr const char* kLegName[] = {"FR", "FL", "RR", "RL"};


// A whole CSV trace in memory (a few MB at most).
struct Csv {
  std::string path;
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;

  int index(const std::string& name) const {  // 0-based
    const auto it = std::find(columns.begin(), columns.end(), name);
    if (it == columns.end())
      throw PlotInputError(path + ": no column '" + name + "' (not a footfall trace?)");
    return static_cast<int>(it - columns.begin());
  }
  int col(const std::string& name) const { return index(name) + 1; }  // gnuplot: 1-based
  double at(size_t r, int idx) const { return rows[r][idx]; }
};

Csv read_csv(const std::string& path, std::ostream* warnings) {
  std::ifstream in(path);
  if (!in) throw PlotInputError(path + ": cannot open the trace");
  Csv c;
  c.path = path;
  std::string line;
  bool trailer = false;  // every footfall trace ends with one (scenarios/README.md)
  if (!std::getline(in, line)) throw PlotInputError(path + ": empty file");
  {
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) c.columns.push_back(cell);
  }
  while (std::getline(in, line)) {
    if (line.rfind("# footfall-trace:", 0) == 0) trailer = true;
    if (warnings != nullptr && line.rfind("# footfall-trace: complete=0", 0) == 0)
      *warnings << "footfall: warning: " << path << ": the trace is incomplete (" << line.substr(2)
                << "); the plots show the samples it has\n";
    if (line.empty() || line[0] == '#') continue;  // the trailer (complete=...) and comments
    std::vector<double> r;
    r.reserve(c.columns.size());
    const char* p = line.c_str();
    while (*p) {
      char* end = nullptr;
      r.push_back(std::strtod(p, &end));
      p = end;
      if (*p == ',') ++p;
      else if (*p) throw PlotInputError(path + ": bad number in row " + std::to_string(c.rows.size() + 1));
    }
    if (r.size() != c.columns.size())
      throw PlotInputError(path + ": row " + std::to_string(c.rows.size() + 1) + " has " +
                      std::to_string(r.size()) + " cells, the header " +
                      std::to_string(c.columns.size()));
    c.rows.push_back(std::move(r));
  }
  if (!trailer)
    throw PlotInputError(path + ": no '# footfall-trace:' trailer line (not a footfall trace, or cut short)");
  if (c.rows.size() < 2) throw PlotInputError(path + ": fewer than 2 samples");
  return c;
}

std::string quote(const std::string& s) {  // gnuplot single-quoted string
  std::string q = "'";
  for (char ch : s) q += ch == '\'' ? std::string("''") : std::string(1, ch);
  return q + "'";
}

std::string find_on_path(const std::string& tool) {
  if (tool.find('/') != std::string::npos)
    return ::access(tool.c_str(), X_OK) == 0 ? tool : std::string();
  const char* path = std::getenv("PATH");
  if (!path) return {};
  std::stringstream ss(path);
  std::string dir;
  while (std::getline(ss, dir, ':')) {
    if (dir.empty()) dir = ".";
    std::string p = dir;
    p += '/';
    p += tool;
    if (::access(p.c_str(), X_OK) == 0) return p;
  }
  return {};
}

// Runs `tool script`; stderr into a temporary file whose text goes into the error.
void run_tool(const std::string& tool, const std::string& script_path, const std::string& err_path) {
  const std::string exe = find_on_path(tool);
  if (exe.empty())
    throw PlotError("plot tool '" + tool +
                    "' not found on PATH: install gnuplot (Debian: apt-get install gnuplot-nox)");
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 2, err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::vector<std::string> args = {exe, script_path};
  std::vector<char*> argv;
  argv.reserve(args.size());
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, exe.c_str(), &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) throw PlotError("cannot run '" + exe + "': " + std::strerror(rc));
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) throw PlotError("waitpid on '" + exe + "' failed");
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::ifstream e(err_path);
    std::stringstream text;
    text << e.rdbuf();
    throw PlotError(exe + " failed (" +
                    (WIFEXITED(status) ? "exit " + std::to_string(WEXITSTATUS(status))
                                       : std::string("killed")) +
                    "): " + text.str());
  }
}

// One figure: a gnuplot script body that draws to the already-set output; rendered to a
// temporary beside `out_png`, renamed into place on success.
void render(const PlotOptions& o, const std::string& out_png, const std::string& body) {
  const fsys::path out(out_png);
  const fsys::path dir = out.has_parent_path() ? out.parent_path() : fsys::path(".");
  const std::string stem = "." + out.filename().string() + "." + std::to_string(::getpid());
  const std::string tmp_png = (dir / (stem + ".tmp.png")).string();
  const std::string script = (dir / (stem + ".gp")).string();
  const std::string errf = (dir / (stem + ".err")).string();
  struct Cleanup {
    std::vector<std::string> files;
    ~Cleanup() {
      std::error_code ec;
      for (const auto& f : files) fsys::remove(f, ec);
    }
  } cleanup{{tmp_png, script, errf}};
  {
    std::ofstream s(script);
    s << "set terminal pngcairo size " << o.width << "," << o.height
      << " font 'sans,10' noenhanced\n";
    s << "set output " << quote(tmp_png) << "\n";
    s << "set datafile separator ','\n";
    s << "set grid\nset key top right box opaque font ',9'\n";
    s << body;
    s << "\nunset multiplot\nset output\n";
    if (!s) throw PlotError(script + ": cannot write the plot script");
  }
  run_tool(o.tool, script, errf);
  std::error_code ec;
  if (!fsys::exists(tmp_png) || fsys::file_size(tmp_png, ec) == 0)
    throw PlotError(o.tool + " wrote no image for " + out_png);
  fsys::rename(tmp_png, out, ec);
  if (ec) throw PlotError("cannot rename into " + out_png + ": " + ec.message());
}

std::string leg_col(const Csv& c, int leg, const std::string& what) {
  return std::to_string(c.col(std::string(kLegName[leg]) + "_" + what));
}

// Indices of s_phi edges (from -> to) of one leg at or after t_start.
std::vector<size_t> edges(const Csv& c, int idx, double t_start, bool to) {
  const int ti = c.index("t[s]");
  std::vector<size_t> e;
  for (size_t r = 1; r < c.rows.size(); ++r)
    if (c.at(r, ti) >= t_start && (c.at(r - 1, idx) > 0.5) != to && (c.at(r, idx) > 0.5) == to)
      e.push_back(r);
  return e;
}

std::string range(double a, double b) { return fmt("[%.6g:%.6g]", a, b); }

}  // namespace

bool plot_tool_available(const std::string& tool) { return !find_on_path(tool).empty(); }

std::vector<std::string> render_plots(const std::string& trace_csv, const std::string& out_dir,
                                      const PlotOptions& o) {
  if (o.leg < 0 || o.leg > 3) throw PlotError("plots: leg must be 0..3");
  const Csv c = read_csv(trace_csv, o.warnings);  // bad input first, whatever the machine has
  if (!plot_tool_available(o.tool))
    throw PlotError("plot tool '" + o.tool +
                    "' not found on PATH: install gnuplot (Debian: apt-get install gnuplot-nox)");
  std::error_code ec;
  fsys::create_directories(out_dir, ec);
  if (ec) throw PlotError(out_dir + ": cannot create: " + ec.message());
  const fsys::path dir(out_dir);
  const std::string data = quote(trace_csv);
  const int ti = c.index("t[s]");
  const double t_first = c.at(0, ti), t_last = c.rows.back()[ti];
  const double t_start = std::min(o.t_start, t_first + 0.5 * (t_last - t_first));
  const std::string L = kLegName[o.leg];
  std::vector<std::string> written;

  // ---- Fig. 3: one swing of the leg (scheduled lift-off to touchdown), with margin.
  {
    const int sphi = c.index(L + "_s_phi[0/1]");
    const auto lo = edges(c, sphi, t_start, false);
    if (lo.empty()) throw PlotInputError(trace_csv + ": leg " + L + " has no scheduled lift-off after t = " +
                                    fmt("%g", t_start) + " s");
    size_t r0 = lo.front(), r1 = r0;
    while (r1 + 1 < c.rows.size() && c.at(r1, sphi) < 0.5) ++r1;
    const double ta = c.at(r0, ti), tb = c.at(r1, ti), m = 0.6 * (tb - ta);
    // y range of the zoom: the observers' estimates over the settled swing (true force ~ 0).
    const int ic = c.index(L + "_fz_continuous[N]"), id = c.index(L + "_fz_discrete[N]");
    // Zoom: from the scheduled lift-off to the last sample of the true swing (an early
    // touchdown ends it before the scheduled one); y over the true swing after its first
    // quarter (the observers' lag after lift-off excluded).
    const int is = c.index(L + "_s[0/1]");
    size_t z1 = r0;
    for (size_t r = r0; r < r1; ++r)
      if (c.at(r, is) < 0.5) z1 = r;
    const double tz = std::max(c.at(z1, ti), ta + 0.25 * (tb - ta));
    double lo_y = -5, hi_y = 5;
    for (size_t r = r0 + (z1 - r0) / 4; r <= z1; ++r)
      if (c.at(r, is) < 0.5)
        for (int idx : {ic, id}) lo_y = std::min(lo_y, c.at(r, idx)), hi_y = std::max(hi_y, c.at(r, idx));
    const double pad = 0.1 * (hi_y - lo_y);
    std::string b;
    b += "set multiplot layout 2,1 title " +
         quote("Fig. 3: " + L + " foot vertical force estimate, continuous vs discrete observer") + "\n";
    b += "set xlabel 't [s]'\nset ylabel 'f_z [N]'\n";
    b += "set object 1 rect from " + fmt("%.6g", ta) + ", graph 0 to " + fmt("%.6g", tb) +
         ", graph 1 fc rgb '#eeeeee' fs solid noborder behind\n";
    const std::string plot = "plot " + data + " skip 1 using 1:" + leg_col(c, o.leg, "fz_true[N]") +
                             " w l lw 2 lc rgb 'black' t 'true', '' skip 1 using 1:" +
                             leg_col(c, o.leg, "fz_continuous[N]") +
                             " w l lw 1.5 lc rgb '#d62728' t 'continuous', '' skip 1 using 1:" +
                             leg_col(c, o.leg, "fz_discrete[N]") +
                             " w l lw 1.5 lc rgb '#1f77b4' t 'discrete', '' skip 1 using 1:" +
                             leg_col(c, o.leg, "fz_integral[N]") +
                             " w l lw 1 dt 2 lc rgb '#2ca02c' t 'integral'\n";
    b += "set title 'one step (shaded: scheduled swing)'\nset xrange " + range(ta - m, tb + m) + "\n" + plot;
    b += "set title 'true swing (zoom)'\nset xrange " + range(ta, tz) + "\nset yrange " +
         range(lo_y - pad, hi_y + pad) + "\n" + plot;
    const std::string out = (dir / "fig3_force_swing.png").string();
    render(o, out, b);
    written.push_back(out);
  }

  // ---- Fig. 7: subphase, foot height, force, P(c) with s and s_hat.
  {
    const double ta = t_start, tb = std::min(t_last, t_start + o.fig7_span);
    std::string b;
    b += "set multiplot layout 4,1 title " + quote("Fig. 7: simulated contact detection, " + L + " foot") + "\n";
    b += "set xrange " + range(ta, tb) + "\nset lmargin 10\nset format x ''\nunset xlabel\n";
    b += "set ylabel 'subphase'\nset yrange [-0.05:1.15]\nplot " + data + " skip 1 using 1:" +
         leg_col(c, o.leg, "subphase[-]") + " w l lw 1.5 lc rgb '#1f77b4' t 'phi', '' skip 1 using 1:(" +
         "$" + leg_col(c, o.leg, "s_phi[0/1]") + "*1.1) w steps lc rgb 'gray' t 's_phi (scheduled stance)'\n";
    b += "set ylabel 'p_z [m]'\nset autoscale y\nplot " + data + " skip 1 using 1:" +
         leg_col(c, o.leg, "pz[m]") + " w l lw 1.5 lc rgb '#9467bd' t 'p_z (measured)', '' skip 1 using 1:" +
         leg_col(c, o.leg, "pz_true[m]") + " w l dt 2 lc rgb 'black' t 'p_z true'\n";
    b += "set ylabel 'f_z [N]'\nplot " + data + " skip 1 using 1:" + leg_col(c, o.leg, "fz_hat[N]") +
         " w l lw 1.5 lc rgb '#ff7f0e' t 'f_z estimate', '' skip 1 using 1:" +
         leg_col(c, o.leg, "fz_true[N]") + " w l dt 2 lc rgb 'black' t 'f_z true'\n";
    b += "set format x '%g'\nset xlabel 't [s]'\nset ylabel 'P(c)'\nset yrange [-0.1:1.25]\nplot " + data +
         " skip 1 using 1:" + leg_col(c, o.leg, "P_contact[-]") +
         " w l lw 1.5 lc rgb '#2ca02c' t 'P(c)', '' skip 1 using 1:($" + leg_col(c, o.leg, "s[0/1]") +
         "*1.1) w steps lw 2 lc rgb 'black' t 's (true)', '' skip 1 using 1:($" +
         leg_col(c, o.leg, "s_hat[0/1]") + "*1.05) w steps lw 1.5 dt 2 lc rgb '#d62728' t 's_hat'\n";
    const std::string out = (dir / "fig7_contact.png").string();
    render(o, out, b);
    written.push_back(out);
  }

  // ---- Fig. 9: an early contact (true touchdown in the second half of the scheduled swing,
  //      at least 3 samples early), preferring one with a bounce, then the earliest.
  {
    int best_leg = -1;
    size_t best_r = 0;
    int best_score = -1;
    for (int l = 0; l < 4; ++l) {
      const int is = c.index(std::string(kLegName[l]) + "_s[0/1]");
      const int ip = c.index(std::string(kLegName[l]) + "_s_phi[0/1]");
      const int iph = c.index(std::string(kLegName[l]) + "_subphase[-]");
      for (size_t r = 1; r < c.rows.size(); ++r) {
        // A touchdown in the second half of the scheduled swing (not a scuff after lift-off).
        if (c.at(r, ti) < t_start || !(c.at(r, is) > 0.5 && c.at(r - 1, is) < 0.5) ||
            c.at(r, ip) > 0.5 || c.at(r, iph) < 0.5)
          continue;
        // Early by how much: samples until the scheduled touchdown.
        size_t k = r;
        while (k < c.rows.size() && c.at(k, ip) < 0.5) ++k;
        const int early = static_cast<int>(k - r);
        // A bounce: s drops again within 50 ms.
        bool bounce = false;
        for (size_t j = r + 1; j < std::min(c.rows.size(), r + 50); ++j)
          if (c.at(j, is) < 0.5) bounce = true;
        const int score = early + (bounce ? 100000 : 0) + (l == o.leg ? 1 : 0);
        if (early >= 3 && score > best_score) best_score = score, best_leg = l, best_r = r;
      }
    }
    if (best_leg >= 0) {
      const double t0 = c.at(best_r, ti);
      const double ta = std::max(t_first, t0 - 0.15), tb = std::min(t_last, t0 + 0.25);
      const int l = best_leg;
      std::string b;
      b += "set multiplot layout 2,1 title " +
           quote(fmt("Fig. 9: unexpected early contact of the %s foot at t = %.3f s", kLegName[l], t0)) + "\n";
      b += "set xrange " + range(ta, tb) + "\nset lmargin 10\nunset xlabel\nset format x ''\n";
      b += "set ylabel 'P(c), states'\nset yrange [-0.1:1.3]\nplot " + data + " skip 1 using 1:" +
           leg_col(c, l, "P_contact[-]") + " w l lw 2 lc rgb '#2ca02c' t 'P(c)', '' skip 1 using 1:($" +
           leg_col(c, l, "s[0/1]") + "*1.2) w steps lw 2 lc rgb 'black' t 's (true)', '' skip 1 using 1:($" +
           leg_col(c, l, "s_hat[0/1]") + "*1.1) w steps lw 1.5 dt 2 lc rgb '#d62728' t 's_hat', '' skip 1 using 1:($" +
           leg_col(c, l, "s_phi[0/1]") + "*1.0) w steps lc rgb 'gray' t 's_phi'\n";
      b += "set format x '%g'\nset xlabel 't [s]'\nset ylabel 'f_z [N]'\nset autoscale y\nplot " + data +
           " skip 1 using 1:" + leg_col(c, l, "fz_true[N]") + " w l lw 2 lc rgb 'black' t 'f_z true', '' skip 1 using 1:" +
           leg_col(c, l, "fz_hat[N]") + " w l lw 1.5 lc rgb '#ff7f0e' t 'f_z estimate'\n";
      const std::string out = (dir / "fig9_early_contact.png").string();
      render(o, out, b);
      written.push_back(out);
    }
  }
  return written;
}

std::string render_comparison_plot(const std::string& timed_csv, const std::string& event_csv,
                                   const std::string& out_png, const PlotOptions& o) {
  const Csv a = read_csv(timed_csv, o.warnings), e = read_csv(event_csv, o.warnings);
  if (!plot_tool_available(o.tool))
    throw PlotError("plot tool '" + o.tool +
                    "' not found on PATH: install gnuplot (Debian: apt-get install gnuplot-nox)");
  const fsys::path out(out_png);
  if (out.has_parent_path()) {
    std::error_code ec;
    fsys::create_directories(out.parent_path(), ec);
  }
  auto peak = [](const Csv& c) {
    std::string s = "(mx4(";
    for (int l = 0; l < 4; ++l) s += (l ? ",$" : "$") + leg_col(c, l, "fz_true[N]");
    return s + "))";
  };
  std::string b;
  b += "mx(a,b) = a > b ? a : b\nmx4(a,b,c,d) = mx(mx(a,b),mx(c,d))\n";
  b += "set multiplot layout 2,1 title 'timed vs event-based gait: trunk pitch and peak foot force'\n";
  b += "set xlabel 't [s]'\nset lmargin 10\n";
  b += "set ylabel 'pitch [deg]'\nplot " + quote(timed_csv) + " skip 1 using 1:($" +
       std::to_string(a.col("pitch[rad]")) + "*180/pi) w l lw 1.5 lc rgb '#1f77b4' t 'timed', " +
       quote(event_csv) + " skip 1 using 1:($" + std::to_string(e.col("pitch[rad]")) +
       "*180/pi) w l lw 1.5 lc rgb '#d62728' t 'event'\n";
  b += "set ylabel 'max_legs f_z true [N]'\nplot " + quote(timed_csv) + " skip 1 using 1:" + peak(a) +
       " w l lw 1 lc rgb '#1f77b4' t 'timed', " + quote(event_csv) + " skip 1 using 1:" + peak(e) +
       " w l lw 1 lc rgb '#d62728' t 'event'\n";
  render(o, out_png, b);
  return out_png;
}

std::string render_series_plot(const std::vector<std::string>& rows, const std::string& x_label,
                               const std::string& y_label, const std::string& out_png,
                               const PlotOptions& o) {
  if (rows.empty()) throw PlotError("series plot " + out_png + ": no points");
  std::string body = "$points << EOD\n";
  for (std::string r : rows) {
    std::replace(r.begin(), r.end(), ' ', ',');
    body += r + "\n";
  }
  body += "EOD\nset xlabel " + quote(x_label) + "\nset ylabel " + quote(y_label) +
          "\nset offsets graph 0.05, graph 0.05, graph 0.05, graph 0.05\n"
          "plot $points using 1:2:3:4 with yerrorbars pt 7 lc rgb '#1f77b4' title 'mean, 95 % CI', "
          "$points using 1:2 with lines lc rgb '#1f77b4' notitle\n";
  PlotOptions small = o;
  small.width = 800;
  small.height = 500;
  render(small, out_png, body);
  return out_png;
}

}  // namespace footfall::scenarios
