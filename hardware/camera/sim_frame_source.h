// SimFrameSource: the under-table camera of the simulated table, frames
// rendered by MuJoCo through OSMesa (env/sim/renderer.h) from the model's
// "below" camera at the current state of a SimTable; the timestamp is the
// simulation time. It never steps the simulation: the caller does.
//
// Header-only on purpose: kicker_camera carries no MuJoCo (DESIGN.md:
// hardware never links env/sim); whoever uses this links kicker_sim (the
// virtual table, the tests, the command line).
#pragma once

#include <cstdint>
#include <numbers>
#include <string>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "kicker/env/sim/renderer.h"
#include "kicker/env/sim/sim_table.h"
#include "kicker/hardware/camera/camera_config.h"
#include "kicker/hardware/camera/frame_source.h"

namespace kicker {

// an RGB Image of the renderer as a BGR cv::Mat (a copy)
inline cv::Mat image_to_bgr(const Image& image) {
  cv::Mat rgb(image.height, image.width, CV_8UC3, const_cast<std::uint8_t*>(image.rgb.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  return bgr;
}

class SimFrameSource final : public FrameSource {
 public:
  // renders `camera` at width × height (the table config's below camera by
  // default) with `samples` multisampling (−1: the model's; see Renderer)
  explicit SimFrameSource(SimTable& sim, std::string camera = "below", int width = 0, int height = 0,
                          int samples = -1)
      : sim_(sim),
        camera_(std::move(camera)),
        renderer_(sim.model(), width > 0 ? width : sim.table().cameras.below_width,
                  height > 0 ? height : sim.table().cameras.below_height, samples) {}

  std::optional<Frame> next() override {
    Frame f;
    f.image = image_to_bgr(renderer_.render(sim_.data(), camera_));
    f.time = sim_.time();
    f.index = index_++;
    return f;
  }
  bool ended() const override { return false; }

 private:
  SimTable& sim_;
  std::string camera_;
  Renderer renderer_;
  std::int64_t index_ = 0;
};

// a calibration run on the simulated table (calibrate.h): every rod turned
// up out of the ball's way, `background_frames` frames of the empty table
// (the ball moved out of the camera's view), then one frame with the ball at
// rest on each mark. Leaves the ball on the last mark.
inline std::vector<cv::Mat> render_calibration_frames(SimTable& sim, const CameraConfig& config,
                                                      int background_frames) {
  for (int i = 0; i < kRodsPerTeam; ++i) {
    sim.place_rod(Team::Robot, static_cast<RodRole>(i), 0, std::numbers::pi / 2);
    sim.place_rod(Team::Opponent, static_cast<RodRole>(i), 0, std::numbers::pi / 2);
  }
  SimFrameSource camera(sim);
  std::vector<cv::Mat> frames;
  const double r = sim.table().ball.radius;
  sim.place_ball({0, 0, 10.0});  // far above the table: out of the camera's view
  for (int i = 0; i < background_frames; ++i) frames.push_back(camera.next()->image);
  for (const CalibrationMark& m : config.calibration.marks) {
    sim.place_ball({m.table.x, m.table.y, r});
    frames.push_back(camera.next()->image);
  }
  return frames;
}

}  // namespace kicker
