// Ball detection on rendered frames of the simulated table, against
// MuJoCo's true ball position (the small seeded run; sim_detection_slow_test
// is the large one).
#include <gtest/gtest.h>

#include <cstdio>

#include "sim_detection.h"

namespace kicker {
namespace {

TEST(SimDetection, FindsTheBallWithinMillimetresOnRenderedFrames) {
  test::SimDetectionStats s = test::run_sim_detection(100, 1, 3.0);
  std::printf("sim detection (100 frames, seed 1, pixel noise 3): calibration rms %.2f mm; error median %.2f mm, "
              "p90 %.2f mm, max %.2f mm; misses %.0f / 1000, false %.0f / 1000; mean confidence %.2f, ball area %.0f px2\n",
              s.calibration_rms * 1000, s.quantile(0.5) * 1000, s.quantile(0.9) * 1000, s.quantile(1.0) * 1000,
              s.misses_per_1000(), s.false_per_1000(), s.mean_confidence(), s.mean_area());
  EXPECT_GT(s.frames_without_ball, 3);
  EXPECT_LT(s.calibration_rms, 0.001);
  EXPECT_LT(s.quantile(0.5), 0.001);
  EXPECT_LT(s.quantile(0.9), 0.002);
  EXPECT_LE(s.misses, 2);
  EXPECT_EQ(s.false_detections, 0);
}

}  // namespace
}  // namespace kicker
