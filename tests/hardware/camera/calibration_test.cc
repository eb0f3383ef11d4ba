// Calibration: the homography round trip through known points, with and
// without lens distortion; degenerate input rejected with a clear error;
// saving and loading (validated).
#include "kicker/hardware/camera/calibration.h"

#include <gtest/gtest.h>

#include <fstream>

#include <opencv2/calib3d.hpp>

#include "camera_test_util.h"
#include "kicker/env/world/config_error.h"

namespace kicker {
namespace {

// a camera like the simulated one: 300 px/m, image y along table +y, a
// slight perspective tilt
const cv::Matx33d kTableToPixel(300, 4, 191.5, -3, 302, 143.5, 0.02, -0.03, 1);

cv::Point2d pixel_of(const Vec2& t) {
  cv::Vec3d q = kTableToPixel * cv::Vec3d(t.x, t.y, 1);
  return {q[0] / q[2], q[1] / q[2]};
}

std::vector<MarkObservation> grid_marks() {
  std::vector<MarkObservation> m;
  int i = 1;
  for (double x : {-0.45, -0.15, 0.15, 0.45})
    for (double y : {-0.25, 0.0, 0.25}) {
      Vec2 t{x, y};
      m.push_back({std::to_string(i++), t, pixel_of(t)});
    }
  return m;
}

std::string calibration_error_of(const std::vector<MarkObservation>& m, double max_rms = 0.004) {
  try {
    compute_calibration(m, IntrinsicsConfig{}, 384, 288, max_rms);
  } catch (const CalibrationError& e) {
    return e.what();
  }
  return "";
}

TEST(Calibration, MapsKnownPointsBackToTheTable) {
  Calibration c = compute_calibration(grid_marks(), IntrinsicsConfig{}, 384, 288, 0.004);
  EXPECT_LT(c.rms, 1e-7);
  // points that were not marks
  for (Vec2 t : {Vec2{0.0, 0.0}, Vec2{-0.58, 0.33}, Vec2{0.51, -0.29}, Vec2{0.2, 0.1}}) {
    Vec2 p = c.to_table(pixel_of(t));
    EXPECT_NEAR(p.x, t.x, 1e-7);
    EXPECT_NEAR(p.y, t.y, 1e-7);
    cv::Point2d q = c.to_undistorted_pixel(t);
    EXPECT_NEAR(q.x, pixel_of(t).x, 1e-5);
    EXPECT_NEAR(q.y, pixel_of(t).y, 1e-5);
  }
}

TEST(Calibration, UndistortsThroughTheIntrinsicsFirst) {
  IntrinsicsConfig in;
  in.enabled = true;
  in.camera_matrix = {260, 262, 190, 145};
  in.distortion = {-0.25, 0.08, 0.001, -0.0005, 0};
  const cv::Matx33d K(260, 0, 190, 0, 262, 145, 0, 0, 1);
  // distort the ideal pixels of the marks with the lens model
  auto distort = [&](cv::Point2d ideal) {
    cv::Vec3d n = K.inv() * cv::Vec3d(ideal.x, ideal.y, 1);
    std::vector<cv::Point3d> obj{{n[0], n[1], 1}};
    std::vector<cv::Point2d> out;
    cv::projectPoints(obj, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), K,
                      std::vector<double>(in.distortion.begin(), in.distortion.end()), out);
    return out[0];
  };
  std::vector<MarkObservation> m = grid_marks();
  for (MarkObservation& o : m) o.pixel = distort(o.pixel);
  Calibration c = compute_calibration(m, in, 384, 288, 0.004);
  EXPECT_LT(c.rms, 1e-5);
  Vec2 t{0.55, -0.31};  // near a corner, where distortion is largest
  Vec2 p = c.to_table(distort(pixel_of(t)));
  EXPECT_NEAR(p.x, t.x, 1e-4);
  EXPECT_NEAR(p.y, t.y, 1e-4);
  // ignoring the distortion would be off by millimetres there
  IntrinsicsConfig none;
  std::vector<MarkObservation> raw = m;
  Calibration naive = compute_calibration(raw, none, 384, 288, 0.05);
  Vec2 q = naive.to_table(distort(pixel_of(t)));
  EXPECT_GT(std::hypot(q.x - t.x, q.y - t.y), 0.002);
}

TEST(Calibration, RejectsTooFewMarks) {
  std::vector<MarkObservation> m = grid_marks();
  m.resize(3);
  EXPECT_NE(calibration_error_of(m).find("at least 4"), std::string::npos) << calibration_error_of(m);
}

TEST(Calibration, RejectsCollinearMarks) {
  std::vector<MarkObservation> m;
  for (int i = 0; i < 6; ++i) {
    Vec2 t{-0.5 + 0.2 * i, 0.1};
    m.push_back({std::to_string(i + 1), t, pixel_of(t)});
  }
  EXPECT_NE(calibration_error_of(m).find("collinear"), std::string::npos) << calibration_error_of(m);
  // three on a line plus one off it is still degenerate for a homography
  std::vector<MarkObservation> three = {m[0], m[1], m[2], {"9", {0.0, 0.3}, pixel_of({0.0, 0.3})}};
  EXPECT_NE(calibration_error_of(three).find("collinear"), std::string::npos);
}

TEST(Calibration, RejectsRepeatedMarks) {
  std::vector<MarkObservation> m = grid_marks();
  m[4].table = m[3].table;
  EXPECT_NE(calibration_error_of(m).find("same table position"), std::string::npos);
  m = grid_marks();
  m[4].pixel = m[3].pixel;
  EXPECT_NE(calibration_error_of(m).find("same pixel"), std::string::npos);
}

TEST(Calibration, RejectsAMarkSeenInTheWrongPlace) {
  std::vector<MarkObservation> m = grid_marks();
  m[5].pixel.x += 15;  // 5 cm off
  std::string e = calibration_error_of(m);
  EXPECT_NE(e.find("residual"), std::string::npos) << e;
}

TEST(Calibration, SavesAndLoadsTheSameMapping) {
  test::ScratchDir dir;
  Calibration c = compute_calibration(grid_marks(), IntrinsicsConfig{}, 384, 288, 0.004);
  c.save(dir / "sub/cal.json");
  Calibration l = Calibration::load(dir / "sub/cal.json");
  EXPECT_EQ(l.width, 384);
  EXPECT_EQ(l.height, 288);
  ASSERT_EQ(l.marks.size(), 12u);
  EXPECT_EQ(l.marks[11].name, "12");
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k) EXPECT_DOUBLE_EQ(l.homography(r, k), c.homography(r, k));
  EXPECT_FALSE(std::filesystem::exists(dir / "sub/cal.json.tmp"));
}

TEST(Calibration, LoadingRejectsADamagedFileNamingTheKey) {
  test::ScratchDir dir;
  Calibration c = compute_calibration(grid_marks(), IntrinsicsConfig{}, 384, 288, 0.004);
  c.homography(0, 2) += 0.01;  // shifted by 1 cm: no longer maps the marks
  c.save(dir / "cal.json");
  try {
    Calibration::load(dir / "cal.json");
    FAIL() << "a homography that misses its marks was accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("marks.1"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("cal.json"), std::string::npos) << e.what();
  }
  std::ofstream(dir / "bad.json") << R"({"width": 384, "height": 288})";
  try {
    Calibration::load(dir / "bad.json");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("homography"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace kicker
