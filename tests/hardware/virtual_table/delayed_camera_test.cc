// DelayedCamera: rendered frames are held back `latency` periods, stamped
// with the sim time they show, indexed in delivery order; next() gives the
// newest frame not yet taken, or nothing; reset() drops what is held.
#include "kicker/hardware/virtual_table/delayed_camera.h"

#include <gtest/gtest.h>

#include "virtual_table_test_util.h"

namespace kicker {
namespace {

constexpr int kW = 96, kH = 72;  // small frames: fast rendering

SimConfig sim_config() { return test::shipped_virtual_table().env.sim; }

TEST(DelayedCamera, AFrameComesOutLatencyPeriodsAfterItWasRenderedWithItsSimTime) {
  SimTable sim(sim_config());
  sim.reset(1);
  DelayedCamera cam(sim, kW, kH, 1, 0.0);
  cam.reset(1);
  const double t0 = sim.time();
  cam.capture();
  EXPECT_FALSE(cam.next());  // still delayed
  sim.write(RodCommands{});
  cam.capture();
  std::optional<Frame> f = cam.next();
  ASSERT_TRUE(f);
  EXPECT_EQ(f->time, t0);
  EXPECT_EQ(f->index, 0);
  EXPECT_EQ(f->image.cols, kW);
  EXPECT_EQ(f->image.rows, kH);
  EXPECT_FALSE(cam.next());  // taken
}

TEST(DelayedCamera, NextGivesTheNewestUntakenFrameAndIndexesInDeliveryOrder) {
  SimTable sim(sim_config());
  sim.reset(1);
  DelayedCamera cam(sim, kW, kH, 0, 0.0);
  cam.reset(1);
  std::vector<double> times;
  for (int i = 0; i < 3; ++i) {
    sim.write(RodCommands{});
    times.push_back(sim.time());
    cam.capture();
  }
  std::optional<Frame> f = cam.next();
  ASSERT_TRUE(f);
  EXPECT_EQ(f->time, times.back());  // the older two were never taken
  EXPECT_EQ(f->index, 0);
  sim.write(RodCommands{});
  cam.capture();
  EXPECT_EQ(cam.next()->index, 1);
  EXPECT_EQ(cam.rendered(), 4);
}

TEST(DelayedCamera, ResetAndSkipDropWhatIsHeld) {
  SimTable sim(sim_config());
  sim.reset(1);
  DelayedCamera cam(sim, kW, kH, 1, 0.0);
  cam.capture();
  cam.capture();
  cam.reset(2);
  EXPECT_FALSE(cam.next());
  cam.capture();
  cam.capture();
  cam.skip();
  EXPECT_FALSE(cam.next());
}

TEST(DelayedCamera, PixelNoiseIsAddedAndSeededByReset) {
  SimTable sim(sim_config());
  sim.reset(1);
  DelayedCamera clean(sim, kW, kH, 0, 0.0), noisy(sim, kW, kH, 0, 2.0);
  auto take = [](DelayedCamera& c, std::uint64_t seed) {
    c.reset(seed);
    c.capture();
    return c.next()->image;
  };
  const cv::Mat a = take(clean, 1), b = take(noisy, 1), c = take(noisy, 1), d = take(noisy, 2);
  EXPECT_GT(cv::norm(a, b, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(b, c, cv::NORM_INF), 0.0);
  EXPECT_GT(cv::norm(c, d, cv::NORM_INF), 0.0);
}

}  // namespace
}  // namespace kicker
