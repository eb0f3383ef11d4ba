// ImageSequenceSource: frames from image files, either every PNG of a folder
// in name order or a printf pattern ("frames/%04d.png", numbered from the
// first index that exists, 0 or 1, up to the first gap). Timestamps are
// index / fps. Ends after the last image.
#pragma once

#include <filesystem>
#include <vector>

#include "kicker/hardware/camera/frame_source.h"

namespace kicker {

class ImageSequenceSource final : public FrameSource {
 public:
  // throws std::runtime_error naming the path when it holds no image
  ImageSequenceSource(const std::filesystem::path& folder_or_pattern, double fps);

  std::optional<Frame> next() override;  // throws when a listed file cannot be read
  bool ended() const override { return next_ >= files_.size(); }

  const std::vector<std::filesystem::path>& files() const { return files_; }

 private:
  std::vector<std::filesystem::path> files_;
  std::size_t next_ = 0;
  double fps_;
};

}  // namespace kicker
