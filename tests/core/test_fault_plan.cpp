// Fault plans: checked loading from YAML and JSON, each fault kind's effect on a known signal,
// determinism of the seeded faults, and an allocation-free apply().
#include "bioaware/core/fault_plan.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "alloc_count.hpp"
#include "test_util.hpp"

namespace bioaware {
namespace {

FaultPlan plan(const std::string& text) { return parseFaultPlan(text, "plan.yaml"); }

TEST(FaultPlan, LoadsYamlAndJsonAlike) {
  const auto y = plan(
      "seed: 7\n"
      "faults:\n"
      "  - {kind: spike, channel: q_rad, start_s: 1.5, duration_s: 0.2, magnitude: 0.3, probability: 0.5}\n"
      "  - {kind: disconnect, start_s: 4}\n");
  const auto j = plan(R"({"seed": 7, "faults": [
      {"kind": "spike", "channel": "q_rad", "start_s": 1.5, "duration_s": 0.2, "magnitude": 0.3, "probability": 0.5},
      {"kind": "disconnect", "start_s": 4}]})");
  for (const auto* p : {&y, &j}) {
    EXPECT_EQ(p->seed, 7u);
    ASSERT_EQ(p->faults.size(), 2u);
    EXPECT_EQ(p->faults[0].kind, FaultKind::Spike);
    EXPECT_EQ(p->faults[0].channel, "q_rad");
    EXPECT_DOUBLE_EQ(p->faults[0].start_s, 1.5);
    EXPECT_DOUBLE_EQ(p->faults[0].end_s(), 1.7);
    EXPECT_DOUBLE_EQ(p->faults[0].magnitude, 0.3);
    EXPECT_DOUBLE_EQ(p->faults[0].probability, 0.5);
    EXPECT_EQ(p->faults[1].kind, FaultKind::Disconnect);
    EXPECT_EQ(p->faults[1].channel, "*");
    EXPECT_TRUE(std::isinf(p->faults[1].duration_s));
  }
}

TEST(FaultPlan, BadFieldsNameTheFieldAndValue) {
  using test::expectInputError;
  expectInputError([] { plan("faults: [{kind: melt, start_s: 0}]"); }, "faults[0].kind", "'melt'");
  expectInputError([] { plan("faults: [{kind: nan, start: 1}]"); }, "faults[0].start", "unknown key");
  expectInputError([] { plan("faults: [{kind: nan, start_s: -1}]"); }, "faults[0].start_s", "-1");
  expectInputError([] { plan("faults: [{kind: nan, start_s: 0, duration_s: 0}]"); }, "faults[0].duration_s", "0");
  expectInputError([] { plan("faults: [{kind: spike, start_s: 0}]"); }, "faults[0].magnitude", "missing");
  expectInputError([] { plan("faults: [{kind: delay, start_s: 0, magnitude: -0.1}]"); }, "faults[0].magnitude", "-0.1");
  expectInputError([] { plan("faults: [{kind: nan, start_s: 0, magnitude: 2}]"); }, "faults[0].magnitude", "nan");
  expectInputError([] { plan("faults: [{kind: drop, start_s: 0, probability: 1.5}]"); }, "faults[0].probability", "1.5");
  expectInputError([] { plan("faults: [{kind: freeze, start_s: 0, probability: 0.5}]"); }, "faults[0].probability",
                   "freeze");
  expectInputError([] { plan("seed: 1.5\nfaults: []"); }, "seed", "1.5");
  expectInputError([] { plan("seeds: 1\nfaults: []"); }, "seeds", "unknown key");
  expectInputError([] { FaultInjector(plan("faults: [{kind: nan, channel: force_N, start_s: 0}]"), {"q_rad"}, 1e-3); },
                   "faults[0].channel", "'force_N'");
  expectInputError([] { FaultInjector(plan("faults: [{kind: delay, start_s: 0, magnitude: 100}]"), {"q"}, 1e-3); },
                   "faults[0].magnitude", "100");
}

/// Runs a ramp x_k = k through the injector (two channels: x and 10 x), sample time 1.
struct Trace {
  std::vector<double> t, a, b;
  std::vector<bool> delivered, disconnected;
};
Trace run(const FaultPlan& p, int n = 20) {
  FaultInjector inj(p, {"a", "b"}, 1.0);
  Trace tr;
  for (int k = 0; k < n; ++k) {
    double v[2] = {double(k), 10.0 * k};
    const auto e = inj.apply(k, v);
    tr.t.push_back(e.t_s), tr.a.push_back(v[0]), tr.b.push_back(v[1]);
    tr.delivered.push_back(e.deliver), tr.disconnected.push_back(e.disconnected);
  }
  return tr;
}

TEST(FaultInjector, EachKindOnARamp) {
  // Window [5, 8): samples 5, 6, 7.
  auto one = [](const std::string& f) { return plan("faults: [{" + f + ", start_s: 5, duration_s: 3}]"); };
  const auto freeze = run(one("kind: freeze, channel: a"));
  for (int k = 0; k < 20; ++k) {
    EXPECT_EQ(freeze.a[k], (k >= 5 && k < 8) ? 5.0 : k) << k;
    EXPECT_EQ(freeze.b[k], 10.0 * k);  // the other channel untouched
  }
  const auto spike = run(one("kind: spike, magnitude: 100"));
  for (int k = 0; k < 20; ++k) EXPECT_EQ(spike.b[k], 10.0 * k + ((k >= 5 && k < 8) ? 100.0 : 0.0)) << k;
  const auto nan = run(one("kind: nan, channel: b"));
  for (int k = 0; k < 20; ++k) EXPECT_EQ(std::isnan(nan.b[k]), k >= 5 && k < 8) << k;
  const auto delay = run(plan("faults: [{kind: delay, channel: a, start_s: 5, duration_s: 3, magnitude: 2}]"));
  for (int k = 0; k < 20; ++k) EXPECT_EQ(delay.a[k], (k >= 5 && k < 8) ? k - 2.0 : k) << k;
  const auto drop = run(one("kind: drop"));
  const auto disc = run(one("kind: disconnect"));
  for (int k = 0; k < 20; ++k) {
    EXPECT_EQ(drop.delivered[k], !(k >= 5 && k < 8)) << k;
    EXPECT_FALSE(drop.disconnected[k]);
    EXPECT_EQ(disc.delivered[k], !(k >= 5 && k < 8)) << k;
    EXPECT_EQ(disc.disconnected[k], k >= 5 && k < 8) << k;
  }
  const auto back = run(one("kind: clock_jump, magnitude: -4"));  // backwards in the window
  for (int k = 0; k < 20; ++k) EXPECT_EQ(back.t[k], (k >= 5 && k < 8) ? k - 4.0 : k) << k;
  const auto fwd = run(plan("faults: [{kind: clock_jump, start_s: 5, magnitude: 1000}]"));  // for good
  for (int k = 0; k < 20; ++k) EXPECT_EQ(fwd.t[k], k >= 5 ? k + 1000.0 : k) << k;
}

TEST(FaultInjector, SeededFaultsAreDeterministicAndHitTheirFraction) {
  const auto p = plan("seed: 3\nfaults: [{kind: drop, start_s: 0, probability: 0.3}]");
  const auto a = run(p, 20000), b = run(p, 20000);
  EXPECT_EQ(a.delivered, b.delivered);
  long dropped = 0;
  for (bool d : a.delivered) dropped += !d;
  EXPECT_NEAR(dropped / 20000.0, 0.3, 0.015);  // binomial sigma 0.0032
  auto q = p;
  q.seed = 4;
  EXPECT_NE(run(q, 20000).delivered, a.delivered);
}

TEST(FaultInjector, ApplyAllocatesNothing) {
  BIOAWARE_REQUIRE_ALLOC_COUNT();
  const auto p = plan(
      "faults: [{kind: delay, start_s: 1, magnitude: 3}, {kind: freeze, channel: a, start_s: 2},"
      " {kind: spike, start_s: 0, magnitude: 1, probability: 0.5}, {kind: drop, start_s: 0, probability: 0.1},"
      " {kind: clock_jump, start_s: 4, magnitude: -1}, {kind: nan, channel: b, start_s: 6}]");
  FaultInjector inj(p, {"a", "b"}, 1.0);
  double v[2] = {0.0, 0.0};
  const long n = test::countAllocations([&] {
    for (int k = 0; k < 1000; ++k) {
      v[0] = k, v[1] = -k;
      inj.apply(k, v);
    }
  });
  EXPECT_EQ(n, 0);
  EXPECT_GT(inj.samplesAffected(), 900);
}

}  // namespace
}  // namespace bioaware
