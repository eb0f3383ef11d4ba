#include "kicker/hardware/camera/camera_config.h"

#include <string>

#include "kicker/env/world/json_config.h"

namespace kicker {

const char* source_kind_name(SourceKind k) {
  switch (k) {
    case SourceKind::Device: return "device";
    case SourceKind::Video: return "video";
    case SourceKind::Images: return "images";
    case SourceKind::Sim: return "sim";
  }
  return "?";
}

namespace {

SourceKind source_kind(const JsonConfig::Node& n) {
  std::string s = n.string("kind");
  for (SourceKind k : {SourceKind::Device, SourceKind::Video, SourceKind::Images, SourceKind::Sim})
    if (s == source_kind_name(k)) return k;
  n.fail("kind", "'" + s + "' is not one of device, video, images, sim");
}

FrameSourceConfig load_source(const JsonConfig::Node& n) {
  FrameSourceConfig c;
  c.kind = source_kind(n);
  c.device = n.string("device");
  c.path = n.file_path("path");
  c.width = n.integer("width", 16, 8192);
  c.height = n.integer("height", 16, 8192);
  c.fps = n.number("fps", 1, 1000);
  c.read_timeout = n.number("read_timeout", 0.001, 10);
  c.stall_timeout = n.number("stall_timeout", 0.001, 60);
  return c;
}

DetectorConfig load_detector(const JsonConfig::Node& n) {
  DetectorConfig c;
  std::string ch = n.string("channel");
  if (ch == "gray") c.channel = DetectorChannel::Gray;
  else if (ch == "min_rgb") c.channel = DetectorChannel::MinRgb;
  else if (ch == "yellow") c.channel = DetectorChannel::Yellow;
  else n.fail("channel", "'" + ch + "' is not one of gray, min_rgb, yellow");

  JsonConfig::Node b = n.at("background");
  std::string mode = b.string("mode");
  if (mode == "median") c.background.mode = BackgroundMode::Median;
  else if (mode == "mean") c.background.mode = BackgroundMode::Mean;
  else if (mode == "fixed") c.background.mode = BackgroundMode::Fixed;
  else b.fail("mode", "'" + mode + "' is not one of median, mean, fixed");
  if (c.background.mode == BackgroundMode::Fixed) c.background.file = b.file_path("file");
  else c.background.frames = b.integer("frames", 1, 255);

  c.blur = n.integer("blur", 0, 15);
  if (c.blur != 0 && c.blur % 2 == 0) n.fail("blur", "must be 0 or odd");
  c.threshold = n.number("threshold", 1, 254);
  c.close = n.integer("close", 0, 15);
  if (c.close != 0 && c.close % 2 == 0) n.fail("close", "must be 0 or odd");
  c.min_area = n.number("min_area", 1, 1e6);
  c.max_area = n.number("max_area", 1, 1e6);
  if (c.max_area < c.min_area) n.fail("max_area", "is below min_area");
  c.expected_area = n.number("expected_area", c.min_area, c.max_area);
  c.max_aspect = n.number("max_aspect", 1, 100);
  c.min_fill = n.number("min_fill", 0, 1);
  c.contrast_full = n.number("contrast_full", 1, 255);
  c.min_confidence = n.number("min_confidence", 0, 1);
  c.reject_border = n.boolean("reject_border");
  return c;
}

IntrinsicsConfig load_intrinsics(const JsonConfig::Node& n) {
  IntrinsicsConfig c;
  c.enabled = n.boolean("enabled");
  c.camera_matrix = n.numbers<4>("camera_matrix", -1e6, 1e6);
  if (!(c.camera_matrix[0] > 0 && c.camera_matrix[1] > 0))
    n.fail("camera_matrix", "focal lengths fx, fy must be positive");
  c.distortion = n.numbers<5>("distortion", -100, 100);
  return c;
}

CalibrationConfig load_calibration(const JsonConfig::Node& n) {
  CalibrationConfig c;
  c.file = n.file_path("file");
  c.max_rms = n.positive("max_rms");
  JsonConfig::Node marks = n.at("marks");
  // marks are named "1", "2", ... in order; a gap leaves the rest unread,
  // which finish() reports
  for (int i = 1; marks.has(std::to_string(i)); ++i) {
    auto p = marks.numbers<2>(std::to_string(i), -10, 10);
    c.marks.push_back({std::to_string(i), {p[0], p[1]}});
  }
  if (c.marks.size() < 4) marks.fail("", "at least 4 marks (\"1\" ... \"4\") are needed for a homography");
  return c;
}

}  // namespace

CameraConfig CameraConfig::load(const std::filesystem::path& file) {
  JsonConfig doc = JsonConfig::load(file);
  JsonConfig::Node root = doc.root();
  CameraConfig c;
  c.source = load_source(root.at("source"));
  c.detector = load_detector(root.at("detector"));
  c.intrinsics = load_intrinsics(root.at("intrinsics"));
  c.calibration = load_calibration(root.at("calibration"));
  doc.finish();
  return c;
}

}  // namespace kicker
