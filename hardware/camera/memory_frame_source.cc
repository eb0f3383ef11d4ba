#include "kicker/hardware/camera/memory_frame_source.h"

#include <stdexcept>

namespace kicker {

MemoryFrameSource::MemoryFrameSource(std::vector<cv::Mat> frames, double fps)
    : frames_(frames.begin(), frames.end()), fps_(fps) {
  if (!(fps > 0)) throw std::invalid_argument("MemoryFrameSource: fps must be positive");
}

std::optional<Frame> MemoryFrameSource::next() {
  if (frames_.empty()) return std::nullopt;
  Frame f{to_bgr(frames_.front()), static_cast<double>(index_) / fps_, index_};
  ++index_;
  frames_.pop_front();
  return f;
}

}  // namespace kicker
