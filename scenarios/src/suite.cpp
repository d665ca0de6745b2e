#include "footfall/scenarios/suite.hpp"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <sstream>
#include <thread>

#include "footfall/scenarios/output.hpp"

namespace footfall::scenarios {

namespace fc = footfall::control;
namespace fe = footfall::estimator;
namespace fsys = std::filesystem;

bool RunReport::passed() const {
  if (!error.empty()) return false;
  for (const Check& c : checks)
    if (!c.passed) return false;
  return true;
}

std::vector<std::string> list_scenario_files(const std::string& dir) {
  std::error_code ec;
  if (!fsys::is_directory(dir, ec))
    throw std::runtime_error("'" + dir + "' is not a directory of scenario files");
  std::vector<std::string> files;
  for (const auto& entry : fsys::directory_iterator(dir)) {
    if (!entry.is_regular_file()) continue;
    const std::string ext = entry.path().extension().string();
    if (ext == ".yaml" || ext == ".yml") files.push_back(entry.path().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::vector<ScenarioFile> load_scenario_files(const std::vector<std::string>& files,
                                              std::vector<std::string>& errors) {
  std::vector<ScenarioFile> out;
  for (const std::string& f : files) {
    try {
      out.push_back(load_scenario_file(f));
    } catch (const std::exception& e) {
      errors.push_back(e.what());
    }
  }
  // Two files may not share a name: their outputs would collide.
  for (size_t i = 0; i < out.size(); ++i)
    for (size_t j = 0; j < i; ++j)
      if (out[i].name == out[j].name)
        errors.push_back(out[i].path + ": name '" + out[i].name + "' is also used by " +
                         out[j].path);
  return out;
}

// ---------------------------------------------------------------------------------------------
// Trace comparison

namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

bool same_vec(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return same_bits(a.x(), b.x()) && same_bits(a.y(), b.y()) && same_bits(a.z(), b.z());
}

}  // namespace

bool traces_identical(const SimulationResult& a, const SimulationResult& b, std::string* where) {
  auto diff = [&](size_t k, int leg, const char* field) {
    if (where) {
      std::ostringstream s;
      s << "sample " << k;
      if (k < a.trace.size()) s << " (t = " << a.trace[k].t << " s)";
      if (leg >= 0) s << ", leg " << model::kLegNames[leg];
      s << ": " << field << " differs";
      *where = s.str();
    }
    return false;
  };
  if (a.trace.size() != b.trace.size()) {
    if (where)
      *where = "trace lengths differ: " + std::to_string(a.trace.size()) + " vs " +
               std::to_string(b.trace.size());
    return false;
  }
  for (size_t k = 0; k < a.trace.size(); ++k) {
    const Sample& x = a.trace[k];
    const Sample& y = b.trace[k];
    if (!same_bits(x.t, y.t)) return diff(k, -1, "t");
    if (!same_vec(x.p_WB, y.p_WB)) return diff(k, -1, "p_WB");
    if (!same_vec(x.rpy, y.rpy)) return diff(k, -1, "rpy");
    if (!same_vec(x.v_WB, y.v_WB)) return diff(k, -1, "v_WB");
    if (!same_bits(x.ground_z, y.ground_z)) return diff(k, -1, "ground_z");
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const LegSample& p = x.legs[leg];
      const LegSample& q = y.legs[leg];
      if (p.s != q.s) return diff(k, leg, "s");
      if (!same_vec(p.f_true_W, q.f_true_W)) return diff(k, leg, "f_true_W");
      if (!same_bits(p.p_z_true, q.p_z_true)) return diff(k, leg, "p_z_true");
      if (p.s_phi != q.s_phi) return diff(k, leg, "s_phi");
      if (!same_bits(p.subphase, q.subphase)) return diff(k, leg, "subphase");
      if (!same_bits(p.p_z, q.p_z)) return diff(k, leg, "p_z");
      if (!same_bits(p.p_phase, q.p_phase)) return diff(k, leg, "p_phase");
      if (!same_bits(p.p_height, q.p_height)) return diff(k, leg, "p_height");
      if (!same_bits(p.p_force, q.p_force)) return diff(k, leg, "p_force");
      if (!same_bits(p.p_contact, q.p_contact)) return diff(k, leg, "p_contact");
      if (p.s_hat != q.s_hat) return diff(k, leg, "s_hat");
      if (p.mode != q.mode) return diff(k, leg, "mode");
      if (!same_vec(p.f_hat_W, q.f_hat_W)) return diff(k, leg, "f_hat_W");
      for (int o = 0; o < fe::kNumObserverKinds; ++o)
        if (!same_vec(p.f_obs_W[o], q.f_obs_W[o])) return diff(k, leg, "f_obs_W");
      if (p.action != q.action) return diff(k, leg, "action");
    }
  }
  return true;
}

// ---------------------------------------------------------------------------------------------
// JSON

namespace {

std::string json_string(std::string_view s) {
  std::string out = "\"";
  for (const char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\r': out += "\\r"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          out += buf;
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

std::string json_number(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// A tiny JSON object writer (keys in insertion order).
class Obj {
 public:
  Obj& num(std::string_view k, double v) { return raw(k, json_number(v)); }
  Obj& integer(std::string_view k, long long v) { return raw(k, std::to_string(v)); }
  Obj& str(std::string_view k, std::string_view v) { return raw(k, json_string(v)); }
  Obj& boolean(std::string_view k, bool v) { return raw(k, v ? "true" : "false"); }
  Obj& raw(std::string_view k, const std::string& json) {
    s_ += (s_.empty() ? "{" : ", ") + json_string(k) + ": " + json;
    return *this;
  }
  std::string str() const { return s_.empty() ? "{}" : s_ + "}"; }

 private:
  std::string s_;
};

std::string json_array(const std::vector<std::string>& items) {
  std::string s = "[";
  for (size_t i = 0; i < items.size(); ++i) s += (i ? ", " : "") + items[i];
  return s + "]";
}

std::string delays_json(const EdgeDelays& d) {
  return Obj()
      .integer("count", d.count)
      .num("mean_ms", 1e3 * d.mean_s)
      .num("max_ms", 1e3 * d.max_s)
      .num("min_ms", 1e3 * d.min_s)
      .str();
}

std::string detection_json(const DetectionMetrics& d) {
  return Obj()
      .integer("samples", d.samples)
      .num("accuracy", d.accuracy)
      .integer("touchdowns", d.touchdowns)
      .integer("liftoffs", d.liftoffs)
      .raw("touchdown_delay", delays_json(d.touchdown_delay))
      .raw("liftoff_delay", delays_json(d.liftoff_delay))
      .integer("missed_contacts", d.missed_contacts)
      .integer("false_detections", d.false_detections)
      .integer("bounces", d.bounces)
      .str();
}

std::string per_observer(const std::array<double, fe::kNumObserverKinds>& v) {
  Obj o;
  for (int k = 0; k < fe::kNumObserverKinds; ++k)
    o.num(fe::observer_kind_name(static_cast<fe::ObserverKind>(k)), v[k]);
  return o.str();
}

std::string check_json(const Check& c) {
  return Obj()
      .str("metric", c.bound.metric)
      .str("bound", c.bound.is_min ? "min" : "max")
      .num("limit", c.bound.limit)
      .num("value", c.value)
      .boolean("passed", c.passed)
      .integer("line", c.bound.line)
      .str();
}

std::string metrics_json(const SimulationResult& r) {
  Obj o;
  for (const MetricInfo& m : metric_table()) o.num(m.name, m.value(r));
  return o.str();
}

}  // namespace

std::string run_json(const RunReport& run) {
  const SimulationResult& r = run.result;
  std::vector<std::string> legs, checks;
  for (int leg = 0; leg < kNumLegs; ++leg)
    legs.push_back(Obj()
                       .str("leg", model::kLegNames[leg])
                       .raw("detection", detection_json(r.detection_per_leg[leg]))
                       .str());
  for (const Check& c : run.checks) checks.push_back(check_json(c));
  const LocomotionMetrics& l = r.locomotion;
  return Obj()
             .str("run", run.run_name)
             .str("scenario", run.scenario)
             .str("file", run.file)
             .str("mode", mode_key(run.mode))
             .boolean("passed", run.passed())
             .str("error", run.error)
             .num("duration_s", run.duration)
             .raw("metrics", metrics_json(r))
             .raw("checks", json_array(checks))
             .raw("detection", detection_json(r.detection))
             .raw("legs", json_array(legs))
             .raw("force_rms_N", Obj()
                                     .raw("swing", per_observer(r.force.swing))
                                     .raw("swing_settled", per_observer(r.force.swing_settled))
                                     .raw("stance", per_observer(r.force.stance))
                                     .str())
             .raw("locomotion", Obj()
                                    .boolean("fell", l.fell)
                                    .num("t_end_s", l.t_end)
                                    .num("max_height_dev_m", l.max_height_dev)
                                    .num("max_roll_deg", l.max_roll_deg)
                                    .num("max_pitch_deg", l.max_pitch_deg)
                                    .num("mean_vx_m_s", l.mean_vx)
                                    .integer("touchdown_bounces", l.touchdown_bounces)
                                    .num("peak_normal_force_N", l.peak_normal_force)
                                    .str())
             .integer("estimator_rejected", r.estimator_rejected)
             .raw("integrator", Obj()
                                    .integer("steps", r.integrator.steps)
                                    .integer("rhs_evals", r.integrator.rhs_evals)
                                    .integer("jac_evals", r.integrator.jac_evals)
                                    .integer("error_test_fails", r.integrator.error_test_fails)
                                    .integer("nonlinear_fails", r.integrator.nonlinear_fails)
                                    .str())
             .num("wall_s", r.wall_s)
             .str() +
         "\n";
}

// ---------------------------------------------------------------------------------------------
// The table

namespace {

std::string fmt(const char* f, double v) {
  if (!std::isfinite(v)) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

}  // namespace

void print_summary(const SuiteReport& report, std::ostream& out) {
  char line[512];
  std::snprintf(line, sizeof line,
                "%-24s %-5s %7s %7s %7s %5s %5s %20s %5s %5s %6s %6s %6s\n", "scenario", "mode",
                "acc[%]", "TDmean", "TDmax", "miss", "false", "swingRMS c/d/i[N]", "c/d",
                "falls", "roll", "pitch", "result");
  out << line;
  std::snprintf(line, sizeof line, "%-24s %-5s %7s %7s %7s %5s %5s %20s %5s %5s %6s %6s %6s\n",
                "", "", "", "[ms]", "[ms]", "", "", "(settled swing)", "", "", "[deg]", "[deg]",
                "");
  out << line;
  constexpr int C = 0, D = 1, I = 2;
  for (const RunReport& run : report.runs) {
    const SimulationResult& r = run.result;
    const auto& sw = r.force.swing_settled;
    const std::string rms = fmt("%.1f", sw[C]) + "/" + fmt("%.1f", sw[D]) + "/" + fmt("%.1f", sw[I]);
    const bool has_td = r.detection.touchdown_delay.count > 0;
    std::snprintf(line, sizeof line,
                  "%-24s %-5s %7s %7s %7s %5d %5d %20s %5s %5d %6s %6s %6s\n",
                  run.scenario.c_str(), std::string(mode_key(run.mode)).c_str(),
                  fmt("%.2f", 100 * r.detection.accuracy).c_str(),
                  has_td ? fmt("%.1f", 1e3 * r.detection.touchdown_delay.mean_s).c_str() : "-",
                  has_td ? fmt("%.1f", 1e3 * r.detection.touchdown_delay.max_s).c_str() : "-",
                  r.detection.missed_contacts, r.detection.false_detections, rms.c_str(),
                  fmt("%.2f", sw[C] / sw[D]).c_str(), r.locomotion.fell ? 1 : 0,
                  fmt("%.2f", r.locomotion.max_roll_deg).c_str(),
                  fmt("%.2f", r.locomotion.max_pitch_deg).c_str(),
                  !run.error.empty() ? "ERROR" : run.passed() ? "pass" : "FAIL");
    out << line;
  }
  int failed = 0;
  for (const RunReport& run : report.runs) {
    if (!run.error.empty()) out << "ERROR " << run.run_name << ": " << run.error << "\n";
    for (const Check& c : run.checks)
      if (!c.passed) out << "FAIL  " << run.run_name << ": " << describe_check(c) << "  [" << run.file << ":" << c.bound.line << "]\n";
    if (!run.passed()) ++failed;
  }
  if (report.determinism_checked)
    out << "determinism (" << report.determinism_run << "): "
        << (report.determinism_ok ? "ok, " : "MISMATCH, ") << report.determinism_detail << "\n";
  if (!report.output_error.empty()) out << "outputs: " << report.output_error << "\n";
  std::snprintf(line, sizeof line, "%zu runs, %d failed; wall %.1f s\n", report.runs.size(), failed,
                report.wall_s);
  out << line;
}

// ---------------------------------------------------------------------------------------------
// Running

namespace {

struct Job {
  const ScenarioFile* file = nullptr;
  fc::ControlMode mode = fc::ControlMode::kTimed;
  int slot = -1;          // index into report.runs; -1: the determinism rerun
  bool keep_trace = false;
};

std::string output_stem(const RunReport& r) {
  return r.scenario + "." + std::string(mode_key(r.mode));
}

std::string summary_json(const SuiteReport& rep, const std::vector<std::string>& files) {
  std::vector<std::string> runs, fl;
  int failed = 0;
  for (const RunReport& r : rep.runs) {
    std::vector<std::string> failed_checks;
    for (const Check& c : r.checks)
      if (!c.passed) failed_checks.push_back(json_string(describe_check(c)));
    if (!r.passed()) ++failed;
    runs.push_back(Obj()
                       .str("run", r.run_name)
                       .str("scenario", r.scenario)
                       .str("mode", mode_key(r.mode))
                       .str("file", r.file)
                       .boolean("passed", r.passed())
                       .str("error", r.error)
                       .raw("failed_checks", json_array(failed_checks))
                       .raw("metrics", metrics_json(r.result))
                       .num("wall_s", r.result.wall_s)
                       .str());
  }
  for (const auto& f : files) fl.push_back(json_string(f));
  return Obj()
             .raw("files", json_array(fl))
             .integer("runs_total", static_cast<long long>(rep.runs.size()))
             .integer("runs_failed", failed)
             .raw("determinism", Obj()
                                     .boolean("checked", rep.determinism_checked)
                                     .str("run", rep.determinism_run)
                                     .boolean("identical", rep.determinism_ok)
                                     .str("detail", rep.determinism_detail)
                                     .str())
             .integer("exit_code", rep.exit_code)
             .num("wall_s", rep.wall_s)
             .raw("runs", json_array(runs))
             .str() +
         "\n";
}

void write_text(const std::string& path, const std::string& text) {
  AtomicFile f(path);
  f.stream() << text;
  f.commit();
}

}  // namespace

SuiteReport run_scenarios(const std::vector<std::string>& files, const SuiteOptions& opt) {
  const auto wall0 = std::chrono::steady_clock::now();
  std::ostream& out = opt.out ? *opt.out : std::cout;
  std::ostream& err = opt.err ? *opt.err : std::cerr;
  SuiteReport rep;
  auto finish = [&](int code) {
    rep.exit_code = code;
    rep.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    return rep;
  };

  // 1. Validate everything before anything runs.
  if (files.empty()) {
    rep.file_errors.push_back("no scenario files given");
    err << "footfall: error: no scenario files\n";
    return finish(kExitBadInput);
  }
  std::vector<ScenarioFile> scenarios = load_scenario_files(files, rep.file_errors);
  for (const std::string& name : opt.only)
    if (std::none_of(scenarios.begin(), scenarios.end(),
                     [&](const ScenarioFile& s) { return s.name == name; }))
      rep.file_errors.push_back("--only: no scenario named '" + name + "'");
  if (!rep.file_errors.empty()) {
    for (const auto& e : rep.file_errors) err << "footfall: error: " << e << "\n";
    err << "footfall: " << rep.file_errors.size()
        << " problem(s) in the scenario files; nothing was run\n";
    return finish(kExitBadInput);
  }

  // 2. Jobs: scenario x mode.
  std::vector<Job> jobs;
  for (const ScenarioFile& sf : scenarios) {
    if (!opt.only.empty() && std::find(opt.only.begin(), opt.only.end(), sf.name) == opt.only.end())
      continue;
    for (const fc::ControlMode mode : sf.modes) {
      RunReport r;
      r.scenario = sf.name;
      r.file = sf.path;
      r.mode = mode;
      r.run_name = sf.name + "/" + std::string(mode_key(mode));
      r.duration = sf.config.duration;
      jobs.push_back({&sf, mode, static_cast<int>(rep.runs.size()), false});
      rep.runs.push_back(std::move(r));
    }
  }
  if (opt.determinism_check && !jobs.empty()) {
    int pick = -1;
    if (opt.determinism_run.empty()) {
      pick = 0;
      for (size_t i = 1; i < jobs.size(); ++i)
        if (rep.runs[i].duration < rep.runs[pick].duration) pick = static_cast<int>(i);
    } else {
      for (size_t i = 0; i < jobs.size() && pick < 0; ++i)
        if (rep.runs[i].run_name == opt.determinism_run || rep.runs[i].scenario == opt.determinism_run)
          pick = static_cast<int>(i);
      if (pick < 0) {
        rep.file_errors.push_back("determinism check: no run named '" + opt.determinism_run + "'");
        err << "footfall: error: " << rep.file_errors.back() << "\n";
        return finish(kExitBadInput);
      }
    }
    jobs[pick].keep_trace = true;
    Job again = jobs[pick];
    again.slot = -1;
    jobs.push_back(again);
    rep.determinism_checked = true;
    rep.determinism_run = rep.runs[pick].run_name;
  }

  if (!opt.out_dir.empty()) {
    std::error_code ec;
    fsys::create_directories(opt.out_dir, ec);
    if (ec) {
      err << "footfall: error: cannot create output directory '" << opt.out_dir
          << "': " << ec.message() << "\n";
      return finish(kExitBadInput);
    }
  }

  // 3. Run on a pool; longest jobs first for a balanced finish.
  std::vector<size_t> order(jobs.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return jobs[a].file->config.duration > jobs[b].file->config.duration;
  });
  SimulationResult rerun;
  std::string rerun_error;
  std::atomic<size_t> next{0};
  std::mutex mu;
  size_t done = 0;
  const bool tty = ::isatty(STDERR_FILENO) && opt.err == nullptr;
  int threads = opt.jobs > 0 ? opt.jobs : static_cast<int>(std::thread::hardware_concurrency());
  threads = std::clamp<int>(threads, 1, static_cast<int>(std::max<size_t>(1, jobs.size())));
  if (opt.progress) {
    err << "footfall: " << jobs.size() << " runs on " << threads << " thread(s)"
        << (tty ? "" : "\n");
    err.flush();
  }

  auto worker = [&] {
    for (;;) {
      const size_t i = next.fetch_add(1);
      if (i >= order.size()) return;
      const Job& job = jobs[order[i]];
      SimulationConfig cfg = job.file->config_for(job.mode);
      const bool want_trace = job.keep_trace || job.slot < 0 || opt.write_traces;
      cfg.record_trace = want_trace;
      SimulationResult res;
      std::string error;
      try {
        res = run_simulation(cfg);
      } catch (const std::exception& e) {
        error = e.what();
      }
      std::string out_error;
      if (job.slot >= 0) {
        RunReport& r = rep.runs[job.slot];
        r.result = std::move(res);
        r.error = error;
        if (error.empty()) r.checks = check_expectations(job.file->expectations_for(job.mode), r.result);
        if (!opt.out_dir.empty()) {
          try {
            const std::string stem = (fsys::path(opt.out_dir) / output_stem(r)).string();
            write_text(stem + ".json", run_json(r));
            std::lock_guard<std::mutex> lock(mu);
            rep.written.push_back(stem + ".json");
          } catch (const std::exception& e) {
            out_error = e.what();
          }
          if (opt.write_traces && error.empty()) {
            try {
              const std::string csv = (fsys::path(opt.out_dir) / output_stem(r)).string() + ".csv";
              write_trace_csv(r.result, csv);
              std::lock_guard<std::mutex> lock(mu);
              rep.written.push_back(csv);
            } catch (const std::exception& e) {
              out_error = e.what();
            }
          }
        }
        if (!job.keep_trace) {
          r.result.trace.clear();
          r.result.trace.shrink_to_fit();
        }
      } else {
        rerun = std::move(res);
        rerun_error = error;
      }
      std::lock_guard<std::mutex> lock(mu);
      if (!out_error.empty() && rep.output_error.empty()) rep.output_error = out_error;
      ++done;
      if (opt.progress) {
        const std::string name =
            job.slot >= 0 ? rep.runs[job.slot].run_name : "determinism rerun";
        const bool ok = job.slot >= 0 ? rep.runs[job.slot].passed() : error.empty();
        const double el =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
        constexpr int kBar = 24;
        const int filled = static_cast<int>(kBar * done / jobs.size());
        char buf[256];
        std::snprintf(buf, sizeof buf, "%s[%s%s] %zu/%zu %5.1f s  %-28s %s", tty ? "\r" : "",
                      std::string(filled, '#').c_str(), std::string(kBar - filled, '.').c_str(),
                      done, jobs.size(), el, name.c_str(), ok ? "ok" : "FAIL");
        err << buf << (tty ? "" : "\n");
        err.flush();
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  if (opt.progress && tty) err << "\n";

  // 4. Determinism.
  if (rep.determinism_checked) {
    RunReport* first = nullptr;
    for (auto& r : rep.runs)
      if (r.run_name == rep.determinism_run) first = &r;
    std::string where;
    if (!first->error.empty() || !rerun_error.empty()) {
      rep.determinism_ok = false;
      rep.determinism_detail = "a run failed: " + (first->error.empty() ? rerun_error : first->error);
    } else if (traces_identical(first->result, rerun, &where)) {
      rep.determinism_detail = "bit-identical (" + std::to_string(rerun.trace.size()) + " samples)";
    } else {
      rep.determinism_ok = false;
      rep.determinism_detail = where;
    }
    first->result.trace.clear();
    first->result.trace.shrink_to_fit();
  }

  bool all_passed = rep.determinism_ok && rep.output_error.empty();
  for (const RunReport& r : rep.runs) all_passed = all_passed && r.passed();
  finish(all_passed ? kExitPass : kExitFail);

  // 5. Summary JSON (written last, whole or not at all) and the table.
  if (!opt.out_dir.empty()) {
    const std::string path = (fsys::path(opt.out_dir) / "summary.json").string();
    try {
      write_text(path, summary_json(rep, files));
      rep.written.push_back(path);
    } catch (const std::exception& e) {
      rep.output_error = e.what();
      rep.exit_code = kExitFail;
    }
  }
  print_summary(rep, out);
  out.flush();
  return rep;
}

SuiteReport run_suite(const std::string& dir, const SuiteOptions& options) {
  std::vector<std::string> files;
  try {
    files = list_scenario_files(dir);
  } catch (const std::exception& e) {
    SuiteReport rep;
    rep.file_errors.push_back(e.what());
    (options.err ? *options.err : std::cerr) << "footfall: error: " << e.what() << "\n";
    rep.exit_code = kExitBadInput;
    return rep;
  }
  if (files.empty()) {
    SuiteReport rep;
    rep.file_errors.push_back("no *.yaml files in '" + dir + "'");
    (options.err ? *options.err : std::cerr) << "footfall: error: " << rep.file_errors.back() << "\n";
    rep.exit_code = kExitBadInput;
    return rep;
  }
  return run_scenarios(files, options);
}

}  // namespace footfall::scenarios
