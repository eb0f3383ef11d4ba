// Calibrating from frames of the ball on each mark: the homography comes
// out of synthetic frames drawn through a known camera; a frame without the
// ball, or with two, names its mark; `kicker calibrate` end to end on PNGs.
#include "kicker/hardware/camera/calibrate.h"

#include <gtest/gtest.h>

#include <sstream>

#include <opencv2/imgcodecs.hpp>

#include "camera_test_util.h"

namespace kicker {
namespace {

// where a table position appears in the synthetic camera (≈ 300 px/m)
cv::Point2d pixel_of(const Vec2& t) {
  const cv::Matx33d h(298, 3, 191.5, -2, 301, 143.5, 0.01, -0.02, 1);
  cv::Vec3d q = h * cv::Vec3d(t.x, t.y, 1);
  return {q[0] / q[2], q[1] / q[2]};
}

// the empty table, then the ball on each mark of the config
std::vector<cv::Mat> calibration_run(const CameraConfig& c) {
  std::vector<cv::Mat> frames(static_cast<std::size_t>(c.detector.background.frames), test::synthetic_table());
  for (const CalibrationMark& m : c.calibration.marks) {
    cv::Mat f = test::synthetic_table();
    test::draw_ball(f, pixel_of(m.table), 5.25);
    frames.push_back(f);
  }
  return frames;
}

TEST(Calibrate, RecoversTheCameraFromFramesOfTheBallOnEachMark) {
  CameraConfig c = test::project_camera_config();
  test::MatSource frames(calibration_run(c));
  std::vector<std::string> prompts;
  Calibration cal = calibrate_from_frames(frames, c, [&](const std::string& step, const CalibrationMark*) {
    prompts.push_back(step);
  });
  EXPECT_EQ(prompts.size(), c.calibration.marks.size() + 1);
  EXPECT_EQ(prompts.front(), "empty");
  EXPECT_EQ(cal.width, 384);
  EXPECT_EQ(cal.marks.size(), c.calibration.marks.size());
  EXPECT_LT(cal.rms, 0.0005);
  for (Vec2 t : {Vec2{0.0, 0.0}, Vec2{0.55, 0.3}, Vec2{-0.3, -0.2}}) {
    Vec2 p = cal.to_table(pixel_of(t));
    EXPECT_NEAR(p.x, t.x, 0.001);
    EXPECT_NEAR(p.y, t.y, 0.001);
  }
}

TEST(Calibrate, AFrameWithoutTheBallNamesItsMark) {
  CameraConfig c = test::project_camera_config();
  std::vector<cv::Mat> run = calibration_run(c);
  const std::size_t third = static_cast<std::size_t>(c.detector.background.frames) + 2;
  run[third] = test::synthetic_table();
  test::MatSource frames(run);
  try {
    calibrate_from_frames(frames, c);
    FAIL();
  } catch (const CalibrationError& e) {
    EXPECT_NE(std::string(e.what()).find("mark 3"), std::string::npos) << e.what();
  }
}

TEST(Calibrate, TwoBallsInAMarkFrameAreRefused) {
  CameraConfig c = test::project_camera_config();
  std::vector<cv::Mat> run = calibration_run(c);
  test::draw_ball(run.back(), {40, 40}, 5.25);
  test::MatSource frames(run);
  try {
    calibrate_from_frames(frames, c);
    FAIL();
  } catch (const CalibrationError& e) {
    EXPECT_NE(std::string(e.what()).find("mark " + c.calibration.marks.back().name), std::string::npos) << e.what();
  }
}

TEST(Calibrate, TooFewFramesIsAnError) {
  CameraConfig c = test::project_camera_config();
  std::vector<cv::Mat> run = calibration_run(c);
  run.pop_back();
  test::MatSource frames(run);
  EXPECT_THROW(calibrate_from_frames(frames, c), CalibrationError);
}

int run_main(std::vector<std::string> args, std::string* out_text = nullptr) {
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  std::ostringstream out, err;
  int rc = calibrate_main(static_cast<int>(argv.size()), argv.data(), out, err);
  if (out_text) *out_text = out.str() + err.str();
  return rc;
}

TEST(CalibrateMain, CalibratesFromRecordedPngsAndSavesALoadableFile) {
  test::ScratchDir dir;
  CameraConfig c = test::project_camera_config();
  std::vector<cv::Mat> run = calibration_run(c);
  std::filesystem::create_directories(dir / "frames");
  for (std::size_t i = 0; i < run.size(); ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "%04zu.png", i);
    cv::imwrite((dir / "frames" / name).string(), run[i]);
  }
  std::string text;
  int rc = run_main({"--config", KICKER_SOURCE_DIR "/configs/camera.json", "--frames",
                     (dir / "frames" / "%04d.png").string(), "--out", (dir / "cal.json").string()},
                    &text);
  ASSERT_EQ(rc, 0) << text;
  EXPECT_NE(text.find("rms"), std::string::npos);
  Calibration cal = Calibration::load(dir / "cal.json");
  Vec2 p = cal.to_table(pixel_of({0.2, -0.1}));
  EXPECT_NEAR(p.x, 0.2, 0.001);
  EXPECT_NEAR(p.y, -0.1, 0.001);
}

TEST(CalibrateMain, ReportsFailuresAndBadUsageByExitCode) {
  test::ScratchDir dir;
  std::string text;
  EXPECT_EQ(run_main({"--help"}, &text), 0);
  EXPECT_NE(text.find("--frames"), std::string::npos);
  EXPECT_EQ(run_main({"--colour", "red"}, &text), 2);
  EXPECT_EQ(run_main({"--frames", "a", "--video", "b"}, &text), 2);
  // frames of an empty table: no ball on mark 1
  for (int i = 0; i < 30; ++i) cv::imwrite((dir / (std::to_string(100 + i) + ".png")).string(), test::synthetic_table());
  EXPECT_EQ(run_main({"--config", KICKER_SOURCE_DIR "/configs/camera.json", "--frames", dir.path().string(), "--out",
                      (dir / "cal.json").string()},
                     &text),
            1);
  EXPECT_NE(text.find("mark 1"), std::string::npos) << text;
  EXPECT_FALSE(std::filesystem::exists(dir / "cal.json"));
}

}  // namespace
}  // namespace kicker
