#include "kicker/hardware/camera/frame_source.h"

#include <stdexcept>
#include <string>

#include <opencv2/imgproc.hpp>

namespace kicker {

cv::Mat to_bgr(const cv::Mat& image) {
  if (image.depth() != CV_8U)
    throw std::invalid_argument("to_bgr: expected an 8-bit image, got depth " + std::to_string(image.depth()));
  cv::Mat out;
  switch (image.channels()) {
    case 3: return image;
    case 1: cv::cvtColor(image, out, cv::COLOR_GRAY2BGR); return out;
    case 4: cv::cvtColor(image, out, cv::COLOR_BGRA2BGR); return out;
    default:
      throw std::invalid_argument("to_bgr: unsupported channel count " + std::to_string(image.channels()));
  }
}

}  // namespace kicker
