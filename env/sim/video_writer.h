// VideoWriter: frames to a video file through OpenCV. The codec follows the
// extension: .mp4 → mp4v, .avi → MJPG. The file appears under its name only
// when close() succeeds (written to a temporary name, then renamed).
#pragma once

#include <filesystem>
#include <memory>

#include "kicker/env/sim/image.h"

namespace kicker {

class VideoWriter {
 public:
  VideoWriter(const std::filesystem::path& file, double fps, int width, int height);
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  void write(const Image& frame);  // frame size must match
  void close();                    // finishes and renames; idempotent
  int frames() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace kicker
