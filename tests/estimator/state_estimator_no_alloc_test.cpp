// StateEstimator::update() must not touch the heap (the same malloc interposition as
// no_alloc_test.cpp: Eigen allocates with malloc, operator new goes through malloc too).
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstddef>
#include <vector>

#include "footfall/estimator/state_estimator.hpp"

extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
}

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
void note() {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1);
}
}  // namespace

extern "C" {
void* malloc(std::size_t n) {
  note();
  return __libc_malloc(n);
}
void* calloc(std::size_t n, std::size_t m) {
  note();
  return __libc_calloc(n, m);
}
void* realloc(void* p, std::size_t n) {
  note();
  return __libc_realloc(p, n);
}
}

namespace fe = footfall::estimator;

TEST(StateEstimatorNoAllocation, CounterSeesAllocations) {
  g_allocations = 0;
  g_counting = true;
  Eigen::VectorXd v(18);
  v.setZero();
  g_counting = false;
  EXPECT_EQ(g_allocations.load(), 1);
}

TEST(StateEstimatorNoAllocation, UpdateIncludingRefusalsAndGaps) {
  for (const bool height_rows : {true, false}) {
    fe::StateEstimatorParams p;
    p.use_foot_height = height_rows;
    fe::StateEstimator f(p);
    std::vector<fe::StateEstimatorInput> inputs(400);
    for (int k = 0; k < 400; ++k) {
      fe::StateEstimatorInput& in = inputs[k];
      in.t_s = k * 1e-3;
      in.f_B = Eigen::Vector3d(0.01 * k, 0.0, 9.81);
      for (int leg = 0; leg < fe::kNumLegs; ++leg) {
        in.r_W[leg] = Eigen::Vector3d(0.3 * (leg < 2 ? 1 : -1), 0.15 * (leg % 2 ? 1 : -1), -0.5);
        in.contact[leg] = ((k / 100 + leg) % 2) ? 0.9 : 0.1;
      }
    }
    inputs[200].w_B.x() = std::nan("");  // refused, then a gap
    g_allocations = 0;
    g_counting = true;
    for (const auto& in : inputs) f.update(in);
    g_counting = false;
    EXPECT_EQ(g_allocations.load(), 0) << "height rows " << height_rows;
    EXPECT_EQ(f.output().rejected, 1u);
  }
}
