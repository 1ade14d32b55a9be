// The real-time steps (controllers, depth estimator, safety supervisor) allocate nothing:
// a counting global operator new around many steps.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <numbers>
#include <vector>

#include "bioaware/softness/fyd2_control.hpp"

namespace {
std::atomic<long> g_allocations{0};
}

void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace bioaware::softness {
namespace {

TEST(RealTime, ControllerAndSafetyStepsDoNotAllocate) {
  const Fyd2Model m = defaultFyd2Model();
  ThesisStiffnessController a(m, m.sigma_ref);
  ThesisFaController b(m, m.xi_specimen1);
  ImprovedStiffnessController c(m, m.sigma_ref, m.improved_lead, m.improved_trim_gain);
  ImprovedFaController d(m, m.xi_specimen1, m.improved_lead, m.improved_kappa_gain);
  SafetySupervisor s(m);
  Fyd2Reading r;
  r.stretch_measured = 30.0 * std::numbers::pi / 180.0;
  {  // the counter sees allocations
    const long c0 = g_allocations.load();
    auto* v = new std::vector<double>(100);
    EXPECT_GE(g_allocations.load() - c0, 2);
    delete v;
  }
  const long before = g_allocations.load();
  double sink = 0.0;
  for (int k = 0; k < 2000; ++k) {
    r.t = k * 1e-3;
    r.force_fresh = true;
    r.force = 0.002 * k;
    r.frame_ready = k % 33 == 0;
    r.area = 1e-6 * k / 10.0;
    r.frame_capture_t = r.t - 0.1;
    sink += a.step(r) + b.step(r) + c.step(r) + d.step(r);
    sink += s.filter(sink, r, 1e-3);
  }
  EXPECT_EQ(g_allocations.load() - before, 0);
  EXPECT_GT(sink, 0.0);
}

}  // namespace
}  // namespace bioaware::softness
