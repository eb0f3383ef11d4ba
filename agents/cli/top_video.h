// TopVideo: the video of `kicker play` and `kicker virtual-table`: the table
// seen from above at 640×360, every second 50 Hz cycle (25 frames/s).
#pragma once

#include <filesystem>

#include "kicker/env/sim/renderer.h"
#include "kicker/env/sim/sim_table.h"
#include "kicker/env/sim/video_writer.h"

namespace kicker::cli {

class TopVideo {
 public:
  static constexpr int kWidth = 640, kHeight = 360;
  // creates the file's folder; the container follows the extension (.mp4, .avi)
  TopVideo(const SimTable& sim, const std::filesystem::path& file)
      : renderer_(sim.model(), kWidth, kHeight), video_((make_folder(file), file), 25.0, kWidth, kHeight) {}

  // one simulated cycle (a frame every second one)
  void cycle(const SimTable& sim) {
    if ((k_++ % 2) == 0) video_.write(renderer_.render(const_cast<SimTable&>(sim).data(), "top"));
  }
  void close() { video_.close(); }

 private:
  static void make_folder(const std::filesystem::path& file) {
    if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path());
  }
  Renderer renderer_;
  VideoWriter video_;
  long k_ = 0;
};

}  // namespace kicker::cli
