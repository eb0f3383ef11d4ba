// SimFrameSource: frames of the simulated under-table camera are 384 × 288
// BGR with the simulation's time, and the ball appears where the pinhole
// model of the "below" camera puts it; a calibration run renders the empty
// table and then the ball on each mark.
#include "kicker/hardware/camera/sim_frame_source.h"

#include <gtest/gtest.h>

#include <cmath>

#include "camera_test_util.h"
#include "kicker/hardware/camera/ball_detector.h"
#include "sim_detection.h"

namespace kicker {
namespace {

TEST(SimFrameSource, RendersTheBelowCameraWithTheSimulationTime) {
  SimTable sim(test::sim_detection_config());
  sim.reset(1);
  SimFrameSource camera(sim);
  auto a = camera.next();
  ASSERT_TRUE(a);
  EXPECT_EQ(a->image.cols, 384);
  EXPECT_EQ(a->image.rows, 288);
  EXPECT_EQ(a->image.type(), CV_8UC3);
  EXPECT_DOUBLE_EQ(a->time, sim.time());
  sim.write(RodCommands{});
  auto b = camera.next();
  EXPECT_EQ(b->index, 1);
  EXPECT_NEAR(b->time - a->time, 0.02, 1e-9);
  EXPECT_FALSE(camera.ended());
}

TEST(SimFrameSource, TheBallIsWhereThePinholeModelOfTheCameraPutsIt) {
  SimTable sim(test::sim_detection_config());
  sim.reset(1);
  const TableConfig& t = sim.table();
  SimFrameSource camera(sim);
  CameraConfig c = test::project_camera_config();
  BallDetector d(c.detector);
  sim.place_ball({0, 0, 10.0});
  d.background().set_fixed(camera.next()->image);
  // the below camera: at distance D under the surface looking up, fovy 58.14°
  // over the image height, image x along table x, image y along table +y.
  // The ball's shading (lit from below, a highlight off its centre) moves
  // the centroid by up to about 1 px (3 mm) outwards at the ends of the
  // field; the calibration takes that up, so 1.5 px is the tolerance here
  const double f = 0.5 * t.cameras.below_height / std::tan(58.1378 / 2 * CV_PI / 180);
  const double depth = t.cameras.below_distance + t.ball.radius;
  for (Vec2 p : {Vec2{0.15, 0.0}, Vec2{-0.3, 0.2}, Vec2{0.45, -0.25}}) {
    sim.place_ball({p.x, p.y, t.ball.radius});
    auto r = d.detect(camera.next()->image);
    ASSERT_TRUE(r) << p.x << ", " << p.y;
    EXPECT_NEAR(r->pixel.x, (t.cameras.below_width - 1) / 2.0 + f * p.x / depth, 1.5) << p.x;
    EXPECT_NEAR(r->pixel.y, (t.cameras.below_height - 1) / 2.0 + f * p.y / depth, 1.5) << p.y;
  }
}

TEST(SimFrameSource, RendersACalibrationRun) {
  SimTable sim(test::sim_detection_config());
  sim.reset(1);
  CameraConfig c = test::project_camera_config();
  std::vector<cv::Mat> run = render_calibration_frames(sim, c, 2);
  ASSERT_EQ(run.size(), 2 + c.calibration.marks.size());
  EXPECT_EQ(cv::norm(run[0], run[1], cv::NORM_INF), 0) << "the empty table, twice";
  EXPECT_GT(cv::norm(run[0], run[2], cv::NORM_L1), 1000) << "the ball on mark 1";
  EXPECT_NEAR(sim.ball().position.x, c.calibration.marks.back().table.x, 1e-9);
}

}  // namespace
}  // namespace kicker
