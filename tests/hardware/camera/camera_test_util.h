// Shared helpers of the camera tests: a scratch folder, the project's
// camera config, and synthetic images
// (a dark table with bright discs).
#pragma once

#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "kicker/hardware/camera/camera_config.h"
#include "kicker/hardware/camera/memory_frame_source.h"

namespace kicker::test {

// a folder under the temp directory, removed at the end of the scope
class ScratchDir {
 public:
  ScratchDir() {
    static std::atomic<int> counter{0};
    path_ = std::filesystem::temp_directory_path() /
            ("kicker_camera_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() { std::filesystem::remove_all(path_); }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

using MatSource = MemoryFrameSource;

inline CameraConfig project_camera_config() {
  return CameraConfig::load(KICKER_SOURCE_DIR "/configs/camera.json");
}

// the empty table of the synthetic tests: dark green, 384 × 288
inline cv::Mat synthetic_table(int width = 384, int height = 288) {
  return cv::Mat(height, width, CV_8UC3, cv::Scalar(40, 70, 30));
}

// a bright disc of radius r (px) centred at (x, y), drawn with sub-pixel
// precision (anti-aliased, 8 fractional bits)
inline void draw_ball(cv::Mat& image, cv::Point2d centre, double r, cv::Scalar colour = {205, 240, 250}) {
  const int shift = 8;
  const double s = 1 << shift;
  cv::circle(image, cv::Point(cvRound(centre.x * s), cvRound(centre.y * s)), cvRound(r * s), colour, cv::FILLED,
             cv::LINE_AA, shift);
}

}  // namespace kicker::test
