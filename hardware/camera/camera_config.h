// CameraConfig: the under-table camera (configs/camera.json): the frame
// source, the ball detector's parameters, the lens intrinsics and the
// calibration marks. Loaded and validated; errors throw ConfigError naming
// the file and the key. Pixel quantities are for the configured image size.
#pragma once

#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "kicker/env/world/geometry.h"

namespace kicker {

enum class SourceKind { Device, Video, Images, Sim };
const char* source_kind_name(SourceKind k);  // "device", "video", "images", "sim"

struct FrameSourceConfig {
  SourceKind kind = SourceKind::Device;
  std::string device;          // V4L2 device (/dev/video0) or its index ("0")
  std::filesystem::path path;  // video file, image folder or printf pattern
  int width = 384, height = 288;
  double fps = 50;             // frames per second (timestamps of images)
  double read_timeout = 0.1;   // s: longest wait for one frame
  double stall_timeout = 0.2;  // s: no frame for this long = stalled camera
};

enum class DetectorChannel { Gray, MinRgb, Yellow };
enum class BackgroundMode { Median, Mean, Fixed };

struct DetectorConfig {
  DetectorChannel channel = DetectorChannel::Yellow;
  struct Background {
    BackgroundMode mode = BackgroundMode::Median;
    int frames = 9;              // learning frames (median, mean)
    std::filesystem::path file;  // the image of the empty table (fixed)
  } background;
  int blur = 3;                  // Gaussian kernel on the difference image (0 = none; odd)
  double threshold = 8;          // levels of the channel above the background
  int close = 3;                 // morphological closing of the mask (0 = none; odd): rejoins a ball
                                 // that an edge behind it cut in two
  // px²: the area of the disc with the blob's contrast-weighted second
  // moments (BallCandidate::disc_area)
  double min_area = 30, max_area = 220;
  double expected_area = 75;     // px²: a ball seen whole
  double max_aspect = 1.8;       // principal-axis ratio
  double min_fill = 0.6;         // area / area of the moment ellipse
  double contrast_full = 30;     // mean difference for full contrast confidence
  double min_confidence = 0.15;  // weaker candidates are not reported
  bool reject_border = true;     // blobs touching the image border (biased centroid)
};

struct IntrinsicsConfig {
  bool enabled = false;
  std::array<double, 4> camera_matrix{};  // fx, fy, cx, cy (px)
  std::array<double, 5> distortion{};     // k1, k2, p1, p2, k3
};

struct CalibrationMark {
  std::string name;
  Vec2 table;  // m, table frame
};

struct CalibrationConfig {
  std::filesystem::path file;          // the saved homography
  double max_rms = 0.004;              // m
  std::vector<CalibrationMark> marks;  // in order "1", "2", ...
};

struct CameraConfig {
  FrameSourceConfig source;
  DetectorConfig detector;
  IntrinsicsConfig intrinsics;
  CalibrationConfig calibration;

  static CameraConfig load(const std::filesystem::path& file);
};

}  // namespace kicker
