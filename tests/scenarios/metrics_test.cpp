// Metrics on synthetic sequences whose answers are known by construction.
#include <gtest/gtest.h>

#include <cmath>

#include "footfall/scenarios/metrics.hpp"

namespace fs = footfall::scenarios;

namespace {
// A sequence of n samples with s = 1 on the given [begin, end) intervals.
std::vector<bool> intervals(int n, std::vector<std::pair<int, int>> on) {
  std::vector<bool> x(n, false);
  for (auto [a, b] : on)
    for (int k = a; k < b; ++k) x[k] = true;
  return x;
}
}  // namespace

TEST(Metrics, PerfectDetection) {
  const auto s = intervals(1000, {{100, 400}, {600, 900}});
  const fs::DetectionMetrics m = fs::detection_metrics(s, s);
  EXPECT_EQ(m.accuracy, 1.0);
  EXPECT_EQ(m.touchdowns, 2);
  EXPECT_EQ(m.liftoffs, 2);
  EXPECT_EQ(m.touchdown_delay.count, 2);
  EXPECT_EQ(m.touchdown_delay.mean_s, 0.0);
  EXPECT_EQ(m.missed_contacts, 0);
  EXPECT_EQ(m.false_detections, 0);
  EXPECT_EQ(m.bounces, 0);
}

TEST(Metrics, DelaysAccuracyAndEarlyDetection) {
  // Touchdown 1 detected 4 ms late, touchdown 2 detected 3 ms early; lift-offs 5 and 2 ms
  // late. Wrong samples: 4 + 5 + 3 + 2 = 14 of 1000.
  const auto s = intervals(1000, {{100, 400}, {600, 900}});
  const auto s_hat = intervals(1000, {{104, 405}, {597, 902}});
  const fs::DetectionMetrics m = fs::detection_metrics(s, s_hat);
  EXPECT_NEAR(m.accuracy, 1.0 - 14.0 / 1000.0, 1e-15);
  EXPECT_EQ(m.touchdown_delay.count, 2);
  EXPECT_NEAR(m.touchdown_delay.mean_s, (0.004 - 0.003) / 2, 1e-15);
  EXPECT_NEAR(m.touchdown_delay.max_s, 0.004, 1e-15);
  EXPECT_NEAR(m.touchdown_delay.min_s, -0.003, 1e-15);
  EXPECT_NEAR(m.liftoff_delay.mean_s, 0.0035, 1e-15);
  EXPECT_EQ(m.false_detections, 0);
}

TEST(Metrics, MissedContactFalseDetectionAndBounce) {
  // True: a stance, a 20 ms bounce gap, stance again, and a later stance never detected.
  // Detected: the first stance, one false blip in swing, and the bounce's second contact.
  const auto s = intervals(1000, {{100, 200}, {220, 400}, {700, 800}});
  const auto s_hat = intervals(1000, {{102, 201}, {222, 401}, {500, 510}});
  const fs::DetectionMetrics m = fs::detection_metrics(s, s_hat);
  EXPECT_EQ(m.touchdowns, 3);
  EXPECT_EQ(m.bounces, 1);           // 220 follows the lift-off at 200 by 20 ms < 50 ms
  EXPECT_EQ(m.missed_contacts, 1);   // [700, 800)
  EXPECT_EQ(m.false_detections, 1);  // the blip at 500
  EXPECT_EQ(m.touchdown_delay.count, 2);
  EXPECT_NEAR(m.touchdown_delay.mean_s, 0.002, 1e-15);
}

TEST(Metrics, CombineWeightsBySamplesAndCounts) {
  const auto s = intervals(1000, {{100, 400}});
  const auto a = fs::detection_metrics(s, intervals(1000, {{104, 400}}));  // 4 wrong, delay 4 ms
  const auto b = fs::detection_metrics(intervals(500, {{100, 300}}),
                                       intervals(500, {{102, 300}}));  // 2 wrong, delay 2 ms
  const fs::DetectionMetrics c = fs::combine({a, b});
  EXPECT_EQ(c.samples, 1500);
  EXPECT_NEAR(c.accuracy, 1.0 - 6.0 / 1500.0, 1e-15);
  EXPECT_EQ(c.touchdown_delay.count, 2);
  EXPECT_NEAR(c.touchdown_delay.mean_s, 0.003, 1e-15);
  EXPECT_NEAR(c.touchdown_delay.max_s, 0.004, 1e-15);
}

TEST(Metrics, RmsForceError) {
  std::vector<Eigen::Vector3d> f_hat = {{3, 4, 0}, {0, 0, 1}, {10, 0, 0}};
  std::vector<Eigen::Vector3d> f_true(3, Eigen::Vector3d::Zero());
  EXPECT_NEAR(fs::rms_force_error(f_hat, f_true, {true, true, false}), std::sqrt((25.0 + 1.0) / 2),
              1e-15);
  EXPECT_TRUE(std::isnan(fs::rms_force_error(f_hat, f_true, {false, false, false})));
  EXPECT_THROW(fs::detection_metrics({true}, {true, false}), std::invalid_argument);
}
