// The simulated camera's clock and latency: one frame per period, each delivered its latency
// after its exposure with what it showed then, in order.
#include <gtest/gtest.h>

#include "bioaware/softness/delayed_camera.hpp"

namespace bioaware::softness {
namespace {

TEST(DelayedCamera, FramesArriveTheirLatencyAfterExposure) {
  DelayedCamera cam(30.0, 0.1);
  const double dt = 1e-3;
  int exposed = 0, delivered = 0;
  double last_capture = -1.0;
  for (int k = 0; k <= 1000; ++k) {
    const double t = k * dt;
    if (cam.exposureDue(t)) cam.expose(t, 1e-6 * ++exposed);
    double area = 0.0, capture = 0.0;
    if (cam.deliver(t, area, capture)) {
      ++delivered;
      EXPECT_NEAR(t - capture, 0.1, dt) << k;              // the latency
      EXPECT_GT(capture, last_capture);                    // in order
      EXPECT_DOUBLE_EQ(area, 1e-6 * delivered);            // what it showed when exposed
      last_capture = capture;
    }
  }
  EXPECT_EQ(exposed, 31);             // t = 0, 1/30, ..., 1 s
  EXPECT_EQ(delivered, exposed - 3);  // the last three are still in flight at 1 s
}

}  // namespace
}  // namespace bioaware::softness
