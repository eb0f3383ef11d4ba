// The large run of the detection experiment on rendered frames (2,000
// frames at pixel noise 3, 1,000 at 5), and the same frames through the min_rgb
// channel for comparison: it loses the ball under the grey rods.
#include <gtest/gtest.h>

#include <cstdio>

#include "sim_detection.h"

namespace kicker {
namespace {

void print(const char* what, const test::SimDetectionStats& s) {
  std::printf("%s: %d frames with the ball, %d without; calibration rms %.2f mm; error median %.2f mm, "
              "IQR %.2f-%.2f mm, p90 %.2f mm, p99 %.2f mm, max %.2f mm; misses %.1f / 1000, false %.1f / 1000; "
              "mean confidence %.2f\n",
              what, s.frames_with_ball, s.frames_without_ball, s.calibration_rms * 1000, s.quantile(0.5) * 1000,
              s.quantile(0.25) * 1000, s.quantile(0.75) * 1000, s.quantile(0.9) * 1000, s.quantile(0.99) * 1000,
              s.quantile(1.0) * 1000, s.misses_per_1000(), s.false_per_1000(), s.mean_confidence());
  for (const auto& [name, list] : {std::pair{"missed", &s.missed}, std::pair{"far off", &s.wrong}}) {
    if (list->empty()) continue;
    std::printf("  %s at (m):", name);
    for (std::size_t i = 0; i < list->size() && i < 12; ++i) std::printf(" (%.3f, %.3f)", (*list)[i].x, (*list)[i].y);
    std::printf("\n");
  }
}

TEST(SimDetectionSlow, TwoThousandFramesAtPixelNoiseThree) {
  test::SimDetectionStats s = test::run_sim_detection(2000, 11, 3.0);
  print("sim detection, seed 11, pixel noise 3", s);
  EXPECT_LT(s.quantile(0.5), 0.001);
  EXPECT_LT(s.quantile(0.9), 0.002);
  EXPECT_LT(s.quantile(0.99), 0.006);
  EXPECT_LT(s.misses_per_1000(), 10);
  EXPECT_LT(s.false_per_1000(), 5);
}

TEST(SimDetectionSlow, OneThousandFramesAtPixelNoiseFive) {
  test::SimDetectionStats s = test::run_sim_detection(1000, 12, 5.0);
  print("sim detection, seed 12, pixel noise 5", s);
  EXPECT_LT(s.quantile(0.5), 0.0015);
  EXPECT_LT(s.misses_per_1000(), 30);
  EXPECT_LT(s.false_per_1000(), 10);
}

TEST(SimDetectionSlow, TheMinRgbChannelLosesTheBallUnderTheRods) {
  DetectorConfig c = test::project_camera_config().detector;
  c.channel = DetectorChannel::MinRgb;
  c.threshold = 30;
  c.contrast_full = 100;
  c.expected_area = 80;
  test::SimDetectionStats s = test::run_sim_detection(500, 13, 3.0, 0.02, &c);
  print("sim detection, min_rgb channel, seed 13, pixel noise 3", s);
  // what the yellow channel is for: grey rods uncovered by tilted figures
  // look like a ball, and the ball on a rod's line loses its middle
  EXPECT_GT(s.misses_per_1000() + s.false_per_1000(), 50);
}

}  // namespace
}  // namespace kicker
