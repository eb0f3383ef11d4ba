// CameraConfig: the project's configs/camera.json loads; bad values throw
// ConfigError naming the file and the key.
#include "kicker/hardware/camera/camera_config.h"

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "camera_test_util.h"
#include "kicker/env/world/config_error.h"

namespace kicker {
namespace {

nlohmann::json project_json() {
  std::ifstream in(KICKER_SOURCE_DIR "/configs/camera.json");
  return nlohmann::json::parse(in);
}

std::string error_of(const nlohmann::json& j) {
  test::ScratchDir dir;
  std::ofstream(dir / "camera.json") << j.dump(2);
  try {
    CameraConfig::load(dir / "camera.json");
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("camera.json"), std::string::npos) << e.what();
    return e.what();
  }
  return "";
}

TEST(CameraConfig, LoadsTheProjectConfig) {
  CameraConfig c = test::project_camera_config();
  EXPECT_EQ(c.source.kind, SourceKind::Device);
  EXPECT_EQ(c.source.width, 384);
  EXPECT_EQ(c.source.height, 288);
  EXPECT_DOUBLE_EQ(c.source.fps, 50);
  EXPECT_LT(c.source.read_timeout, c.source.stall_timeout);
  EXPECT_EQ(c.detector.channel, DetectorChannel::Yellow);
  EXPECT_GE(c.calibration.marks.size(), 4u);
  EXPECT_EQ(c.calibration.marks.front().name, "1");
  EXPECT_EQ(c.calibration.file.filename(), "camera_calibration.json");
  EXPECT_FALSE(c.intrinsics.enabled);
}

TEST(CameraConfig, NamesTheKeyOfABadValue) {
  nlohmann::json j = project_json();
  j["detector"]["channel"] = "purple";
  EXPECT_NE(error_of(j).find("detector.channel"), std::string::npos);
  j = project_json();
  j["detector"]["blur"] = 4;
  EXPECT_NE(error_of(j).find("detector.blur"), std::string::npos);
  j = project_json();
  j["detector"]["close"] = 2;
  EXPECT_NE(error_of(j).find("detector.close"), std::string::npos);
  j = project_json();
  j["detector"]["max_area"] = 10;
  EXPECT_NE(error_of(j).find("detector.max_area"), std::string::npos);
  j = project_json();
  j["source"]["kind"] = "webcam";
  EXPECT_NE(error_of(j).find("source.kind"), std::string::npos);
  j = project_json();
  j["intrinsics"]["distortion"] = {0, 0, 0};
  EXPECT_NE(error_of(j).find("intrinsics.distortion"), std::string::npos);
}

TEST(CameraConfig, NeedsFourMarksAndRejectsAGapInTheirNumbers) {
  nlohmann::json j = project_json();
  j["calibration"]["marks"] = {{"1", {0, 0}}, {"2", {0.1, 0}}, {"3", {0, 0.1}}};
  EXPECT_NE(error_of(j).find("calibration.marks"), std::string::npos);
  j = project_json();
  j["calibration"]["marks"]["14"] = {0.3, 0.3};  // no 13
  EXPECT_NE(error_of(j).find("calibration.marks.14"), std::string::npos) << error_of(j);
}

TEST(CameraConfig, AFixedBackgroundNeedsItsFile) {
  nlohmann::json j = project_json();
  j["detector"]["background"] = {{"mode", "fixed"}};
  EXPECT_NE(error_of(j).find("detector.background.file"), std::string::npos);
  j["detector"]["background"] = {{"mode", "fixed"}, {"file", "empty_table.png"}};
  test::ScratchDir dir;
  std::ofstream(dir / "camera.json") << j.dump(2);
  CameraConfig c = CameraConfig::load(dir / "camera.json");
  EXPECT_EQ(c.detector.background.mode, BackgroundMode::Fixed);
  EXPECT_EQ(c.detector.background.file, dir / "empty_table.png");
}

}  // namespace
}  // namespace kicker
