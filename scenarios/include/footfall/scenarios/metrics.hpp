// Contact-detection and force-estimation metrics of one leg against the simulator's ground
// truth (the "force plate"). Pure functions of sampled sequences, so they are tested on
// synthetic sequences with known answers (tests/scenarios/metrics_test.cpp).
//
// Definitions (dt = sample period):
//  - accuracy: fraction of samples with s_hat == s.
//  - a true touchdown is a 0 -> 1 edge of s, a true lift-off a 1 -> 0 edge. Each is matched to
//    the nearest s_hat edge of the same direction within [edge - window, next opposite true
//    edge) (window = `match_window_s`, so detections that anticipate the event by less than
//    the window count, with a negative delay). delay = (s_hat edge - true edge) * dt.
//  - missed contact: a true stance interval (s == 1 for at least `min_stance_s`) during which
//    s_hat never reads 1.
//  - false detection: an s_hat 0 -> 1 edge matched to no true touchdown.
//  - bounce: a true touchdown that follows a true lift-off by less than `bounce_gap_s`
//    (the foot left the ground briefly and came back).
#pragma once

#include <Eigen/Core>
#include <vector>

namespace footfall::scenarios {

struct DetectionOptions {
  double dt = 1e-3;              // [s]
  double match_window_s = 0.02;  // how early a detection may be and still count [s]
  double min_stance_s = 0.005;   // shorter true contacts are not counted as missed [s]
  double bounce_gap_s = 0.05;    // [s]
};

struct EdgeDelays {
  int count = 0;         // matched edges
  double mean_s = 0.0;   // mean delay [s] (0 when count == 0)
  double max_s = 0.0;    // largest delay [s]
  double min_s = 0.0;    // smallest (most negative = earliest) delay [s]
};

struct DetectionMetrics {
  int samples = 0;
  double accuracy = 0.0;  // [0, 1]
  int touchdowns = 0;     // true touchdowns
  int liftoffs = 0;       // true lift-offs
  EdgeDelays touchdown_delay, liftoff_delay;
  int missed_contacts = 0;
  int false_detections = 0;
  int bounces = 0;
};

// s: true contact per sample; s_hat: detected contact per sample (same length).
DetectionMetrics detection_metrics(const std::vector<bool>& s, const std::vector<bool>& s_hat,
                                   const DetectionOptions& options = {});

// Sums metrics of several legs or runs (accuracy weighted by samples, delays by count).
DetectionMetrics combine(const std::vector<DetectionMetrics>& parts);

// RMS of |f_hat - f_true| over the samples where `mask` is true [N]; NaN if none.
double rms_force_error(const std::vector<Eigen::Vector3d>& f_hat,
                       const std::vector<Eigen::Vector3d>& f_true, const std::vector<bool>& mask);

}  // namespace footfall::scenarios
