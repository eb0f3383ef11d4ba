// FrameSource: where the camera's frames come from (a V4L2 device, a video
// file, an image sequence, the simulator). One call, one frame: next() waits
// at most the source's read timeout and returns the frame with its
// timestamp, or nothing (timeout, or the end of a finite source).
#pragma once

#include <cstdint>
#include <optional>

#include <opencv2/core/mat.hpp>

namespace kicker {

struct Frame {
  cv::Mat image;           // BGR, 8 bits per channel (CV_8UC3), rows from the top
  double time = 0;         // s: when the frame was exposed, on the source's clock
  std::int64_t index = 0;  // 0, 1, 2, ... in the order delivered
};

class FrameSource {
 public:
  virtual ~FrameSource() = default;
  // the next frame, or nullopt on a timeout or at the end of the source
  virtual std::optional<Frame> next() = 0;
  // true once a finite source (file, sequence) has delivered its last frame;
  // a live camera never ends, its nullopt is a timeout
  virtual bool ended() const = 0;
};

// an 8-bit image of 1, 3 or 4 channels as BGR CV_8UC3 (a copy when converted);
// throws std::invalid_argument for other types
cv::Mat to_bgr(const cv::Mat& image);

}  // namespace kicker
