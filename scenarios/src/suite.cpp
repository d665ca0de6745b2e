#include "footfall/scenarios/suite.hpp"

#include "footfall/scenarios/build_info.hpp"
#include "footfall/scenarios/fmu_signals.hpp"

#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <atomic>
#include <bit>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <sstream>
#include <thread>

#include "footfall/scenarios/interrupt.hpp"
#include "footfall/scenarios/json.hpp"
#include "footfall/scenarios/junit.hpp"
#include "footfall/scenarios/output.hpp"

namespace footfall::scenarios {

namespace fc = footfall::control;
namespace fe = footfall::estimator;
namespace fsys = std::filesystem;

std::string_view run_state_name(RunState state) {
  switch (state) {
    case RunState::kNotStarted: return "not_started";
    case RunState::kRunning: return "running";
    case RunState::kDone: return "done";
    case RunState::kFailed: return "failed";
    case RunState::kInterrupted: return "interrupted";
  }
  return "unknown";
}

bool RunReport::passed() const {
  if (state != RunState::kDone || !error.empty()) return false;
  for (const Check& c : checks)
    if (!c.passed) return false;
  return true;
}

std::vector<std::string> list_scenario_files(const std::string& dir) {
  std::error_code ec;
  if (!fsys::is_directory(dir, ec))
    throw std::runtime_error("'" + dir + "' is not a directory of scenario files");
  std::vector<std::string> files;
  // Every *.yaml / *.yml entry but a directory is listed, also a dangling link, a link loop or
  // a FIFO: load_scenario_file then reports each bad one by name and nothing is run.
  fsys::directory_iterator it(dir, ec), end;
  if (ec) throw std::runtime_error("cannot list '" + dir + "': " + ec.message());
  for (; it != end; it.increment(ec)) {
    if (ec) throw std::runtime_error("cannot list '" + dir + "': " + ec.message());
    const std::string ext = it->path().extension().string();
    std::error_code sec;
    if (ext != ".yaml" && ext != ".yml") continue;
    if (fsys::is_directory(it->path(), sec)) continue;
    files.push_back(it->path().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::vector<ScenarioFile> load_scenario_files(const std::vector<std::string>& files,
                                              std::vector<std::string>& errors,
                                              const ScenarioOverrides& overrides) {
  std::vector<ScenarioFile> out;
  for (const std::string& f : files) {
    try {
      out.push_back(load_scenario_file(f, overrides));
    } catch (const std::exception& e) {
      errors.emplace_back(e.what());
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

bool same_bits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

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
    if (x.sensor_fault != y.sensor_fault) return diff(k, -1, "sensor_fault");
    if (x.estimator_status != y.estimator_status) return diff(k, -1, "estimator_status");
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
      if (p.force_valid != q.force_valid) return diff(k, leg, "force_valid");
    }
  }
  return true;
}

// ---------------------------------------------------------------------------------------------
// JSON

namespace {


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
      .num("p95_ms", 1e3 * d.p95_s)
      .num("mean_s", d.mean_s)
      .num("max_s", d.max_s)
      .num("min_s", d.min_s)
      .num("p95_s", d.p95_s)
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
      .integer("paper_samples", d.paper_samples)
      .num("paper_accuracy", d.paper_accuracy)
      .raw("touchdown_vs_schedule", delays_json(d.touchdown_vs_schedule))
      .raw("liftoff_vs_schedule", delays_json(d.liftoff_vs_schedule))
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

std::string build_json() {
  return Obj()
      .str("version", build_version())
      .str("revision", build_revision())
      .str("id", build_id())
      .str();
}

std::string run_json(const RunReport& run) {
  const SimulationResult& r = run.result;
  std::vector<std::string> legs, checks;
  for (int leg = 0; leg < kNumLegs; ++leg)
    legs.push_back(Obj()
                       .str("leg", model::kLegNames[leg])
                       .raw("detection", detection_json(r.detection_per_leg[leg]))
                       .str());
  for (const Check& c : run.checks) checks.push_back(check_json(c));
  // The estimator outputs the run did not have (an external FMU's; NaN in the trace).
  std::vector<std::string> missing;
  const fmu::EstimatorOutputsAvailable& a = r.estimator_outputs;
  for (const auto& [ok, name] : {std::pair{a.p_contact, "p_contact"},
                                 {a.p_phase, "p_phase"},
                                 {a.p_height, "p_height"},
                                 {a.p_force, "p_force"},
                                 {a.f_hat_W, "f_hat_W"},
                                 {a.mode, "mode"},
                                 {a.force_valid, "force_valid"},
                                 {a.status, "estimator_status"}})
    if (!ok) missing.push_back(json_string(name));
  const LocomotionMetrics& l = r.locomotion;
  return Obj()
             .str("run", run.run_name)
             .str("scenario", run.scenario)
             .str("file", run.file)
             .str("mode", mode_key(run.mode))
             .boolean("passed", run.passed())
             .str("error", run.error)
             .num("duration_s", run.duration)
             .raw("robot", r.robot_json.empty() ? "null" : r.robot_json)
             .raw("metrics", r.outcome == RunOutcome::kError ? "null" : metrics_json(r))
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
             .raw("estimator_outputs_not_available", json_array(missing))
             .boolean("complete", r.complete && run.state == RunState::kDone)  // failed: never
             .str("status", run_state_name(run.state))
             .raw("stop", Obj()
                              .str("outcome", run_outcome_name(r.outcome))
                              .num("time_s", r.stop_time)
                              .num("failure_time_s", r.failure_time)
                              .str("reason", r.stop_reason)
                              .str())
             .raw("faults", Obj()
                                .integer("sensor_faulted_samples", r.sensor_faulted_samples)
                                .integer("estimator_resyncs", r.estimator_resyncs)
                                .str())
             .raw("resume", Obj()
                                .str("key", run.key)
                                .str("binary_hash", binary_hash())
                                .str())
             .raw("build", build_json())
             .str("trace_error", run.output_error)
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

namespace {

void read_delays(const Json& j, EdgeDelays& d) {
  d.count = static_cast<int>(j.at("count").as_number());
  d.mean_s = j.at("mean_s").as_number();
  d.max_s = j.at("max_s").as_number();
  d.min_s = j.at("min_s").as_number();
  d.p95_s = j.at("p95_s").as_number();
}

void read_detection(const Json& j, DetectionMetrics& d) {
  d.samples = static_cast<int>(j.at("samples").as_number());
  d.accuracy = j.at("accuracy").as_number();
  d.touchdowns = static_cast<int>(j.at("touchdowns").as_number());
  d.liftoffs = static_cast<int>(j.at("liftoffs").as_number());
  read_delays(j.at("touchdown_delay"), d.touchdown_delay);
  read_delays(j.at("liftoff_delay"), d.liftoff_delay);
  d.missed_contacts = static_cast<int>(j.at("missed_contacts").as_number());
  d.false_detections = static_cast<int>(j.at("false_detections").as_number());
  d.bounces = static_cast<int>(j.at("bounces").as_number());
  d.paper_samples = static_cast<int>(j.at("paper_samples").as_number());
  d.paper_accuracy = j.at("paper_accuracy").as_number();
  read_delays(j.at("touchdown_vs_schedule"), d.touchdown_vs_schedule);
  read_delays(j.at("liftoff_vs_schedule"), d.liftoff_vs_schedule);
}

void read_per_observer(const Json& j, std::array<double, fe::kNumObserverKinds>& v) {
  for (int k = 0; k < fe::kNumObserverKinds; ++k)
    v[k] = j.at(fe::observer_kind_name(static_cast<fe::ObserverKind>(k))).as_number();
}

RunOutcome outcome_from_name(const std::string& name) {
  for (const RunOutcome o : {RunOutcome::kCompleted, RunOutcome::kIntegrationFailed,
                             RunOutcome::kTorqueRefused, RunOutcome::kInterrupted,
                             RunOutcome::kError})
    if (run_outcome_name(o) == name) return o;
  throw std::runtime_error("unknown run outcome '" + name + "'");
}

bool same_number(double a, double b) {
  return (std::isnan(a) && std::isnan(b)) ||
         std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

}  // namespace

SimulationResult result_from_run_json(const std::string& text) {
  const Json j = Json::parse(text);
  SimulationResult r;
  r.name = j.at("run").as_string();
  read_detection(j.at("detection"), r.detection);
  const auto& legs = j.at("legs").items();
  if (legs.size() != static_cast<size_t>(kNumLegs)) throw std::runtime_error("expected 4 legs");
  for (int leg = 0; leg < kNumLegs; ++leg) read_detection(legs[leg].at("detection"), r.detection_per_leg[leg]);
  const Json& f = j.at("force_rms_N");
  read_per_observer(f.at("swing"), r.force.swing);
  read_per_observer(f.at("swing_settled"), r.force.swing_settled);
  read_per_observer(f.at("stance"), r.force.stance);
  const Json& l = j.at("locomotion");
  r.locomotion.fell = l.at("fell").as_bool();
  r.locomotion.t_end = l.at("t_end_s").as_number();
  r.locomotion.max_height_dev = l.at("max_height_dev_m").as_number();
  r.locomotion.max_roll_deg = l.at("max_roll_deg").as_number();
  r.locomotion.max_pitch_deg = l.at("max_pitch_deg").as_number();
  r.locomotion.mean_vx = l.at("mean_vx_m_s").as_number();
  r.locomotion.touchdown_bounces = static_cast<int>(l.at("touchdown_bounces").as_number());
  r.locomotion.peak_normal_force = l.at("peak_normal_force_N").as_number();
  r.estimator_rejected = static_cast<int>(j.at("estimator_rejected").as_number());
  r.complete = j.at("complete").as_bool();
  const Json& st = j.at("stop");
  r.outcome = outcome_from_name(st.at("outcome").as_string());
  r.stop_time = st.at("time_s").as_number();
  r.failure_time = st.at("failure_time_s").as_number();
  r.stop_reason = st.at("reason").as_string();
  const Json& fa = j.at("faults");
  r.sensor_faulted_samples = static_cast<long>(fa.at("sensor_faulted_samples").as_number());
  r.estimator_resyncs = static_cast<long>(fa.at("estimator_resyncs").as_number());
  const Json& in = j.at("integrator");
  r.integrator.steps = static_cast<long>(in.at("steps").as_number());
  r.integrator.rhs_evals = static_cast<long>(in.at("rhs_evals").as_number());
  r.integrator.jac_evals = static_cast<long>(in.at("jac_evals").as_number());
  r.integrator.error_test_fails = static_cast<long>(in.at("error_test_fails").as_number());
  r.integrator.nonlinear_fails = static_cast<long>(in.at("nonlinear_fails").as_number());
  r.wall_s = j.at("wall_s").as_number();
  // Self-check: every metric recomputed from the restored fields equals the stored one.
  const Json& m = j.at("metrics");
  for (const MetricInfo& info : metric_table())
    if (!same_number(info.value(r), m.at(info.name).as_number()))
      throw std::runtime_error("metric '" + std::string(info.name) + "' does not read back");
  return r;
}

// ---------------------------------------------------------------------------------------------
// Resume keys

namespace {

constexpr std::uint64_t kFnvOffset = 1469598103934665603ull, kFnvPrime = 1099511628211ull;

std::uint64_t fnv1a(std::uint64_t h, const char* p, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    h ^= static_cast<unsigned char>(p[i]);
    h *= kFnvPrime;
  }
  return h;
}

std::string hex64(std::uint64_t h) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

}  // namespace

std::string file_hash(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "";
  std::uint64_t h = kFnvOffset;
  std::vector<char> buf(1 << 16);
  while (in) {
    in.read(buf.data(), static_cast<std::streamsize>(buf.size()));
    h = fnv1a(h, buf.data(), static_cast<std::size_t>(in.gcount()));
  }
  if (in.bad()) return "";
  return hex64(h);
}

const std::string& binary_hash() {
  static const std::string h = file_hash("/proc/self/exe");
  return h;
}

const std::string& build_id() {
  static const std::string id =
      std::string(build_version()) + "+" + build_revision() + "." + binary_hash();
  return id;
}

std::string run_resume_key(const ScenarioFile& sf, fc::ControlMode mode) {
  const std::string& exe = binary_hash();
  const std::string file = file_hash(sf.path);
  if (exe.empty() || file.empty()) return "";
  std::string text = "footfall-run-v1\nfile " + file + "\nbinary " + build_id() + "\nmode " +
                     std::string(mode_key(mode)) + "\n";
  for (const auto& [key, value] : sf.overrides) {
    text += "set ";
    text += key;
    text += "=";
    text += value;
    text += "\n";
  }
  const SimulationConfig& c = sf.config;
  if (!c.urdf.empty()) {
    const std::string u = file_hash(c.urdf);
    if (u.empty()) return "";
    text += "urdf " + u + "\n";
  }
  if (c.estimator_backend != EstimatorBackend::kInProcess) {
    const std::string path =
        !c.fmu_path.empty() ? c.fmu_path
                            : default_fmu_path(c.estimator_backend == EstimatorBackend::kFmi3 ? 3 : 2);
    const std::string fh = file_hash(path);
    if (fh.empty()) return "";
    text += "fmu " + fh + "\n";
  }
  return hex64(fnv1a(kFnvOffset, text.data(), text.size()));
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
                "%-24s %-5s %7s %7s %7s %7s %7s %5s %5s %5s %20s %5s %5s %6s %6s %6s\n",
                "scenario", "mode", "acc[%]", "win[%]", "TDmean", "TDmax", "LOmean", "miss",
                "false", "bnc", "swingRMS c/d/i[N]", "c/d", "falls", "roll", "pitch", "result");
  out << line;
  std::snprintf(line, sizeof line,
                "%-24s %-5s %7s %7s %7s %7s %7s %5s %5s %5s %20s %5s %5s %6s %6s %6s\n", "", "",
                "", "(paper)", "[ms]", "[ms]", "[ms]", "", "", "", "(settled swing)", "", "",
                "[deg]", "[deg]", "");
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
    const std::string rms = fmt("%.1f", sw[C]) + "/" + fmt("%.1f", sw[D]) + "/" + fmt("%.1f", sw[I]);
    const bool has_td = r.detection.touchdown_delay.count > 0;
    const bool has_lo = r.detection.liftoff_delay.count > 0;
    std::snprintf(line, sizeof line,
                  "%-24s %-5s %7s %7s %7s %7s %7s %5d %5d %5d %20s %5s %5d %6s %6s %6s\n",
                  run.scenario.c_str(), std::string(mode_key(run.mode)).c_str(),
                  fmt("%.2f", 100 * r.detection.accuracy).c_str(),
                  r.detection.paper_samples ? fmt("%.2f", 100 * r.detection.paper_accuracy).c_str()
                                            : "-",
                  has_td ? fmt("%.1f", 1e3 * r.detection.touchdown_delay.mean_s).c_str() : "-",
                  has_td ? fmt("%.1f", 1e3 * r.detection.touchdown_delay.max_s).c_str() : "-",
                  has_lo ? fmt("%.1f", 1e3 * r.detection.liftoff_delay.mean_s).c_str() : "-",
                  r.detection.missed_contacts, r.detection.false_detections,
                  r.locomotion.touchdown_bounces, rms.c_str(),
                  fmt("%.2f", sw[C] / sw[D]).c_str(), r.locomotion.fell ? 1 : 0,
                  fmt("%.2f", r.locomotion.max_roll_deg).c_str(),
                  fmt("%.2f", r.locomotion.max_pitch_deg).c_str(),
                  run.state == RunState::kInterrupted ? "INTR"
                  : run.state == RunState::kNotStarted || run.state == RunState::kRunning ? "NOTRUN"
                  : !run.error.empty() ? "ERROR"
                  : run.passed()       ? "pass"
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
      if (!c.passed) out << "FAIL  " << run.run_name << ": " << describe_check(c) << "  [" << run.file << ":" << c.bound.line << "]\n";
    if (!run.passed()) ++failed;
  }
  if (!resumed.empty()) out << "resumed (earlier complete results, not re-run): " << resumed << "\n";
  if (report.stop_signal != 0) {
    out << "INTERRUPTED by signal " << report.stop_signal << ": unfinished: "
        << (unfinished.empty() ? "none" : unfinished) << "; not started: "
        << (not_started.empty() ? "none" : not_started)
        << " (run the same command again to resume)\n";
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

// "running" while the suite runs, then "complete" or "interrupted".
std::string summary_json(const SuiteReport& rep, const std::vector<std::string>& files,
                         std::string_view state) {
  std::vector<std::string> runs, fl;
  int failed = 0;
  int count[5] = {0, 0, 0, 0, 0};
  int resumed = 0;
  for (const RunReport& r : rep.runs) {
    // A run's worker fills its result, error and checks before it leaves kRunning (under the
    // lock the caller holds): read them only for runs past that point.
    const bool ended = r.state != RunState::kNotStarted && r.state != RunState::kRunning;
    std::vector<std::string> failed_checks;
    if (ended)
      for (const Check& c : r.checks)
        if (!c.passed) failed_checks.push_back(json_string(describe_check(c)));
    const bool finished = r.state == RunState::kDone || r.state == RunState::kFailed;
    if (finished && !r.passed()) ++failed;
    ++count[static_cast<int>(r.state)];
    resumed += r.resumed;
    Obj o;
    o.str("run", r.run_name)
        .str("scenario", r.scenario)
        .str("mode", mode_key(r.mode))
        .str("file", r.file)
        .str("status", run_state_name(r.state))
        .boolean("complete", r.state == RunState::kDone)
        .boolean("resumed", r.resumed)
        .boolean("passed", r.passed())
        .str("error", ended ? r.error : std::string())
        .str("key", r.key)
        .raw("failed_checks", json_array(failed_checks));
    if (ended) {
      o.str("output_error", r.output_error)
          .num("stop_time_s", r.result.stop_time)
          .raw("metrics", r.result.outcome == RunOutcome::kError ? "null" : metrics_json(r.result))
          .num("wall_s", r.result.wall_s);
    }
    runs.push_back(o.str());
  }
  for (const auto& f : files) fl.push_back(json_string(f));
  Obj top;
  top.raw("files", json_array(fl))
      .str("state", state)
      .boolean("complete", state == "complete")
      .integer("signal", rep.stop_signal)
      .integer("runs_total", static_cast<long long>(rep.runs.size()))
      .integer("runs_failed", failed)
      .raw("counts", Obj()
                         .integer("done", count[static_cast<int>(RunState::kDone)])
                         .integer("failed", count[static_cast<int>(RunState::kFailed)])
                         .integer("interrupted", count[static_cast<int>(RunState::kInterrupted)])
                         .integer("running", count[static_cast<int>(RunState::kRunning)])
                         .integer("not_started", count[static_cast<int>(RunState::kNotStarted)])
                         .integer("resumed", resumed)
                         .str())
      .raw("determinism", Obj()
                              .boolean("checked", rep.determinism_checked)
                              .str("run", rep.determinism_run)
                              .boolean("identical", rep.determinism_ok)
                              .str("detail", rep.determinism_detail)
                              .str())
      .integer("exit_code", rep.exit_code)
      .num("wall_s", rep.wall_s)
      .str("binary_hash", binary_hash())
      .raw("build", build_json())
      .raw("runs", json_array(runs));
  return top.str() + "\n";
}

void write_text(const std::string& path, const std::string& text) {
  AtomicFile f(path);
  f.stream() << text;
  f.commit();
}

std::string slurp(const std::string& path, bool* ok = nullptr) {
  std::ifstream in(path, std::ios::binary);
  if (ok) *ok = static_cast<bool>(in);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The last line of a text file ("" if none / unreadable).
std::string last_line(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) return "";
  const std::streamoff size = in.tellg();
  const std::streamoff from = std::max<std::streamoff>(0, size - 4096);
  in.seekg(from);
  std::string tail(static_cast<size_t>(size - from), '\0');
  in.read(tail.data(), static_cast<std::streamsize>(tail.size()));
  while (!tail.empty() && tail.back() == '\n') tail.pop_back();
  const size_t nl = tail.rfind('\n');
  return nl == std::string::npos ? tail : tail.substr(nl + 1);
}

// An earlier complete result of this run with the same key, read back; false if there is
// none (why: a short reason for the log).
bool try_resume(RunReport& r, const std::string& stem, bool need_trace, std::string& why) {
  if (r.key.empty()) {
    why = "no resume key";
    return false;
  }
  bool ok = false;
  const std::string text = slurp(stem + ".json", &ok);
  if (!ok) {
    why = "no earlier result";
    return false;
  }
  try {
    const Json j = Json::parse(text);
    const Json* status = j.find("status");
    if (!status || status->as_string() != "done" || !j.at("complete").as_bool()) {
      why = "earlier result incomplete";
      return false;
    }
    if (j.at("resume").at("key").as_string() != r.key) {
      why = "earlier result from another scenario file or binary";
      return false;
    }
    if (need_trace) {
      const std::string tail = last_line(stem + ".csv");
      if (tail.rfind("# footfall-trace: complete=1 ", 0) != 0 ||
          tail.find(" key=" + r.key) == std::string::npos) {
        why = "earlier trace missing, incomplete or from another run";
        return false;
      }
    }
    r.result = result_from_run_json(text);
    r.result.name = r.run_name;
  } catch (const std::exception& e) {
    why = std::string("earlier result unreadable: ") + e.what();
    return false;
  }
  return true;
}

void remove_file(const std::string& path) {
  std::error_code ec;
  fsys::remove(path, ec);
}

// Temporaries an AtomicFile left for one of `targets` (file names) in `dir` (a killed run).
void remove_stale_temps(const std::string& dir, const std::vector<std::string>& targets) {
  std::error_code ec;
  for (const auto& entry : fsys::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    const size_t at = name.find(kAtomicTempMarker);
    if (at == std::string::npos) continue;
    const std::string target = name.substr(0, at);
    if (std::find(targets.begin(), targets.end(), target) != targets.end())
      remove_file(entry.path().string());
  }
}

}  // namespace

namespace {
// --fmu-inputs: every run must be one the FMU can compute, and the folder must be usable.
void check_fmu_signals(const std::vector<ScenarioFile>& scenarios, const SuiteOptions& opt,
                       std::vector<std::string>& errors) {
  for (const ScenarioFile& sf : scenarios) {
    const std::string why = fmu_signals_unsupported(sf.config);
    if (!why.empty())
      errors.push_back("--fmu-inputs: " + sf.path + ": scenario '" + sf.name + "': " + why);
  }
  std::error_code ec;
  fsys::create_directories(opt.fmu_inputs_dir, ec);
  if (ec || !fsys::is_directory(opt.fmu_inputs_dir, ec))
    errors.push_back("--fmu-inputs: cannot create the directory '" + opt.fmu_inputs_dir +
                     "': " + (ec ? ec.message() : std::string("not a directory")));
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
  auto stop_requested = [&] {
    return opt.stop != nullptr ? opt.stop->load(std::memory_order_relaxed) : 0;
  };

  // 1. Validate everything before anything runs.
  if (files.empty()) {
    rep.file_errors.emplace_back("no scenario files given");
    err << "footfall: error: no scenario files\n";
    return finish(kExitBadInput);
  }
  std::vector<ScenarioFile> scenarios = load_scenario_files(files, rep.file_errors, opt.overrides);
  for (const std::string& name : opt.only)
    if (std::none_of(scenarios.begin(), scenarios.end(),
                     [&](const ScenarioFile& s) { return s.name == name; }))
      rep.file_errors.push_back("--only: no scenario named '" + name + "'");
  if (!opt.fmu_inputs_dir.empty()) check_fmu_signals(scenarios, opt, rep.file_errors);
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
      r.key = run_resume_key(sf, mode);
      jobs.push_back({&sf, mode, static_cast<int>(rep.runs.size()), false});
      rep.runs.push_back(std::move(r));
    }
  }
  int pick = -1;
  if (opt.determinism_check && !jobs.empty()) {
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

  // Every output path of the run is a new file or a regular file (output.hpp); a FIFO, device,
  // link or directory under an output's name is refused before anything runs or is removed.
  if (!opt.out_dir.empty()) {
    std::vector<std::string> names = {"summary.json"};
    for (const RunReport& r : rep.runs)
      for (const char* ext : {".json", ".csv"}) names.push_back(output_stem(r) + ext);
    for (const std::string& n : names) {
      const std::string path = (fsys::path(opt.out_dir) / n).string();
      const std::string why = output_path_problem(path);
      if (why.empty()) continue;
      std::string e = "--out: refusing to write '";
      e += path;
      e += "': it is ";
      e += why;
      e += " (footfall writes only new files or replaces regular files)";
      rep.file_errors.push_back(std::move(e));
    }
    if (!rep.file_errors.empty()) {
      for (const auto& e : rep.file_errors) err << "footfall: error: " << e << "\n";
      return finish(kExitBadInput);
    }
  }

  // 3. The output directory: created, cleaned of stale temporaries; --fresh removes every
  // earlier output; otherwise complete results with the same key are resumed and every
  // other run's earlier outputs are removed before it runs.
  std::mutex mu;
  std::string summary_path;
  if (!opt.out_dir.empty()) {
    std::error_code ec;
    fsys::create_directories(opt.out_dir, ec);
    if (ec || !fsys::is_directory(opt.out_dir, ec)) {
      err << "footfall: error: cannot create output directory '" << opt.out_dir
          << "': " << (ec ? ec.message() : std::string("not a directory")) << "\n";
      return finish(kExitBadInput);
    }
    summary_path = (fsys::path(opt.out_dir) / "summary.json").string();
    std::vector<std::string> targets = {"summary.json"};
    std::vector<std::string> old_stems;
    {
      bool ok = false;
      const std::string old = slurp(summary_path, &ok);
      if (ok) {
        try {
          for (const Json& r : Json::parse(old).at("runs").items())
            old_stems.push_back(r.at("scenario").as_string() + "." + r.at("mode").as_string());
        } catch (const std::exception&) {
          // Not a summary we can read: leave the files it may list alone.
        }
      }
    }
    for (const RunReport& r : rep.runs) old_stems.push_back(output_stem(r));
    for (const std::string& stem : old_stems) {
      targets.push_back(stem + ".json");
      targets.push_back(stem + ".csv");
    }
    remove_stale_temps(opt.out_dir, targets);
    if (opt.fresh) {
      for (const std::string& t : targets) remove_file((fsys::path(opt.out_dir) / t).string());
    }
    for (int i = 0; i < static_cast<int>(rep.runs.size()); ++i) {
      RunReport& r = rep.runs[i];
      const std::string stem = (fsys::path(opt.out_dir) / output_stem(r)).string();
      std::string why;
      if (!opt.fresh && opt.fmu_inputs_dir.empty() && i != pick &&
          try_resume(r, stem, opt.write_traces, why)) {
        r.state = RunState::kDone;
        r.resumed = true;
        for (const Job& j : jobs)
          if (j.slot == i) r.checks = check_expectations(j.file->expectations_for(r.mode), r.result);
      } else {
        remove_file(stem + ".json");  // stale results of this run never outlive it
        remove_file(stem + ".csv");
      }
    }
  }
  auto write_index = [&](std::string_view state) {  // caller holds `mu` (or is alone)
    if (summary_path.empty()) return;
    try {
      write_text(summary_path, summary_json(rep, files, state));
    } catch (const std::exception& e) {
      if (rep.output_error.empty()) rep.output_error = e.what();
    }
  };
  write_index("running");

  // 4. Run on a pool; longest jobs first for a balanced finish; resumed runs are not run.
  std::vector<size_t> order;
  for (size_t i = 0; i < jobs.size(); ++i)
    if (jobs[i].slot < 0 || !rep.runs[jobs[i].slot].resumed) order.push_back(i);
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return jobs[a].file->config.duration > jobs[b].file->config.duration;
  });
  SimulationResult rerun;
  std::string rerun_error;
  RunState rerun_state = RunState::kNotStarted;
  std::atomic<size_t> next{0};
  size_t done = 0;
  const bool tty = ::isatty(STDERR_FILENO) && opt.err == nullptr;
  int threads = opt.jobs > 0 ? opt.jobs : static_cast<int>(std::thread::hardware_concurrency());
  threads = std::clamp<int>(threads, 1, static_cast<int>(std::max<size_t>(1, order.size())));
  if (opt.progress) {
    err << "footfall: " << order.size() << " runs on " << threads << " thread(s)";
    if (order.size() < jobs.size()) err << " (" << jobs.size() - order.size() << " resumed)";
    err << (tty ? "" : "\n");
    err.flush();
  }

  // Samples: of all runs to do, of the finished ones, and live per worker (progress only).
  long long samples_total = 0;
  for (const size_t i : order)
    samples_total += run_sample_count(jobs[i].file->config.duration, jobs[i].file->config.dt);
  std::atomic<long long> samples_finished{0};
  std::vector<std::atomic<long long>> samples_live(static_cast<size_t>(threads));
  const auto samples_text = [&] {
    long long s_done = samples_finished.load();
    for (auto& a : samples_live) s_done += a.load(std::memory_order_relaxed);
    const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    char buf[128];
    std::snprintf(buf, sizeof buf, "  %lld/%lld samples", s_done, samples_total);
    std::string t = buf;
    if (s_done > 0 && el > 0) {
      std::snprintf(buf, sizeof buf, ", ~%.0f s left",
                    el * static_cast<double>(samples_total - s_done) / static_cast<double>(s_done));
      t += buf;
    }
    return t;
  };
  auto worker = [&](int slot) {
    for (;;) {
      if (stop_requested() != 0) return;  // start nothing new
      const size_t i = next.fetch_add(1);
      if (i >= order.size()) return;
      const Job& job = jobs[order[i]];
      SimulationConfig cfg = job.file->config_for(job.mode);
      const bool want_trace = job.keep_trace || job.slot < 0 || opt.write_traces;
      cfg.record_trace = want_trace;
      cfg.record_estimator_inputs = !opt.fmu_inputs_dir.empty() && job.slot >= 0;
      if (job.slot >= 0) {
        std::lock_guard<std::mutex> lock(mu);
        rep.runs[job.slot].state = RunState::kRunning;
      }
      SimulationResult res;
      std::string error;
      bool threw = false;
      try {
        res = run_simulation(cfg, opt.stop, &samples_live[static_cast<size_t>(slot)]);
      } catch (const std::exception& e) {
        error = e.what();
        threw = true;
        res = SimulationResult{};
        res.outcome = RunOutcome::kError;
        res.stop_reason = error;
      }
      const RunState state = threw ? RunState::kFailed
                             : res.complete ? RunState::kDone
                             : res.outcome == RunOutcome::kInterrupted ? RunState::kInterrupted
                                                                       : RunState::kFailed;
      if (!threw && !res.complete) error = res.stop_reason;
      std::string out_error;
      std::vector<std::string> written;
      if (job.slot >= 0) {
        // Built here, published under the lock when complete (the index writer of another
        // thread reads the runs).
        RunReport r;
        {
          std::lock_guard<std::mutex> lock(mu);
          r = rep.runs[job.slot];  // its result is still empty: a cheap copy
        }
        r.result = std::move(res);
        r.error = error;
        r.state = state;
        if (state == RunState::kDone)
          r.checks = check_expectations(job.file->expectations_for(job.mode), r.result);
        if (cfg.record_estimator_inputs && !threw) {
          try {
            for (auto& w : write_fmu_signals(cfg, r.result, opt.fmu_inputs_dir, output_stem(r)))
              written.push_back(std::move(w));
          } catch (const std::exception& e) {
            out_error = e.what();
          }
          r.result.estimator_inputs = {};
          r.result.true_contact = {};
        }
        if (!opt.out_dir.empty()) {
          // Each file is whole or absent (AtomicFile). The trace first, so that the JSON
          // (which resuming trusts) can say whether its trace could be written.
          const std::string stem = (fsys::path(opt.out_dir) / output_stem(r)).string();
          if (opt.write_traces && !threw) {
            try {
              write_trace_csv(r.result, stem + ".csv", r.key);
              written.push_back(stem + ".csv");
            } catch (const std::exception& e) {
              out_error = e.what();
            }
          }
          r.output_error = out_error;
          try {
            write_text(stem + ".json", run_json(r));
            written.push_back(stem + ".json");
          } catch (const std::exception& e) {
            if (out_error.empty()) out_error = e.what();
          }
          r.output_error = out_error;
        }
        if (!job.keep_trace) {
          r.result.trace.clear();
          r.result.trace.shrink_to_fit();
        }
        std::lock_guard<std::mutex> lock(mu);
        rep.runs[job.slot] = std::move(r);
      } else {
        rerun = std::move(res);
        rerun_error = error;
        rerun_state = state;
      }
      samples_finished += samples_live[static_cast<size_t>(slot)].exchange(0) + 1;
      std::lock_guard<std::mutex> lock(mu);
      for (auto& w : written) rep.written.push_back(std::move(w));
      if (!out_error.empty() && rep.output_error.empty()) rep.output_error = out_error;
      ++done;
      write_index("running");
      if (opt.progress) {
        const std::string name =
            job.slot >= 0 ? rep.runs[job.slot].run_name : "determinism rerun";
        const bool ok = job.slot >= 0 ? rep.runs[job.slot].passed() : error.empty();
        const double el =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
        constexpr int kBar = 24;
        const int filled = static_cast<int>(kBar * done / std::max<size_t>(1, order.size()));
        char buf[256];
        std::snprintf(buf, sizeof buf, "%s[%s%s] %zu/%zu %5.1f s  %-28s %s", tty ? "\r" : "",
                      std::string(filled, '#').c_str(), std::string(kBar - filled, '.').c_str(),
                      done, order.size(), el, name.c_str(),
                      state == RunState::kInterrupted ? "interrupted" : ok ? "ok" : "FAIL");
        err << buf << samples_text() << (tty ? "\033[K" : "\n");
        err.flush();
      }
    }
  };
  std::vector<std::thread> pool;
  pool.reserve(threads);
  for (int t = 0; t < threads; ++t) pool.emplace_back(worker, t);
  // Between run ends, the bar's sample count is redrawn (terminal: every 0.25 s after 1 s;
  // otherwise every 5 s). It only reads counters: no result depends on it.
  std::mutex tick_mu;
  std::condition_variable tick_cv;
  bool tick_stop = false;
  std::thread ticker;
  if (opt.progress)
    ticker = std::thread([&] {
      auto next = wall0 + std::chrono::seconds(1);
      std::unique_lock<std::mutex> tl(tick_mu);
      while (!tick_cv.wait_until(tl, next, [&] { return tick_stop; })) {
        next += tty ? std::chrono::milliseconds(250) : std::chrono::milliseconds(5000);
        std::lock_guard<std::mutex> lock(mu);
        constexpr int kBar = 24;
        const int filled = static_cast<int>(kBar * done / std::max<size_t>(1, order.size()));
        const double el =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
        char buf[160];
        std::snprintf(buf, sizeof buf, "%s[%s%s] %zu/%zu %5.1f s ", tty ? "\r" : "",
                      std::string(filled, '#').c_str(), std::string(kBar - filled, '.').c_str(),
                      done, order.size(), el);
        err << buf << samples_text() << (tty ? "\033[K" : "\n");
        err.flush();
      }
    });
  for (auto& t : pool) t.join();
  if (ticker.joinable()) {
    {
      std::lock_guard<std::mutex> tl(tick_mu);
      tick_stop = true;
    }
    tick_cv.notify_all();
    ticker.join();
  }
  if (opt.progress && tty) err << "\n";
  // Interrupted only if the signal cost something (a run stopped or never started); one that
  // arrives after the last run finished changes nothing.
  if (const int sig = stop_requested(); sig != 0) {
    const bool lost = std::any_of(rep.runs.begin(), rep.runs.end(), [](const RunReport& r) {
      return r.state != RunState::kDone && r.state != RunState::kFailed;
    });
    const bool rerun_lost = rep.determinism_checked && rerun_state != RunState::kDone &&
                            rerun_state != RunState::kFailed;
    if (lost || rerun_lost) rep.stop_signal = sig;
  }

  // 5. Determinism (not when interrupted: a run is missing).
  if (rep.determinism_checked) {
    RunReport& first = rep.runs[pick];
    std::string where;
    if (rep.stop_signal != 0) {
      rep.determinism_ok = false;
      rep.determinism_detail = "not checked: the suite was interrupted";
    } else if (!first.error.empty() || !rerun_error.empty()) {
      rep.determinism_ok = false;
      rep.determinism_detail = "a run failed: " + (first.error.empty() ? rerun_error : first.error);
    } else if (traces_identical(first.result, rerun, &where)) {
      rep.determinism_detail = "bit-identical (" + std::to_string(rerun.trace.size()) + " samples)";
    } else {
      rep.determinism_ok = false;
      rep.determinism_detail = where;
    }
    first.result.trace.clear();
    first.result.trace.shrink_to_fit();
  }

  bool all_passed = rep.determinism_ok && rep.output_error.empty();
  for (const RunReport& r : rep.runs) all_passed = all_passed && r.passed();
  finish(rep.stop_signal != 0 ? exit_code_for_signal(rep.stop_signal)
         : all_passed         ? kExitPass
                              : kExitFail);

  // 6. The index in its final state (whole or not at all) and the table.
  if (!summary_path.empty()) {
    const std::string before = rep.output_error;
    write_index(rep.stop_signal != 0 ? "interrupted" : "complete");
    if (rep.output_error == before) {
      rep.written.push_back(summary_path);
    } else if (rep.stop_signal == 0) {
      rep.exit_code = kExitFail;
    }
  }
  if (!opt.junit_path.empty()) {
    try {
      write_text(opt.junit_path, junit_xml(rep, "footfall suite"));
      rep.written.push_back(opt.junit_path);
    } catch (const std::exception& e) {
      if (rep.output_error.empty()) rep.output_error = e.what();
      if (rep.stop_signal == 0) rep.exit_code = kExitFail;
    }
  }
  if (!rep.output_error.empty())
    err << "footfall: error: " << rep.output_error << "\n";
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
    rep.file_errors.emplace_back(e.what());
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
