// Metrics on synthetic sequences whose answers are known by construction.
#include <gtest/gtest.h>

#include <cmath>

#include "footfall/scenarios/metrics.hpp"

namespace fsc = footfall::scenarios;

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
  const fsc::DetectionMetrics m = fsc::detection_metrics(s, s);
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
  const fsc::DetectionMetrics m = fsc::detection_metrics(s, s_hat);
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
  const fsc::DetectionMetrics m = fsc::detection_metrics(s, s_hat);
  EXPECT_EQ(m.touchdowns, 3);
  // A bounce is a lift-off within 50 ms after a touchdown (metrics.hpp); here every contact
  // lasts >= 100 ms, so none. (Before, a touchdown 20 ms after a lift-off counted: 1.)
  EXPECT_EQ(m.bounces, 0);
  EXPECT_EQ(m.missed_contacts, 1);   // [700, 800)
  EXPECT_EQ(m.false_detections, 1);  // the blip at 500
  EXPECT_EQ(m.touchdown_delay.count, 2);
  EXPECT_NEAR(m.touchdown_delay.mean_s, 0.002, 1e-15);
}

TEST(Metrics, BounceIsALiftOffSoonAfterATouchdown) {
  // Lift-off 30 ms after the touchdown at 100: a bounce. The later touchdown at 300 follows
  // that lift-off by 170 ms and is not.
  EXPECT_EQ(fsc::detection_metrics(intervals(1000, {{100, 130}, {300, 600}}),
                                  intervals(1000, {{100, 130}, {300, 600}}))
                .bounces,
            1);
  // A touchdown 20 ms after a 200 ms stance: no lift-off follows a touchdown within 50 ms.
  EXPECT_EQ(fsc::detection_metrics(intervals(1000, {{100, 300}, {320, 600}}),
                                  intervals(1000, {{100, 300}, {320, 600}}))
                .bounces,
            0);
  // Exactly the gap (50 samples) is not a bounce, 49 is.
  EXPECT_EQ(fsc::detection_metrics(intervals(500, {{100, 150}}), intervals(500, {{100, 150}})).bounces, 0);
  EXPECT_EQ(fsc::detection_metrics(intervals(500, {{100, 149}}), intervals(500, {{100, 149}})).bounces, 1);
}

TEST(Metrics, PaperWindowCountsOnlySamplesAroundTouchdowns) {
  // The trace of DelaysAccuracyAndEarlyDetection with W = 0.1 s: windows [0, 200] and
  // [500, 700] (inclusive), 201 + 201 samples. Wrong inside: the 4 late samples
  // 100..103 and the 3 early ones 597..599; the lift-off errors (400..404, 900..901) are
  // outside.
  const auto s = intervals(1000, {{100, 400}, {600, 900}});
  const auto s_hat = intervals(1000, {{104, 405}, {597, 902}});
  fsc::DetectionOptions opt;
  opt.paper_window_s = 0.1;
  const fsc::DetectionMetrics m = fsc::detection_metrics(s, s_hat, opt);
  EXPECT_EQ(m.paper_samples, 402);
  EXPECT_NEAR(m.paper_accuracy, 1.0 - 7.0 / 402.0, 1e-15);
  EXPECT_NEAR(m.accuracy, 1.0 - 14.0 / 1000.0, 1e-15);  // unchanged
  // Overlapping windows count each sample once: touchdowns at 100 and 150 -> [0, 250].
  const auto b = intervals(1000, {{100, 130}, {150, 400}});
  const fsc::DetectionMetrics mb = fsc::detection_metrics(b, b, opt);
  EXPECT_EQ(mb.paper_samples, 251);
  EXPECT_EQ(mb.paper_accuracy, 1.0);
  // No touchdown: no window.
  const fsc::DetectionMetrics none =
      fsc::detection_metrics(std::vector<bool>(100, false), std::vector<bool>(100, true), opt);
  EXPECT_EQ(none.paper_samples, 0);
  // Combining weights by window samples.
  const fsc::DetectionMetrics c = fsc::combine({m, mb});
  EXPECT_EQ(c.paper_samples, 653);
  EXPECT_NEAR(c.paper_accuracy, 1.0 - 7.0 / 653.0, 1e-15);
}

TEST(Metrics, ScheduleTimingIsTrueEdgeMinusScheduledEdge) {
  const auto s_phi = intervals(1000, {{100, 400}, {600, 900}});
  const auto s = intervals(1000, {{103, 408}, {598, 905}});
  const fsc::DetectionMetrics m = fsc::detection_metrics(s, s, s_phi);
  EXPECT_EQ(m.touchdown_vs_schedule.count, 2);
  EXPECT_NEAR(m.touchdown_vs_schedule.mean_s, (0.003 - 0.002) / 2, 1e-15);
  EXPECT_NEAR(m.touchdown_vs_schedule.min_s, -0.002, 1e-15);
  EXPECT_NEAR(m.liftoff_vs_schedule.mean_s, (0.008 + 0.005) / 2, 1e-15);
  EXPECT_NEAR(m.liftoff_vs_schedule.max_s, 0.008, 1e-15);
  // A true touchdown further than schedule_window_s (0.1 s) from the schedule is not matched.
  const auto far = intervals(1000, {{250, 400}});
  EXPECT_EQ(fsc::detection_metrics(far, far, intervals(1000, {{100, 400}})).touchdown_vs_schedule.count, 0);
  // Without s_phi: none.
  EXPECT_EQ(fsc::detection_metrics(s, s).touchdown_vs_schedule.count, 0);
  EXPECT_THROW(fsc::detection_metrics(s, s, std::vector<bool>(10, false)), std::invalid_argument);
}

TEST(Metrics, CombineWeightsBySamplesAndCounts) {
  const auto s = intervals(1000, {{100, 400}});
  const auto a = fsc::detection_metrics(s, intervals(1000, {{104, 400}}));  // 4 wrong, delay 4 ms
  const auto b = fsc::detection_metrics(intervals(500, {{100, 300}}),
                                       intervals(500, {{102, 300}}));  // 2 wrong, delay 2 ms
  const fsc::DetectionMetrics c = fsc::combine({a, b});
  EXPECT_EQ(c.samples, 1500);
  EXPECT_NEAR(c.accuracy, 1.0 - 6.0 / 1500.0, 1e-15);
  EXPECT_EQ(c.touchdown_delay.count, 2);
  EXPECT_NEAR(c.touchdown_delay.mean_s, 0.003, 1e-15);
  EXPECT_NEAR(c.touchdown_delay.max_s, 0.004, 1e-15);
}

TEST(Metrics, RmsForceError) {
  std::vector<Eigen::Vector3d> f_hat = {{3, 4, 0}, {0, 0, 1}, {10, 0, 0}};
  std::vector<Eigen::Vector3d> f_true(3, Eigen::Vector3d::Zero());
  EXPECT_NEAR(fsc::rms_force_error(f_hat, f_true, {true, true, false}), std::sqrt((25.0 + 1.0) / 2),
              1e-15);
  EXPECT_TRUE(std::isnan(fsc::rms_force_error(f_hat, f_true, {false, false, false})));
  EXPECT_THROW(fsc::detection_metrics({true}, {true, false}), std::invalid_argument);
}

// Outside fact: the nearest-rank percentile (the ceil(q n)-th smallest value; Hyndman & Fan's
// definition 1). 20 values 1..20 ms: ceil(0.95 * 20) = 19 -> 19 ms (a naive floating ceil of
// 19.000000000000004 would give 20); 21 values: ceil(19.95) = 20 -> 20 ms; one value: itself.
TEST(Metrics, NearestRankPercentile) {
  std::vector<double> v;
  for (int i = 1; i <= 20; ++i) v.push_back(1e-3 * i);
  EXPECT_DOUBLE_EQ(fsc::nearest_rank(v, 0.95), 19e-3);
  v.push_back(21e-3);
  EXPECT_DOUBLE_EQ(fsc::nearest_rank(v, 0.95), 20e-3);
  EXPECT_DOUBLE_EQ(fsc::nearest_rank({7e-3}, 0.95), 7e-3);
  EXPECT_EQ(fsc::nearest_rank({}, 0.95), 0.0);
}

// One missed-and-recovered touchdown among 20 sets the max but not the p95: 19 touchdowns
// detected 2 ms late, one 150 ms late (a late detection inside its long stance). Max 150 ms,
// p95 = the 19th of 20 sorted = 2 ms. Pooled over two legs (combine) the p95 is the pooled
// sample's, not the larger leg's.
TEST(Metrics, P95IgnoresOneOutlierAndPoolsOverLegs) {
  std::vector<std::pair<int, int>> on, on_hat;
  for (int i = 0; i < 20; ++i) {
    const int k = 100 + 400 * i;
    on.push_back({k, k + 300});
    on_hat.push_back({k + (i == 7 ? 150 : 2), k + 300});
  }
  const auto s = intervals(8200, on), s_hat = intervals(8200, on_hat);
  const fsc::DetectionMetrics m = fsc::detection_metrics(s, s_hat);
  ASSERT_EQ(m.touchdown_delay.count, 20);
  EXPECT_NEAR(m.touchdown_delay.max_s, 0.150, 1e-12);
  EXPECT_NEAR(m.touchdown_delay.p95_s, 0.002, 1e-12);
  // A second leg with 20 touchdowns all 5 ms late: pooled and sorted, 19 x 2 ms, 20 x 5 ms,
  // 150 ms; ceil(0.95 * 40) = 38th -> 5 ms.
  std::vector<std::pair<int, int>> on5;
  for (int i = 0; i < 20; ++i) on5.push_back({100 + 400 * i + 5, 400 + 400 * i});
  const fsc::DetectionMetrics m5 = fsc::detection_metrics(s, intervals(8200, on5));
  EXPECT_NEAR(m5.touchdown_delay.p95_s, 0.005, 1e-12);
  const fsc::DetectionMetrics both = fsc::combine({m, m5});
  EXPECT_EQ(both.touchdown_delay.count, 40);
  EXPECT_NEAR(both.touchdown_delay.p95_s, 0.005, 1e-12);
  // Read back from JSON (no values): the larger part p95 stands in.
  fsc::DetectionMetrics m_read = m, m5_read = m5;
  m_read.touchdown_delay.values_s.clear();
  m5_read.touchdown_delay.values_s.clear();
  EXPECT_NEAR(fsc::combine({m_read, m5_read}).touchdown_delay.p95_s, 0.005, 1e-12);
}

TEST(Metrics, ContactHeldThroughABriefAirGapHasZeroDelay) {
  // True: stance [100, 300), 4 ms in the air, stance [304, 600). Detected: [102, 450) then,
  // after a drop-out, [470, 601). The re-touchdown at 304 is already reported (s_hat stayed 1
  // through the gap): delay 0, not the 166 ms to the re-detection edge at 470, which belongs
  // to the drop-out and is a false detection. The 4 ms lift-off at 300 was never seen (no
  // delay for it); the detector's lift-off at 450 is not taken for the one at 600.
  const auto s = intervals(1000, {{100, 300}, {304, 600}});
  const auto s_hat = intervals(1000, {{102, 450}, {470, 601}});
  const fsc::DetectionMetrics m = fsc::detection_metrics(s, s_hat);
  ASSERT_EQ(m.touchdown_delay.count, 2);
  EXPECT_NEAR(m.touchdown_delay.max_s, 0.002, 1e-15);  // the first touchdown, 2 ms
  EXPECT_NEAR(m.touchdown_delay.min_s, 0.0, 1e-15);    // the held-through one
  EXPECT_EQ(m.false_detections, 1);                    // the re-detection at 470
  ASSERT_EQ(m.liftoff_delay.count, 1);
  EXPECT_NEAR(m.liftoff_delay.max_s, 0.001, 1e-15);    // 600 -> 601
  // Before this rule the same sequence gave a 166 ms touchdown delay and no false detection.
}
