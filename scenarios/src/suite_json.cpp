// The suite's JSON: a run's JSON (run_json, what a resumed run is read back from with
// result_from_run_json), the build's identity (build_json) and the suite index
// (suite_detail::summary_json).
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "footfall/scenarios/build_info.hpp"
#include "footfall/scenarios/json.hpp"
#include "footfall/scenarios/suite.hpp"
#include "suite_internal.hpp"

namespace footfall::scenarios {

namespace fe = footfall::estimator;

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

// Samples by the BDF order of their last CVODE step, orders 1..5 (model::IntegratorStats).
std::string bdf_order_json(const footfall::model::IntegratorStats& st) {
  std::vector<std::string> items;
  for (long n : st.bdf_order) items.push_back(std::to_string(n));
  return json_array(items);
}

// The limiting state components, most samples first: [{"component": ..., "samples": n}, ...].
std::string step_limits_json(const std::vector<std::pair<std::string, long>>& limits) {
  std::vector<std::string> items;
  items.reserve(limits.size());
  for (const auto& [name, n] : limits)
    items.push_back(Obj().str("component", name).integer("samples", n).str());
  return json_array(items);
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
             .raw("parameters", r.parameters_json.empty() ? "null" : r.parameters_json)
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
                                    .str("fall_reason", l.fall_reason)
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
             .raw("plant",
                  Obj().str("backend", plant_backend_name(r.plant)).str("fmu", r.plant_fmu).str())
             .raw("controller", Obj()
                                    .str("backend", controller_backend_name(r.controller))
                                    .str("fmu", r.controller_fmu)
                                    .integer("rejected", r.controller_rejected)
                                    .str())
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
             .raw("resume", Obj().str("key", run.key).str("binary_hash", binary_hash()).str())
             .raw("build", build_json())
             .str("trace_error", run.output_error)
             .raw("integrator", Obj()
                                    .integer("steps", r.integrator.steps)
                                    .integer("rhs_evals", r.integrator.rhs_evals)
                                    .integer("jac_evals", r.integrator.jac_evals)
                                    .integer("error_test_fails", r.integrator.error_test_fails)
                                    .integer("nonlinear_fails", r.integrator.nonlinear_fails)
                                    .raw("bdf_order_samples", bdf_order_json(r.integrator))
                                    .raw("limiting", step_limits_json(r.step_limits))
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
  for (const RunOutcome o :
       {RunOutcome::kCompleted, RunOutcome::kIntegrationFailed, RunOutcome::kTorqueRefused,
        RunOutcome::kInterrupted, RunOutcome::kError})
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
  for (int leg = 0; leg < kNumLegs; ++leg)
    read_detection(legs[leg].at("detection"), r.detection_per_leg[leg]);
  const Json& f = j.at("force_rms_N");
  read_per_observer(f.at("swing"), r.force.swing);
  read_per_observer(f.at("swing_settled"), r.force.swing_settled);
  read_per_observer(f.at("stance"), r.force.stance);
  const Json& l = j.at("locomotion");
  r.locomotion.fell = l.at("fell").as_bool();
  r.locomotion.fall_reason = l.at("fall_reason").as_string();
  r.locomotion.t_end = l.at("t_end_s").as_number();
  r.locomotion.max_height_dev = l.at("max_height_dev_m").as_number();
  r.locomotion.max_roll_deg = l.at("max_roll_deg").as_number();
  r.locomotion.max_pitch_deg = l.at("max_pitch_deg").as_number();
  r.locomotion.mean_vx = l.at("mean_vx_m_s").as_number();
  r.locomotion.touchdown_bounces = static_cast<int>(l.at("touchdown_bounces").as_number());
  r.locomotion.peak_normal_force = l.at("peak_normal_force_N").as_number();
  r.estimator_rejected = static_cast<int>(j.at("estimator_rejected").as_number());
  if (const Json* p = j.find("plant")) {  // absent in results of older builds
    const std::string& b = p->at("backend").as_string();
    r.plant = b == "fmi3"   ? PlantBackend::kFmi3
              : b == "fmi2" ? PlantBackend::kFmi2
                            : PlantBackend::kInProcess;
    r.plant_fmu = p->at("fmu").as_string();
  }
  if (const Json* c = j.find("controller")) {  // absent in results of older builds
    r.controller = c->at("backend").as_string() == "external_fmu" ? ControllerBackend::kExternalFmu
                                                                  : ControllerBackend::kInProcess;
    r.controller_fmu = c->at("fmu").as_string();
    r.controller_rejected = static_cast<long>(c->at("rejected").as_number());
  }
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
  const std::vector<Json>& orders = in.at("bdf_order_samples").items();
  if (orders.size() != r.integrator.bdf_order.size())
    throw std::runtime_error("integrator.bdf_order_samples: expected " +
                             std::to_string(r.integrator.bdf_order.size()) + " counts");
  for (std::size_t k = 0; k < orders.size(); ++k)
    r.integrator.bdf_order[k] = static_cast<long>(orders[k].as_number());
  for (const Json& l : in.at("limiting").items())
    r.step_limits.emplace_back(l.at("component").as_string(),
                               static_cast<long>(l.at("samples").as_number()));
  r.wall_s = j.at("wall_s").as_number();
  // Self-check: every metric recomputed from the restored fields equals the stored one.
  const Json& m = j.at("metrics");
  for (const MetricInfo& info : metric_table())
    if (!same_number(info.value(r), m.at(info.name).as_number()))
      throw std::runtime_error("metric '" + std::string(info.name) + "' does not read back");
  return r;
}

namespace suite_detail {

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

}  // namespace suite_detail

}  // namespace footfall::scenarios
