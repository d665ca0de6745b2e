// `footfall merge DIR`: the shard results of a sweep into one table with statistics
// (sweep.hpp). Deterministic: runs ordered by id, numbers printed from the results' exact
// values, statistics in a fixed order with a fixed precision.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <ostream>
#include <set>
#include <sstream>
#include <stdexcept>

#include "footfall/scenarios/json.hpp"
#include "footfall/scenarios/junit.hpp"
#include "footfall/scenarios/output.hpp"
#include "footfall/scenarios/plots.hpp"
#include "footfall/scenarios/scenario_file.hpp"
#include "footfall/scenarios/suite.hpp"
#include "footfall/scenarios/sweep.hpp"

namespace footfall::scenarios {
namespace {

// One JUnit case from a run's JSON (suite_json.cpp run_json): state, error, checks, wall time.
RunReport junit_case(const Json& j, const std::string& id) {
  RunReport c;
  c.scenario = j.at("scenario").as_string();
  c.run_name = id + " " + j.at("run").as_string();
  c.file = j.at("file").as_string();
  const std::string status = j.at("status").as_string();
  c.result.complete = j.at("complete").as_bool();
  c.state = status == "done" && c.result.complete ? RunState::kDone
            : status == "interrupted"              ? RunState::kInterrupted
                                                   : RunState::kFailed;
  c.error = j.at("error").as_string();
  if (c.state == RunState::kFailed && c.error.empty()) c.error = "the result is not complete";
  c.result.wall_s = j.at("wall_s").as_number();
  for (const Json& k : j.at("checks").items()) {
    Check check;
    check.bound.metric = k.at("metric").as_string();
    check.bound.is_min = k.at("bound").as_string() == "min";
    check.bound.limit = k.at("limit").as_number();
    const Json& v = k.at("value");
    check.value = v.is_null() ? std::numeric_limits<double>::quiet_NaN() : v.as_number();
    check.passed = k.at("passed").as_bool();
    check.bound.line = static_cast<int>(k.at("line").as_number());
    c.checks.push_back(std::move(check));
  }
  return c;
}

namespace fsys = std::filesystem;

std::string num17(double v) {
  if (!std::isfinite(v)) return "nan";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string num6(double v) {
  if (!std::isfinite(v)) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string csv_cell(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

struct MergedRun {
  std::string id, base, mode;
  std::map<std::string, std::string> axes;
  std::vector<double> metrics;  // metric_table() order
};

// Regularized incomplete beta I_x(a, b) by its continued fraction (modified Lentz), with the
// symmetry I_x(a, b) = 1 - I_{1-x}(b, a) for convergence.
double incomplete_beta(double x, double a, double b) {
  if (x <= 0) return 0;
  if (x >= 1) return 1;
  if (x > (a + 1) / (a + b + 2)) return 1 - incomplete_beta(1 - x, b, a);
  const double ln_front = std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) +
                          b * std::log1p(-x);
  constexpr double tiny = 1e-300;
  double c = 1, d = 1 - (a + b) * x / (a + 1);
  d = 1 / (std::abs(d) < tiny ? tiny : d);
  double f = d;
  for (int m = 1; m <= 400; ++m) {
    for (int parity = 0; parity < 2; ++parity) {
      const double num = parity == 0 ? m * (b - m) * x / ((a + 2 * m - 1) * (a + 2 * m))
                                     : -(a + m) * (a + b + m) * x / ((a + 2 * m) * (a + 2 * m + 1));
      d = 1 + num * d;
      d = 1 / (std::abs(d) < tiny ? tiny : d);
      c = 1 + num / c;
      if (std::abs(c) < tiny) c = tiny;
      f *= c * d;
    }
    if (std::abs(c * d - 1) < 1e-15) break;
  }
  return std::exp(ln_front) * f / a;
}

// Student's t CDF for t >= 0: 1 - I_{nu/(nu+t^2)}(nu/2, 1/2) / 2.
double t_cdf(double t, double nu) { return 1 - 0.5 * incomplete_beta(nu / (nu + t * t), nu / 2, 0.5); }

struct Stat {
  int n = 0;
  double mean = NAN, sd = NAN, lo = NAN, hi = NAN;
};

Stat stats_of(const std::vector<double>& v) {
  Stat s;
  std::vector<double> x;
  for (double d : v)
    if (std::isfinite(d)) x.push_back(d);
  s.n = static_cast<int>(x.size());
  if (s.n == 0) return s;
  double sum = 0;
  for (double d : x) sum += d;
  s.mean = sum / s.n;
  if (s.n < 2) return s;
  double ss = 0;
  for (double d : x) ss += (d - s.mean) * (d - s.mean);
  s.sd = std::sqrt(ss / (s.n - 1));
  const double half = student_t_quantile(0.975, s.n - 1) * s.sd / std::sqrt(static_cast<double>(s.n));
  s.lo = s.mean - half;
  s.hi = s.mean + half;
  return s;
}

// Axis values sorted numerically when they all are numbers, else as text.
std::vector<std::string> sorted_values(const std::set<std::string>& values) {
  std::vector<std::string> v(values.begin(), values.end());
  const bool numeric = std::all_of(v.begin(), v.end(), [](const std::string& s) {
    char* end = nullptr;
    std::strtod(s.c_str(), &end);
    return !s.empty() && end != nullptr && *end == '\0';
  });
  if (numeric) {
    std::stable_sort(v.begin(), v.end(), [](const std::string& a, const std::string& b) {
      return std::strtod(a.c_str(), nullptr) < std::strtod(b.c_str(), nullptr);
    });
  }
  return v;
}

void write_whole(const std::string& path, const std::string& text) {
  AtomicFile f(path);
  f.stream() << text;
  f.commit();
}

}  // namespace

double student_t_quantile(double p, double nu) {
  if (!(p > 0 && p < 1) || !(nu >= 1)) throw std::invalid_argument("student_t_quantile: p in (0, 1), nu >= 1");
  if (p < 0.5) return -student_t_quantile(1 - p, nu);
  if (p == 0.5) return 0;
  double lo = 0, hi = 1;
  while (t_cdf(hi, nu) < p && hi < 1e12) hi *= 2;
  for (int i = 0; i < 200 && hi - lo > 1e-13 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (t_cdf(mid, nu) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

const std::vector<std::string>& sweep_report_metrics() {
  static const std::vector<std::string> m = {
      "accuracy",
      "paper_accuracy",
      "touchdown_delay_mean",
      "liftoff_delay_mean",
      "settled_swing_rms_continuous",
      "settled_swing_rms_discrete",
      "settled_swing_rms_integral",
      "settled_swing_rms_ratio",
      "bounces",
      "falls",
  };
  return m;
}

MergeReport merge_sweep(const MergeOptions& opt, std::ostream& out, std::ostream& err) {
  MergeReport rep;
  const fsys::path dir(opt.dir);
  bool ok = false;
  const std::string manifest_text = read_file_bytes((dir / "sweep.json").string(), &ok);
  if (!ok) {
    err << "footfall: error: merge: '" << (dir / "sweep.json").string()
        << "' cannot be read: is '" << opt.dir << "' a sweep's --out directory?\n";
    rep.exit_code = 2;
    return rep;
  }
  Json manifest;
  try {
    manifest = Json::parse(manifest_text);
    if (manifest.at("format").as_string() != "footfall-sweep-v1") throw std::runtime_error("format");
  } catch (const std::exception& e) {
    err << "footfall: error: merge: '" << (dir / "sweep.json").string()
        << "' is not a sweep manifest (" << e.what() << ")\n";
    rep.exit_code = 2;
    return rep;
  }
  const std::string sweep_hash = manifest.at("sweep_file_hash").as_string();
  const std::string binary = manifest.at("binary").as_string();
  std::vector<std::string> axis_keys;
  for (const Json& a : manifest.at("axes").items()) axis_keys.push_back(a.as_string());

  // Metric names: the reported ones present in the table, in the table's order for the CSV.
  const auto& table = metric_table();
  std::vector<std::string> metric_names;
  metric_names.reserve(table.size());
  for (const MetricInfo& m : table) metric_names.emplace_back(m.name);

  std::vector<MergedRun> runs;
  std::vector<std::string> problems;
  SuiteReport cases;  // for --junit: one case per run of the manifest
  for (const Json& r : manifest.at("runs").items()) {
    ++rep.runs;
    const std::string id = r.at("id").as_string();
    const std::string path = (dir / "runs" / (id + ".json")).string();
    bool have = false;
    const std::string text = read_file_bytes(path, &have);
    if (!have) {
      rep.missing_ids.push_back(id);
      RunReport missing;
      missing.scenario = manifest.at("sweep").as_string();
      missing.run_name = id;
      cases.runs.push_back(std::move(missing));
      continue;
    }
    try {
      const Json j = Json::parse(text);
      cases.runs.push_back(junit_case(j, id));
      const Json& s = j.at("sweep");
      const auto refuse = [&](const char* what, const std::string& theirs, const std::string& ours) {
        std::string m = path;
        m += ": a result of another ";
        m += what;
        m += " (";
        m += theirs;
        m += ", the manifest's ";
        m += ours;
        m += ")";
        problems.push_back(std::move(m));
      };
      if (s.at("sweep_file_hash").as_string() != sweep_hash)
        refuse("sweep file", s.at("sweep_file_hash").as_string(), sweep_hash);
      else if (s.at("binary").as_string() != binary)
        refuse("footfall binary", s.at("binary").as_string(), binary);
      if (!j.at("complete").as_bool() || j.at("status").as_string() != "done") {
        rep.failed_ids.push_back(id);
        continue;
      }
      MergedRun m;
      m.id = id;
      m.base = s.at("base").as_string();
      m.mode = s.at("mode").as_string();
      for (const auto& [k, v] : s.at("axes").members()) m.axes[k] = v.as_string();
      const SimulationResult res = result_from_run_json(text);
      for (const MetricInfo& mi : table) m.metrics.push_back(mi.value(res));
      runs.push_back(std::move(m));
    } catch (const std::exception& e) {
      problems.push_back(path + ": not a sweep result (" + e.what() + ")");
    }
  }
  if (!problems.empty()) {
    for (const auto& p : problems) err << "footfall: error: merge: " << p << "\n";
    err << "footfall: merge refused: " << problems.size()
        << " result(s) do not belong to this sweep and binary; nothing was written\n";
    rep.exit_code = 2;
    return rep;
  }
  bool junit_failed = false;
  if (!opt.junit_path.empty()) {
    std::sort(cases.runs.begin(), cases.runs.end(),
              [](const RunReport& a, const RunReport& b) { return a.run_name < b.run_name; });
    try {
      write_whole(opt.junit_path,
                  junit_xml(cases, "footfall sweep " + manifest.at("sweep").as_string()));
      rep.written.push_back(opt.junit_path);
    } catch (const std::exception& e) {
      err << "footfall: error: merge: " << e.what() << "\n";
      junit_failed = true;
    }
  }
  std::sort(runs.begin(), runs.end(), [](const MergedRun& a, const MergedRun& b) { return a.id < b.id; });
  std::sort(rep.missing_ids.begin(), rep.missing_ids.end());
  std::sort(rep.failed_ids.begin(), rep.failed_ids.end());
  rep.merged = static_cast<int>(runs.size());

  // merged.csv / merged.json: one row per run, by id.
  std::ostringstream csv, json;
  csv << "id,base,mode";
  for (const auto& k : axis_keys) csv << "," << csv_cell(k);
  for (const auto& m : metric_names) csv << "," << m;
  csv << "\n";
  json << "{\"sweep\": \"" << manifest.at("sweep").as_string() << "\", \"sweep_file_hash\": \""
       << sweep_hash << "\", \"binary\": \"" << binary << "\", \"runs_total\": " << rep.runs
       << ", \"merged\": " << rep.merged << ",\n \"missing\": [";
  for (std::size_t i = 0; i < rep.missing_ids.size(); ++i) json << (i ? ", " : "") << "\"" << rep.missing_ids[i] << "\"";
  json << "],\n \"failed\": [";
  for (std::size_t i = 0; i < rep.failed_ids.size(); ++i) json << (i ? ", " : "") << "\"" << rep.failed_ids[i] << "\"";
  json << "],\n \"runs\": [";
  for (std::size_t r = 0; r < runs.size(); ++r) {
    const MergedRun& m = runs[r];
    csv << m.id << "," << csv_cell(m.base) << "," << m.mode;
    for (const auto& k : axis_keys) csv << "," << csv_cell(m.axes.count(k) ? m.axes.at(k) : "");
    for (double v : m.metrics) csv << "," << num17(v);
    csv << "\n";
    json << (r ? ",\n  " : "\n  ") << "{\"id\": \"" << m.id << "\", \"base\": \"" << m.base
         << "\", \"mode\": \"" << m.mode << "\", \"axes\": {";
    std::size_t a = 0;
    for (const auto& [k, v] : m.axes) json << (a++ ? ", " : "") << "\"" << k << "\": \"" << v << "\"";
    json << "}, \"metrics\": {";
    for (std::size_t i = 0; i < metric_names.size(); ++i) {
      const double v = m.metrics[i];
      json << (i ? ", " : "") << "\"" << metric_names[i] << "\": " << (std::isfinite(v) ? num17(v) : "null");
    }
    json << "}}";
  }
  json << "\n]}\n";

  // stats.md: per axis (mode first), per value, per reported metric.
  std::vector<std::pair<std::string, std::size_t>> report;  // name, index in the table
  for (const std::string& name : sweep_report_metrics()) {
    for (std::size_t i = 0; i < metric_names.size(); ++i)
      if (metric_names[i] == name) report.emplace_back(name, i);
  }
  std::ostringstream md;
  md << "# Sweep '" << manifest.at("sweep").as_string() << "': statistics\n\n"
     << rep.merged << " of " << rep.runs << " runs merged; " << rep.missing_ids.size()
     << " missing, " << rep.failed_ids.size() << " failed (ids in merged.json). Per value: n, mean, "
     << "sample standard deviation, 95 % confidence interval of the mean (Student's t).\n";
  std::vector<std::string> axes_for_stats = {"mode"};
  for (const auto& k : axis_keys) axes_for_stats.push_back(k);
  const auto value_of = [](const MergedRun& m, const std::string& axis) {
    return axis == "mode" ? m.mode : (m.axes.count(axis) ? m.axes.at(axis) : std::string());
  };
  std::map<std::string, std::vector<std::string>> plot_data;  // "<metric>|<axis>" -> rows
  for (const std::string& axis : axes_for_stats) {
    std::set<std::string> values;
    for (const MergedRun& m : runs) values.insert(value_of(m, axis));
    md << "\n## " << axis << "\n\n| " << axis << " | metric | n | mean | sd | 95 % CI |\n|---|---|---|---|---|---|\n";
    for (const std::string& v : sorted_values(values)) {
      for (const auto& [name, idx] : report) {
        std::vector<double> x;
        for (const MergedRun& m : runs)
          if (value_of(m, axis) == v) x.push_back(m.metrics[idx]);
        const Stat s = stats_of(x);
        md << "| " << v << " | " << name << " | " << s.n << " | " << num6(s.mean) << " | "
           << num6(s.sd) << " | [" << num6(s.lo) << ", " << num6(s.hi) << "] |\n";
        if (s.n > 0) {
          std::string row = v;
          for (const double x : {s.mean, std::isfinite(s.lo) ? s.lo : s.mean,
                                 std::isfinite(s.hi) ? s.hi : s.mean}) {
            row += ' ';
            row += num17(x);
          }
          std::string key = name;
          key += '|';
          key += axis;
          plot_data[key].push_back(std::move(row));
        }
      }
    }
  }
  try {
    for (const auto& [name, text] : {std::pair<std::string, std::string>{"merged.csv", csv.str()},
                                     {"merged.json", json.str()},
                                     {"stats.md", md.str()}}) {
      write_whole((dir / name).string(), text);
      rep.written.push_back((dir / name).string());
    }
  } catch (const std::exception& e) {
    err << "footfall: error: " << e.what() << "\n";
    rep.exit_code = 1;
    return rep;
  }
  if (opt.plots && plot_tool_available()) {
    const fsys::path plots = dir / "plots";
    std::error_code ec;
    fsys::create_directories(plots, ec);
    for (const auto& [key, rows] : plot_data) {
      const std::string metric = key.substr(0, key.find('|'));
      const std::string axis = key.substr(key.find('|') + 1);
      if (axis == "mode") continue;
      char* end = nullptr;
      std::strtod(rows.front().c_str(), &end);
      if (end == nullptr || *end != ' ') continue;  // numeric axes only
      std::string safe_axis = axis;
      std::replace(safe_axis.begin(), safe_axis.end(), '.', '_');
      std::string file = metric;
      file += "_vs_";
      file += safe_axis;
      file += ".png";
      const std::string png = (plots / file).string();
      try {
        render_series_plot(rows, axis, metric, png);
        rep.written.push_back(png);
      } catch (const std::exception& e) {
        err << "footfall: warning: plot " << png << ": " << e.what() << "\n";
      }
    }
  }
  out << "merge: " << rep.merged << " of " << rep.runs << " runs merged";
  if (!rep.missing_ids.empty()) out << ", " << rep.missing_ids.size() << " missing";
  if (!rep.failed_ids.empty()) out << ", " << rep.failed_ids.size() << " failed";
  out << " -> " << (dir / "merged.csv").string() << ", merged.json, stats.md\n";
  for (const auto& id : rep.missing_ids) out << "  missing " << id << "\n";
  for (const auto& id : rep.failed_ids) out << "  failed  " << id << "\n";
  rep.exit_code = rep.missing_ids.empty() && rep.failed_ids.empty() && !junit_failed ? 0 : 1;
  return rep;
}

}  // namespace footfall::scenarios
