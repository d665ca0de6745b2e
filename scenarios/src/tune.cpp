// The contact-model tuner (tune.hpp): its search space (tune_space.hpp), recorded runs
// replayed through the contact fusion, the NLopt search and the tuned-parameters file. The
// tune command (sets, report, closed-loop check): tune_command.cpp.
#include "footfall/scenarios/tune.hpp"

#include "footfall/scenarios/suite.hpp"

#include <nlopt.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "footfall/estimator/parameters.hpp"
#include "footfall/fmu/sensor_estimator.hpp"
#include "footfall/model/robot_description.hpp"
#include "footfall/scenarios/output.hpp"
#include "footfall/scenarios/progress.hpp"
#include "footfall/scenarios/scenario_file.hpp"
#include "text_format.hpp"
#include "tune_space.hpp"

namespace footfall::scenarios {

namespace tune_detail {

std::vector<ParamSlot> slots(const TuneOptions& o) {
  std::vector<ParamSlot> v;
  auto add = [&](const char* name, bool log, double lo, double hi) {
    const fe::ParamDef* row = fe::find_estimator_parameter(name);
    if (row == nullptr || row->group != fe::ParamGroup::kContact || !fe::allowed(*row, lo) ||
        !fe::allowed(*row, hi))
      throw std::logic_error(std::string("tune: search bounds of ") + name +
                             " are not inside a contact-model parameter's valid range");
    v.push_back({{name, log, lo, hi}, row});
  };
  // Phase model (dimensionless subphase). Means of the 0-edges below 0.5, of the 1-edges
  // above it, so mu_c0 < mu_c1 and mu_cbar0 < mu_cbar1 always hold.
  if (o.tune_means) add("phase.mu_c0", false, -0.3, 0.45);
  add("phase.var_c0", true, 1e-4, 1.0);
  if (o.tune_means) add("phase.mu_c1", false, 0.55, 1.3);
  add("phase.var_c1", true, 1e-4, 1.0);
  if (o.tune_means) add("phase.mu_cbar0", false, -0.3, 0.45);
  add("phase.var_cbar0", true, 1e-4, 1.0);
  if (o.tune_means) add("phase.mu_cbar1", false, 0.55, 1.3);
  add("phase.var_cbar1", true, 1e-4, 1.0);
  // Height model [m], [m^2].
  if (o.tune_means) add("height.mean", false, -0.1, 0.1);
  add("height.variance", true, 1e-6, 1.0);
  // Force model [N], [N^2].
  if (o.tune_means) add("force.mean", false, 0.0, 150.0);
  add("force.variance", true, 1.0, 1e4);
  // Fusion variances (only their ratios matter; bounds keep the redundant scale finite).
  add("fusion.var_w", true, 1e-2, 1e2);
  add("fusion.var_v1", true, 1e-2, 1e2);
  add("fusion.var_v2", true, 1e-2, 1e2);
  return v;
}

void check_options(const TuneOptions& o) {
  if (!(o.w_c >= 0 && o.w_n >= 0 && o.w_c + o.w_n > 0))
    throw std::invalid_argument("tune: weights W_c, W_n must be >= 0, not both 0");
  if (o.max_evals < 1) throw std::invalid_argument("tune: max_evals must be >= 1");
  if (!(o.initial_step > 0 && o.initial_step <= 1))
    throw std::invalid_argument("tune: initial_step must be in (0, 1]");
}

}  // namespace tune_detail

namespace {

using tune_detail::check_options;
using tune_detail::ParamSlot;
using tune_detail::slots;

namespace fe = footfall::estimator;
namespace fm = footfall::model;

// ---------------------------------------------------------------------------------------------
// The optimized parameters: where each lives in TunedParams, its transform and bounds.

constexpr double kOnLo = 0.2, kOnHi = 0.8, kBandHi = 0.3;

double to_unit(const TuneParameterInfo& i, double v) {
  v = std::clamp(v, i.lo, i.hi);
  const double u = i.log_scale ? (std::log(v) - std::log(i.lo)) / (std::log(i.hi) - std::log(i.lo))
                               : (v - i.lo) / (i.hi - i.lo);
  return std::clamp(u, 0.0, 1.0);
}

double from_unit(const TuneParameterInfo& i, double u) {
  u = std::clamp(u, 0.0, 1.0);
  return i.log_scale ? std::exp(std::log(i.lo) + u * (std::log(i.hi) - std::log(i.lo)))
                     : i.lo + u * (i.hi - i.lo);
}

std::vector<double> encode(const std::vector<ParamSlot>& s, const TuneOptions& o, TunedParams p) {
  std::vector<double> x;
  x.reserve(s.size());
  for (const ParamSlot& slot : s) x.push_back(to_unit(slot.info, slot.get(p)));
  if (o.tune_hysteresis) {
    x.push_back(std::clamp((p.hysteresis.on_level - kOnLo) / (kOnHi - kOnLo), 0.0, 1.0));
    x.push_back(std::clamp((p.hysteresis.on_level - p.hysteresis.off_level) / kBandHi, 0.0, 1.0));
  }
  return x;
}

// Components equal to the start's encoding x0 keep the base's value exactly (the log/exp
// round trip is not exact), so the optimizer's first evaluation is the start itself.
TunedParams decode(const std::vector<ParamSlot>& s, const TuneOptions& o, const TunedParams& base,
                   const double* x, const std::vector<double>& x0) {
  TunedParams p = base;
  for (size_t i = 0; i < s.size(); ++i)
    if (x[i] != x0[i]) s[i].set(p, from_unit(s[i].info, x[i]));
  if (o.tune_hysteresis) {
    const size_t n = s.size();
    if (x[n] != x0[n] || x[n + 1] != x0[n + 1]) {
      p.hysteresis.on_level = kOnLo + std::clamp(x[n], 0.0, 1.0) * (kOnHi - kOnLo);
      p.hysteresis.off_level =
          std::max(0.0, p.hysteresis.on_level - std::clamp(x[n + 1], 0.0, 1.0) * kBandHi);
    }
  }
  return p;
}

// The start with every optimized value clamped into its bounds.
TunedParams clamp_start(const std::vector<ParamSlot>& s, const TuneOptions& o, TunedParams p) {
  for (const ParamSlot& slot : s) {
    slot.set(p, std::clamp(slot.get(p), slot.info.lo, slot.info.hi));
  }
  if (o.tune_hysteresis) {
    p.hysteresis.on_level = std::clamp(p.hysteresis.on_level, kOnLo, kOnHi);
    p.hysteresis.off_level = std::clamp(p.hysteresis.off_level,
                                        std::max(0.0, p.hysteresis.on_level - kBandHi),
                                        p.hysteresis.on_level);
  }
  return p;
}


ContactEvaluation evaluate_impl(const std::vector<TuneRun>& runs, const TunedParams& params,
                                const TuneOptions& o, bool metrics) {
  const fe::ContactFusion fusion(params.contact);  // validates
  fe::validate(params.hysteresis);
  double se_c = 0, se_n = 0;
  long count = 0;
  std::vector<DetectionMetrics> parts;
  std::array<std::vector<bool>, kNumLegs> s_seq, h_seq;
  for (const TuneRun& run : runs) {
    std::array<fe::Hysteresis, kNumLegs> hyst{
        fe::Hysteresis(params.hysteresis, run.start_in_stance),
        fe::Hysteresis(params.hysteresis, run.start_in_stance),
        fe::Hysteresis(params.hysteresis, run.start_in_stance),
        fe::Hysteresis(params.hysteresis, run.start_in_stance)};
    if (metrics)
      for (int l = 0; l < kNumLegs; ++l) s_seq[l].clear(), h_seq[l].clear();
    const size_t n = run.samples();
    for (size_t k = 0; k < n; ++k) {
      const bool scored = static_cast<long>(k) >= run.settle_samples;
      for (int l = 0; l < kNumLegs; ++l) {
        const fe::LegContactProbabilities pc =
            fusion.evaluate(run.s_phi[k][l], run.phi[k][l], run.p_z[k][l], run.f_z[k][l]);
        const bool s_hat = hyst[l].update(pc.fused);
        if (!scored) continue;
        const double s = run.s_true[k][l] ? 1.0 : 0.0;
        const double ec = s - (s_hat ? 1.0 : 0.0);
        const double en = s - pc.fused;
        se_c += ec * ec;
        se_n += en * en;
        ++count;
        if (metrics) s_seq[l].push_back(run.s_true[k][l]), h_seq[l].push_back(s_hat);
      }
    }
    if (metrics) {
      DetectionOptions opt = run.detection;
      opt.dt = run.dt;
      for (int l = 0; l < kNumLegs; ++l) parts.push_back(detection_metrics(s_seq[l], h_seq[l], opt));
    }
  }
  ContactEvaluation e;
  if (count > 0) {
    e.classifier_error = se_c / static_cast<double>(count);
    e.probability_error = se_n / static_cast<double>(count);
  }
  e.cost = o.w_c * e.classifier_error + o.w_n * e.probability_error;
  if (metrics) e.detection = combine(parts);
  return e;
}


}  // namespace

// ---------------------------------------------------------------------------------------------

TuneRun make_tune_run(const SimulationConfig& cfg, const SimulationResult& rec) {
  if (rec.estimator_inputs.empty() || rec.estimator_inputs.size() != rec.true_contact.size())
    throw std::invalid_argument("tune: run '" + cfg.name +
                                "' has no recorded estimator inputs (record_estimator_inputs)");
  // The estimator exactly as run_simulation builds it.
  const std::string urdf = cfg.urdf.empty() ? fm::embedded_cheetah3_urdf() : cfg.urdf;
  fmu::InProcessEstimator est = loop_estimator(cfg, fm::load_quadruped(urdf, cfg.legs));

  TuneRun run;
  run.name = cfg.name;
  run.dt = cfg.dt;
  run.settle_samples = static_cast<int>(std::ceil(cfg.settle / cfg.dt - 1e-9));
  run.start_in_stance = true;
  run.detection = cfg.detection;
  run.detection.dt = cfg.dt;
  const size_t n = rec.estimator_inputs.size();
  run.s_phi.resize(n);
  run.phi.resize(n);
  run.p_z.resize(n);
  run.f_z.resize(n);
  run.s_true = rec.true_contact;
  for (size_t k = 0; k < n; ++k) {
    const fmu::SensorSample& in = rec.estimator_inputs[k];
    const fe::EstimatorOutput& out = est.update(static_cast<double>(k) * cfg.dt, in);
    if (out.status != fe::UpdateStatus::kOk)
      throw std::runtime_error("tune: run '" + cfg.name + "': the estimator refused sample " +
                               std::to_string(k) + " (" +
                               std::string(fe::update_status_name(out.status)) +
                               "); such runs cannot be replayed from cached model inputs");
    for (int l = 0; l < kNumLegs; ++l) {
      run.s_phi[k][l] = in.s_phi[l];
      run.phi[k][l] = in.phi[l];
      run.p_z[k][l] = est.dynamics().p_WF[l].z();
      run.f_z[k][l] = out.legs[l].f_hat_W.z();
    }
  }
  return run;
}

TuneRun record_tune_run(SimulationConfig cfg) {
  cfg.controller.mode = control::ControlMode::kTimed;
  cfg.record_trace = false;
  cfg.record_estimator_inputs = true;
  const SimulationResult rec = run_simulation(cfg);
  require_complete(rec);
  return make_tune_run(cfg, rec);
}

std::string_view tune_algorithm_name(TuneAlgorithm a) {
  switch (a) {
    case TuneAlgorithm::kBobyqa: return "bobyqa";
    case TuneAlgorithm::kNelderMead: return "neldermead";
    case TuneAlgorithm::kSbplx: return "sbplx";
  }
  return "?";
}

ContactEvaluation evaluate_contact(const std::vector<TuneRun>& runs, const TunedParams& params,
                                   const TuneOptions& options) {
  check_options(options);
  return evaluate_impl(runs, params, options, true);
}

ContactReplay replay_contact(const TuneRun& run, const TunedParams& params) {
  const fe::ContactFusion fusion(params.contact);
  std::array<fe::Hysteresis, kNumLegs> hyst{
      fe::Hysteresis(params.hysteresis, run.start_in_stance),
      fe::Hysteresis(params.hysteresis, run.start_in_stance),
      fe::Hysteresis(params.hysteresis, run.start_in_stance),
      fe::Hysteresis(params.hysteresis, run.start_in_stance)};
  ContactReplay r;
  r.p_contact.resize(run.samples());
  r.s_hat.resize(run.samples());
  for (size_t k = 0; k < run.samples(); ++k)
    for (int l = 0; l < kNumLegs; ++l) {
      const auto pc = fusion.evaluate(run.s_phi[k][l], run.phi[k][l], run.p_z[k][l], run.f_z[k][l]);
      r.p_contact[k][l] = pc.fused;
      r.s_hat[k][l] = hyst[l].update(pc.fused);
    }
  return r;
}

std::vector<TuneParameterInfo> tune_parameters(const TuneOptions& options) {
  std::vector<TuneParameterInfo> v;
  for (const ParamSlot& s : slots(options)) v.push_back(s.info);
  if (options.tune_hysteresis) {
    v.push_back({"hysteresis.on_level", false, kOnLo, kOnHi});
    v.push_back({"hysteresis.band", false, 0.0, kBandHi});
  }
  return v;
}

namespace {

struct Objective {
  const std::vector<TuneRun>* runs = nullptr;
  const std::vector<ParamSlot>* slots = nullptr;
  const TuneOptions* options = nullptr;
  const TunedParams* base = nullptr;
  std::vector<double>* history = nullptr;
  const std::vector<double>* x0 = nullptr;
  double best = std::numeric_limits<double>::infinity();
  std::vector<double> best_x;
  std::exception_ptr error;
  std::atomic<long long>* done = nullptr;  // progress counter, may be null
};

double objective(unsigned n, const double* x, double* grad, void* data) {
  (void)grad;  // derivative-free algorithms only
  auto* o = static_cast<Objective*>(data);
  try {
    const TunedParams p = decode(*o->slots, *o->options, *o->base, x, *o->x0);
    const double c = evaluate_impl(*o->runs, p, *o->options, false).cost;
    o->history->push_back(c);
    if (o->done != nullptr) o->done->fetch_add(1, std::memory_order_relaxed);
    if (c < o->best) {
      o->best = c;
      o->best_x.assign(x, x + n);
    }
    return c;
  } catch (...) {
    o->error = std::current_exception();
    return std::numeric_limits<double>::max();
  }
}

}  // namespace

TuneResult tune_contact_models(const std::vector<TuneRun>& runs, const TunedParams& start,
                               const TuneOptions& options,
                               std::atomic<long long>* evaluations_done) {
  check_options(options);
  if (runs.empty()) throw std::invalid_argument("tune: no runs to tune on");
  const auto wall0 = std::chrono::steady_clock::now();
  TuneResult res;
  res.start = start;
  res.before = evaluate_impl(runs, start, options, true);
  const std::vector<ParamSlot> sl = slots(options);
  // A start outside the bounds is clamped into them: the optimizer starts from there.
  const TunedParams start_in_bounds = clamp_start(sl, options, start);
  const std::vector<double> x0 = encode(sl, options, start_in_bounds);
  std::vector<double> x = x0;
  const unsigned n = static_cast<unsigned>(x.size());

  nlopt_algorithm alg = NLOPT_LN_SBPLX;
  if (options.algorithm == TuneAlgorithm::kBobyqa) alg = NLOPT_LN_BOBYQA;
  if (options.algorithm == TuneAlgorithm::kNelderMead) alg = NLOPT_LN_NELDERMEAD;
  nlopt_opt opt = nlopt_create(alg, n);
  if (!opt) throw std::runtime_error("tune: nlopt_create failed");
  struct Guard {
    nlopt_opt o;
    ~Guard() { nlopt_destroy(o); }
  } guard{opt};
  Objective obj;
  obj.runs = &runs;
  obj.slots = &sl;
  obj.options = &options;
  obj.base = &start_in_bounds;
  obj.history = &res.cost_history;
  obj.x0 = &x0;
  obj.done = evaluations_done;
  nlopt_set_min_objective(opt, objective, &obj);
  nlopt_set_lower_bounds1(opt, 0.0);
  nlopt_set_upper_bounds1(opt, 1.0);
  nlopt_set_maxeval(opt, options.max_evals);
  nlopt_set_initial_step1(opt, options.initial_step);
  nlopt_set_xtol_rel(opt, 0.0);
  nlopt_set_ftol_rel(opt, 0.0);
  double minf = 0;
  const nlopt_result r = nlopt_optimize(opt, x.data(), &minf);
  if (obj.error) std::rethrow_exception(obj.error);
  switch (r) {
    case NLOPT_SUCCESS: res.stop_reason = "success"; break;
    case NLOPT_STOPVAL_REACHED: res.stop_reason = "stopval reached"; break;
    case NLOPT_FTOL_REACHED: res.stop_reason = "ftol reached"; break;
    case NLOPT_XTOL_REACHED: res.stop_reason = "xtol reached"; break;
    case NLOPT_MAXEVAL_REACHED: res.stop_reason = "evaluation budget used"; break;
    case NLOPT_MAXTIME_REACHED: res.stop_reason = "time limit"; break;
    case NLOPT_ROUNDOFF_LIMITED: res.stop_reason = "roundoff limited"; break;
    default: res.stop_reason = "nlopt error " + std::to_string(static_cast<int>(r)); break;
  }
  res.evaluations = static_cast<int>(res.cost_history.size());
  res.best = start;
  if (!obj.best_x.empty() && obj.best < res.before.cost)
    res.best = decode(sl, options, start_in_bounds, obj.best_x.data(), x0);
  res.after = evaluate_impl(runs, res.best, options, true);
  res.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return res;
}

// ---------------------------------------------------------------------------------------------
// Parameter file.

void write_tuned_params(const TunedParams& p, const std::string& path,
                        const std::vector<std::string>& header) {
  AtomicFile file(path);
  std::ostream& o = file.stream();
  for (const std::string& h : header) o << "# " << h << "\n";
  auto num = [](double v) { return fmt("%.17g", v); };
  o << "estimator:\n";
  const fe::EstimatorParams e = ParamSlot::as_estimator(p);
  const bool one_threshold = p.hysteresis.off_level == p.hysteresis.on_level;
  std::string section;
  for (const fe::ParamDef& row : fe::estimator_parameters()) {
    if (row.group != fe::ParamGroup::kContact && row.group != fe::ParamGroup::kHysteresis) continue;
    const std::size_t dot = row.name.find('.');
    const std::string head(row.name.substr(0, dot));
    if (head != section) {
      section = head;
      o << "  " << section << ":\n";
      if (section == "hysteresis" && one_threshold) o << "    enabled: false\n";
    }
    if (row.name == "hysteresis.off_level" && one_threshold) continue;
    o << "    " << row.name.substr(dot + 1) << ": " << num(row.get(e));
    if (!row.unit.empty()) o << "  # " << row.unit;
    o << "\n";
  }
  file.commit();
}

TunedParams read_tuned_params(const std::string& path, const TunedParams& base) {
  TunedParams p = base;
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
  const YAML::Node est = root["estimator"];
  if (!est || !est.IsMap()) throw std::runtime_error(path + ": no 'estimator:' map");
  // The contact-model and hysteresis rows of the estimator's parameter table, by name.
  fe::EstimatorParams e = ParamSlot::as_estimator(p);
  for (const auto& kv : est) {
    const std::string section = kv.first.as<std::string>();
    std::string where = path;
    where += ": estimator.";
    where += section;
    if (!kv.second.IsMap()) throw std::runtime_error(where + ": not a map");
    for (const auto& entry : kv.second) {
      const std::string key = entry.first.as<std::string>();
      if (section == "hysteresis" && key == "enabled") continue;
      std::string name = section;
      name += '.';
      name += key;
      const fe::ParamDef* row = fe::find_estimator_parameter(name);
      std::string at = where;
      at += '.';
      at += key;
      if (row == nullptr ||
          (row->group != fe::ParamGroup::kContact && row->group != fe::ParamGroup::kHysteresis))
        throw std::runtime_error(at + ": not a contact-model or hysteresis parameter");
      try {
        row->set(e, entry.second.as<double>());
      } catch (const YAML::Exception&) {
        throw std::runtime_error(at + ": not a number");
      }
    }
  }
  p = {e.contact, e.hysteresis};
  if (const YAML::Node h = est["hysteresis"]; h && h["enabled"] && !h["enabled"].as<bool>())
    p.hysteresis.off_level = p.hysteresis.on_level;
  try {
    fe::validate(p.contact);
    fe::validate(p.hysteresis);
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
  return p;
}

// ---------------------------------------------------------------------------------------------
// The command.

}  // namespace footfall::scenarios
