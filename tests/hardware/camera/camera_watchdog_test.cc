// CameraWatchdog: a camera that sends no frame for longer than the stall
// timeout is reported stalled, by the pure rule and by the watchdog's own
// thread (once per stall), and a frame ends the stall.
#include "kicker/hardware/camera/camera_watchdog.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

namespace kicker {
namespace {

TEST(CameraWatchdog, StalledOnlyAfterTheTimeoutWithoutFrames) {
  CameraWatchdog w(0.2);
  w.feed(10.0);
  EXPECT_FALSE(w.check(10.1));
  EXPECT_FALSE(w.check(10.2));
  EXPECT_TRUE(w.check(10.21));
  EXPECT_NEAR(w.silence(10.5), 0.5, 1e-12);
  w.feed(10.5);  // a frame
  EXPECT_FALSE(w.check(10.6));
}

TEST(CameraWatchdog, ItsThreadReportsAStallOnceAndClearsOnAFrame) {
  CameraWatchdog w(0.25);  // generous: the test machine is shared
  std::atomic<int> calls{0};
  std::atomic<double> silence{0};
  w.start([&](double s) {
    ++calls;
    silence = s;
  }, 0.005);
  // frames every 10 ms: no stall
  for (int i = 0; i < 10; ++i) {
    w.feed_now();
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_EQ(calls.load(), 0);
  EXPECT_FALSE(w.stalled());
  // the camera stops (a read blocked in the driver looks the same)
  std::this_thread::sleep_for(std::chrono::milliseconds(700));
  EXPECT_TRUE(w.stalled());
  EXPECT_EQ(calls.load(), 1) << "a stall is reported once, not every check";
  EXPECT_GT(silence.load(), 0.25);
  // frames again: the stall ends; a second silence is a second stall
  w.feed_now();
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  for (int i = 0; i < 5 && w.stalled(); ++i) {
    w.feed_now();
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_FALSE(w.stalled());
  std::this_thread::sleep_for(std::chrono::milliseconds(700));
  EXPECT_EQ(w.stalls(), 2);
  w.stop();
}

TEST(CameraWatchdog, RejectsANonPositiveTimeout) {
  EXPECT_THROW(CameraWatchdog(0.0), std::invalid_argument);
}

}  // namespace
}  // namespace kicker
