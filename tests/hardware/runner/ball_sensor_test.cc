// BallSensor: the camera read without waiting. PolledBallSensor locates
// every frame the source has and keeps the newest; CameraThread does the
// same on a thread of its own.
#include "kicker/hardware/runner/ball_sensor.h"

#include <chrono>
#include <thread>

#include <gtest/gtest.h>

#include "../camera/camera_test_util.h"
#include "kicker/hardware/camera/memory_frame_source.h"

namespace kicker {
namespace {

Calibration simple_calibration() {  // 300 px/m, the table's centre at the image centre
  Calibration c;
  c.homography = cv::Matx33d(1 / 300.0, 0, -191.5 / 300, 0, 1 / 300.0, -143.5 / 300, 0, 0, 1);
  c.width = 384;
  c.height = 288;
  return c;
}

std::vector<cv::Mat> frames_with_ball_last(int background) {
  std::vector<cv::Mat> f;
  for (int i = 0; i < background; ++i) f.push_back(test::synthetic_table());
  cv::Mat b = test::synthetic_table();
  test::draw_ball(b, {191.5 + 300 * 0.1, 143.5}, 5.25);
  f.push_back(b);
  return f;
}

DetectorConfig detector(int background) {
  DetectorConfig d = test::project_camera_config().detector;
  d.background.frames = background;
  return d;
}

TEST(PolledBallSensor, LocatesEveryWaitingFrameAndKeepsTheNewest) {
  ManualClock clock(3.0);
  MemoryFrameSource source(frames_with_ball_last(3));
  BallLocator locator(detector(3), simple_calibration());
  PolledBallSensor sensor(source, locator, clock);
  sensor.update();
  const BallReading& r = sensor.reading();
  EXPECT_TRUE(r.new_frame);
  EXPECT_EQ(r.frames, 4);
  ASSERT_TRUE(r.ball);
  EXPECT_NEAR(r.ball->table.x, 0.1, 0.001);
  EXPECT_DOUBLE_EQ(*r.last_frame, 3.0);
  EXPECT_DOUBLE_EQ(*r.last_ball, 3.0);
  // nothing new: the reading stays, without a new frame
  clock.advance(0.02);
  sensor.update();
  EXPECT_FALSE(sensor.reading().new_frame);
  EXPECT_DOUBLE_EQ(*sensor.reading().last_frame, 3.0);
}

TEST(PolledBallSensor, HasNoFrameTimeBeforeTheFirstFrame) {
  ManualClock clock;
  MemoryFrameSource source({});
  BallLocator locator(detector(3), simple_calibration());
  PolledBallSensor sensor(source, locator, clock);
  sensor.update();
  EXPECT_FALSE(sensor.reading().last_frame);
  EXPECT_FALSE(sensor.reading().ball);
}

TEST(CameraThread, DeliversWhatItsThreadLocated) {
  SteadyClock clock;
  MemoryFrameSource source(frames_with_ball_last(3));
  BallLocator locator(detector(3), simple_calibration());
  CameraThread sensor(source, locator, clock);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  do {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    sensor.update();
  } while (sensor.reading().frames < 4 && std::chrono::steady_clock::now() < deadline);
  EXPECT_EQ(sensor.reading().frames, 4);
  ASSERT_TRUE(sensor.reading().ball);
  EXPECT_NEAR(sensor.reading().ball->table.x, 0.1, 0.001);
}

}  // namespace
}  // namespace kicker
