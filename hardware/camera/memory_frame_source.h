// MemoryFrameSource: frames held in memory, delivered in order with
// index / fps timestamps; ends after the last. For frames rendered ahead
// (render_calibration_frames) and for tests.
#pragma once

#include <deque>
#include <vector>

#include "kicker/hardware/camera/frame_source.h"

namespace kicker {

class MemoryFrameSource final : public FrameSource {
 public:
  explicit MemoryFrameSource(std::vector<cv::Mat> frames, double fps = 50);

  std::optional<Frame> next() override;
  bool ended() const override { return frames_.empty(); }

 private:
  std::deque<cv::Mat> frames_;
  double fps_;
  std::int64_t index_ = 0;
};

}  // namespace kicker
