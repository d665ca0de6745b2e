// The per-tick updates must not touch the heap. Eigen allocates with malloc (not operator
// new), so this executable interposes malloc/calloc/realloc (glibc exports the real ones as
// __libc_*) and counts calls while a flag is set; operator new goes through malloc too.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstddef>
#include <vector>

#include "footfall/estimator/estimator.hpp"
#include "test_support.hpp"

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

struct CountAllocations {
  CountAllocations() {
    g_allocations = 0;
    g_counting = true;
  }
  ~CountAllocations() { g_counting = false; }
  long count() const { return g_allocations.load(); }
};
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

TEST(NoAllocation, CounterSeesAllocations) {
  CountAllocations counter;
  Eigen::VectorXd v(18);  // Eigen's heap
  std::vector<int> w(18);  // operator new
  v.setZero();
  w[0] = 1;
  EXPECT_EQ(counter.count(), 2);
}

TEST(NoAllocation, EstimatorObserversBankAndFsmUpdates) {
  fe::testing::FakeQuadruped robot;
  fe::EstimatorParams params;
  fe::Estimator est(params);
  fe::ObserverBank bank(15.0, 1e-3, 18);
  fe::MomentumObserver obs(params.observer, 18);
  fe::EventFsm fsm;
  Eigen::VectorXd Stau = Eigen::VectorXd::Constant(18, 0.5);
  std::array<Eigen::Vector3d, 4> f_W{};
  for (auto& f : f_W) f = Eigen::Vector3d(0, 0, 100);
  std::vector<fe::DynamicsTerms> samples;
  for (int k = 0; k < 300; ++k) samples.push_back(robot.step(Stau, f_W));
  samples[150].p[3] = std::nan("");  // a refused step as well

  CountAllocations counter;
  for (int k = 0; k < 300; ++k) {
    const fe::DynamicsTerms& d = samples[k];
    const bool sp = (k / 50) % 2 == 0;
    est.update(k * 1e-3, d, {sp, !sp, sp, !sp}, {0.3, 0.3, 0.3, 0.3});
    bank.update(d);
    if (k != 150) obs.update(d.p, d.CTu, d.g, d.Stau);
    fsm.update(k * 1e-3, {sp, !sp, sp, !sp}, {sp, sp, !sp, !sp});
  }
  const long n = counter.count();
  EXPECT_EQ(n, 0);
  EXPECT_GT(fsm.log().size(), 0);  // transitions were logged without allocating
}
