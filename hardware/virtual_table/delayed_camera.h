// DelayedCamera: the virtual table's camera as a FrameSource. capture()
// renders the simulated table now (SimFrameSource, the configured image
// size), adds the pixel noise and holds the frame back for `latency` periods
// (sim.json's camera.latency_cycles); next() gives the newest frame whose
// delay is over and that was not yet taken, or nullopt (a timeout). Frames
// are stamped with the sim time they show and indexed in delivery order.
#pragma once

#include <cstdint>
#include <deque>
#include <optional>

#include "kicker/hardware/camera/sim_frame_source.h"

namespace kicker {

class DelayedCamera final : public FrameSource {
 public:
  // samples: the renderer's multisampling (−1: the model's; see Renderer)
  DelayedCamera(SimTable& sim, int width, int height, int latency, double pixel_noise, int samples = -1);

  // drops every frame held and restarts the noise from `seed`
  void reset(std::uint64_t seed);
  // renders the table as it is now (one control period's frame)
  void capture();
  // empties the queue without rendering (periods with the camera off)
  void skip();

  std::optional<Frame> next() override;
  bool ended() const override { return false; }

  int latency() const { return latency_; }
  double pixel_noise() const { return pixel_noise_; }
  cv::RNG& noise_rng() { return rng_; }
  std::int64_t rendered() const { return rendered_; }

 private:
  SimFrameSource source_;
  int latency_;
  double pixel_noise_;
  cv::RNG rng_;
  std::deque<Frame> held_;       // rendered, still delayed
  std::optional<Frame> ready_;   // delay over, not yet taken
  std::int64_t delivered_ = 0;
  std::int64_t rendered_ = 0;
};

}  // namespace kicker
