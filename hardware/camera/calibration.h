// Calibration: the camera-to-table mapping. Image pixels are first undistorted
// (cv::undistortPoints, when the camera's intrinsics are enabled), then mapped
// by a homography to the table frame (m, SPEC §1), in the plane of the
// ball's centre: the marks are ball positions, so the ball's height above
// the surface needs no parallax correction. Computed from ≥ 4 marks with
// cv::findHomography; saved atomically as JSON; loading validates it.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/core/matx.hpp>
#include <opencv2/core/types.hpp>

#include "kicker/env/world/geometry.h"
#include "kicker/hardware/camera/camera_config.h"

namespace kicker {

// bad calibration input: too few marks, degenerate (collinear, repeated)
// marks, or a residual above the accepted one
class CalibrationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// one mark: where it is on the table and where the camera saw it
struct MarkObservation {
  std::string name;
  Vec2 table;          // m
  cv::Point2d pixel;   // px, as detected (distorted)
};

struct Calibration {
  cv::Matx33d homography = cv::Matx33d::eye();  // undistorted px → table m
  IntrinsicsConfig intrinsics;                  // copied from camera.json
  int width = 0, height = 0;                    // image size it holds for
  double rms = 0, max_error = 0;                // residual over the marks (m)
  std::vector<MarkObservation> marks;

  // table position of a pixel (undistorted first when intrinsics are enabled)
  Vec2 to_table(const cv::Point2d& pixel) const;
  std::vector<Vec2> to_table(const std::vector<cv::Point2d>& pixels) const;
  // the undistorted pixel of a table position (inverse homography; no
  // re-distortion: for drawing and tests)
  cv::Point2d to_undistorted_pixel(const Vec2& table) const;

  // saves as JSON through write_file_atomic (creates the folder)
  void save(const std::filesystem::path& file) const;
  // loads and validates (keys, finite invertible homography, marks); throws
  // ConfigError naming the file and key
  static Calibration load(const std::filesystem::path& file);
};

// the homography from ≥ 4 marks (least squares over all of them); throws
// CalibrationError for too few, repeated or collinear marks, or when the
// residual exceeds max_rms (m)
Calibration compute_calibration(const std::vector<MarkObservation>& marks, const IntrinsicsConfig& intrinsics,
                                int width, int height, double max_rms);

}  // namespace kicker
