// The scenario files' metric table and the checks of their expect: bounds (scenario_file.hpp).
#include <algorithm>
#include <cmath>
#include <limits>

#include "footfall/scenarios/scenario_file.hpp"

namespace footfall::scenarios {

namespace fe = footfall::estimator;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double ms(double s) { return 1e3 * s; }

// A delay is undefined when no edge was matched.
double delay_or_nan(const EdgeDelays& d, bool mean) {
  if (d.count == 0) return kNaN;
  return ms(mean ? d.mean_s : d.max_s);
}
double p95_or_nan(const EdgeDelays& d) { return d.count == 0 ? kNaN : ms(d.p95_s); }

}  // namespace

const std::vector<MetricInfo>& metric_table() {
  using R = SimulationResult;
  constexpr int C = static_cast<int>(fe::ObserverKind::kContinuous);
  constexpr int D = static_cast<int>(fe::ObserverKind::kDiscrete);
  constexpr int I = static_cast<int>(fe::ObserverKind::kIntegral);
  static const std::vector<MetricInfo> table = {
      {"accuracy", "", "fraction of samples (all legs, after settle) with s_hat = s, [0, 1]",
       [](const R& r) { return r.detection.accuracy; }},
      {"leg_accuracy", "", "the lowest per-leg accuracy, [0, 1]",
       [](const R& r) {
         double a = 1.0;
         for (const auto& d : r.detection_per_leg) a = std::min(a, d.accuracy);
         return a;
       }},
      {"touchdown_delay_mean", "ms", "mean touchdown detection delay (NaN if none matched)",
       [](const R& r) { return delay_or_nan(r.detection.touchdown_delay, true); }},
      {"touchdown_delay", "ms",
       "largest touchdown detection delay (one sample: reported, not bounded by the suite)",
       [](const R& r) { return delay_or_nan(r.detection.touchdown_delay, false); }},
      {"touchdown_delay_p95", "ms",
       "95th percentile (nearest rank) of the touchdown detection delays (metrics.hpp)",
       [](const R& r) { return p95_or_nan(r.detection.touchdown_delay); }},
      {"liftoff_delay_mean", "ms", "mean lift-off detection delay",
       [](const R& r) { return delay_or_nan(r.detection.liftoff_delay, true); }},
      {"liftoff_delay", "ms", "largest lift-off detection delay",
       [](const R& r) { return delay_or_nan(r.detection.liftoff_delay, false); }},
      {"liftoff_delay_p95", "ms", "95th percentile (nearest rank) of the lift-off detection delays",
       [](const R& r) { return p95_or_nan(r.detection.liftoff_delay); }},
      {"touchdowns", "", "true touchdowns after settle (all legs)",
       [](const R& r) { return double(r.detection.touchdowns); }},
      {"missed", "", "missed contacts (true stance never detected), all legs",
       [](const R& r) { return double(r.detection.missed_contacts); }},
      {"false_detections", "", "detected touchdowns matched to no true touchdown, all legs",
       [](const R& r) { return double(r.detection.false_detections); }},
      {"bounces", "", "true lift-offs within the bounce gap (50 ms) of a true touchdown, all legs",
       [](const R& r) { return double(r.locomotion.touchdown_bounces); }},
      // Paper metrics and controller timing (metrics.hpp).
      {"paper_accuracy", "",
       "accuracy inside +-paper_window (0.2 s) of every true touchdown, [0, 1]",
       [](const R& r) { return r.detection.paper_samples ? r.detection.paper_accuracy : kNaN; }},
      {"touchdown_vs_schedule_mean", "ms", "mean true touchdown - scheduled touchdown",
       [](const R& r) { return delay_or_nan(r.detection.touchdown_vs_schedule, true); }},
      {"liftoff_vs_schedule_mean", "ms", "mean true lift-off - scheduled lift-off",
       [](const R& r) { return delay_or_nan(r.detection.liftoff_vs_schedule, true); }},
      {"swing_rms_continuous", "N", "swing RMS force error, continuous observer",
       [](const R& r) { return r.force.swing[C]; }},
      {"swing_rms_discrete", "N", "swing RMS force error, discrete observer",
       [](const R& r) { return r.force.swing[D]; }},
      {"swing_rms_integral", "N", "swing RMS force error, integral observer",
       [](const R& r) { return r.force.swing[I]; }},
      {"swing_rms_ratio", "", "swing RMS continuous / discrete",
       [](const R& r) { return r.force.swing[C] / r.force.swing[D]; }},
      {"settled_swing_rms_continuous", "N",
       "settled-swing RMS force error (the observer's own disturbance), continuous",
       [](const R& r) { return r.force.swing_settled[C]; }},
      {"settled_swing_rms_discrete", "N", "settled-swing RMS force error, discrete",
       [](const R& r) { return r.force.swing_settled[D]; }},
      {"settled_swing_rms_integral", "N", "settled-swing RMS force error, integral",
       [](const R& r) { return r.force.swing_settled[I]; }},
      {"settled_swing_rms_ratio", "",
       "settled-swing RMS continuous / discrete (the paper's Fig. 3 ratio: 8.7 / 4.1 = 2.1)",
       [](const R& r) { return r.force.swing_settled[C] / r.force.swing_settled[D]; }},
      {"stance_rms_continuous", "N", "stance RMS force error, continuous observer",
       [](const R& r) { return r.force.stance[C]; }},
      {"stance_rms_discrete", "N", "stance RMS force error, discrete observer",
       [](const R& r) { return r.force.stance[D]; }},
      {"stance_rms_integral", "N", "stance RMS force error, integral observer",
       [](const R& r) { return r.force.stance[I]; }},
      {"falls", "", "1 if the robot fell, else 0 (`falls: 0` is short for falls_max: 0)",
       [](const R& r) { return r.locomotion.fell ? 1.0 : 0.0; }},
      {"roll", "deg", "largest |roll| after settle",
       [](const R& r) { return r.locomotion.max_roll_deg; }},
      {"pitch", "deg", "largest |pitch| after settle",
       [](const R& r) { return r.locomotion.max_pitch_deg; }},
      {"height_dev", "m", "largest trunk height deviation above the ground after settle",
       [](const R& r) { return r.locomotion.max_height_dev; }},
      {"vx", "m_s", "mean trunk x velocity after settle [m/s]",
       [](const R& r) { return r.locomotion.mean_vx; }},
      {"peak_force", "N", "largest true normal force on any foot after settle",
       [](const R& r) { return r.locomotion.peak_normal_force; }},
      {"rejected", "", "estimator samples refused (non-finite or unusable input)",
       [](const R& r) { return double(r.estimator_rejected); }},
  };
  return table;
}

const MetricInfo* find_metric(std::string_view name) {
  for (const auto& m : metric_table())
    if (m.name == name) return &m;
  return nullptr;
}

std::vector<Check> check_expectations(const Expectations& expect, const SimulationResult& r) {
  std::vector<Check> out;
  for (const Bound& b : expect.bounds) {
    Check c;
    c.bound = b;
    const MetricInfo* m = find_metric(b.metric);
    c.value = m ? m->value(r) : kNaN;
    c.passed = std::isfinite(c.value) && (b.is_min ? c.value >= b.limit : c.value <= b.limit);
    out.push_back(c);
  }
  // A fall fails the run unless the file bounds `falls` itself (e.g. falls_max: 1 for a
  // scenario that studies falling): the implicit check `falls <= 0` (line 0).
  const bool bounded = std::any_of(expect.bounds.begin(), expect.bounds.end(),
                                   [](const Bound& b) { return b.metric == "falls"; });
  if (r.locomotion.fell && !bounded) {
    Check c;
    c.bound = Bound{"falls", false, 0.0, 0};
    c.value = 1.0;
    c.passed = false;
    out.push_back(c);
  }
  return out;
}

std::string describe_check(const Check& c) {
  // Appended piecewise: GCC 12's -Wrestrict misfires on chained string + here.
  const MetricInfo* m = find_metric(c.bound.metric);
  std::string unit;
  if (m && !m->unit.empty()) {
    unit = " ";
    unit += m->unit == "m_s" ? "m/s" : m->unit;
  }
  std::string s = c.bound.metric;
  s += " = ";
  s += std::isfinite(c.value) ? format_number(c.value) : std::string("n/a");
  s += unit;
  if (c.passed)
    s += c.bound.is_min ? " >= " : " <= ";
  else
    s += c.bound.is_min ? " < min " : " > max ";
  s += format_number(c.bound.limit);
  s += unit;
  if (!c.passed && !std::isfinite(c.value)) s += " (metric undefined for this run)";
  return s;
}

}  // namespace footfall::scenarios
