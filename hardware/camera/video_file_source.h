// VideoFileSource: frames of a video file through OpenCV (any container and
// codec its FFmpeg backend reads). Timestamps are the file's presentation
// times (CAP_PROP_POS_MSEC), or index / fps where the file has none.
#pragma once

#include <filesystem>

#include <opencv2/videoio.hpp>

#include "kicker/hardware/camera/frame_source.h"

namespace kicker {

class VideoFileSource final : public FrameSource {
 public:
  // throws std::runtime_error naming the file when it cannot be opened;
  // fps ≤ 0: the file's own frame rate
  explicit VideoFileSource(const std::filesystem::path& file, double fps = 0);

  std::optional<Frame> next() override;
  bool ended() const override { return ended_; }
  double fps() const { return fps_; }

 private:
  cv::VideoCapture capture_;
  double fps_ = 0;
  std::int64_t index_ = 0;
  bool ended_ = false;
};

}  // namespace kicker
