// BallLocator: it learns the background from the first frames, then maps
// the detected ball through the calibration to the table, with the frame's
// time; a frame of another size than the calibration's is refused.
#include "kicker/hardware/camera/ball_locator.h"

#include <gtest/gtest.h>

#include "camera_test_util.h"

namespace kicker {
namespace {

// 300 px/m, the table's centre at the image centre
Calibration simple_calibration() {
  Calibration c;
  c.homography = cv::Matx33d(1 / 300.0, 0, -191.5 / 300, 0, 1 / 300.0, -143.5 / 300, 0, 0, 1);
  c.width = 384;
  c.height = 288;
  return c;
}

TEST(BallLocator, LearnsTheBackgroundThenPutsTheBallOnTheTable) {
  DetectorConfig d = test::project_camera_config().detector;
  d.background.frames = 3;
  BallLocator locator(d, simple_calibration());
  for (int i = 0; i < 3; ++i) EXPECT_FALSE(locator.locate({test::synthetic_table(), 0.02 * i, i}));
  EXPECT_TRUE(locator.detector().background().ready());
  cv::Mat f = test::synthetic_table();
  test::draw_ball(f, {191.5 + 300 * 0.2, 143.5 - 300 * 0.1}, 5.25);
  auto fix = locator.locate({f, 0.06, 3});
  ASSERT_TRUE(fix);
  EXPECT_NEAR(fix->table.x, 0.2, 0.0005);
  EXPECT_NEAR(fix->table.y, -0.1, 0.0005);
  EXPECT_DOUBLE_EQ(fix->time, 0.06);
  EXPECT_GT(fix->confidence, 0.5);
  EXPECT_FALSE(locator.locate({test::synthetic_table(), 0.08, 4}));
}

TEST(BallLocator, RefusesAFrameOfAnotherSizeThanTheCalibration) {
  BallLocator locator(test::project_camera_config().detector, simple_calibration());
  EXPECT_THROW(locator.locate({test::synthetic_table(640, 480), 0, 0}), std::invalid_argument);
}

}  // namespace
}  // namespace kicker
