// CalibrationConfig: how `kicker fit` cuts a recording into the segments each
// fit uses (configs/calibration.json): free ball rolls, slide speed-ups,
// hinge turns, and the simulated roll that maps a deceleration to the
// table's rolling friction.
#pragma once

#include <filesystem>

namespace kicker {

struct CalibrationConfig {
  struct Ball {
    int window_frames = 25;        // frames per free-roll window
    double min_speed = 0.25;       // m/s
    double max_speed = 2.0;        // m/s
    double wall_margin = 0.06;     // m from the side walls (their raised strip)
    double end_margin = 0.1;       // m from the end walls (the corner ramps)
    double residual_factor = 1.6;  // × the median window rms: a contact in the window
    double max_gap_factor = 1.5;   // × the period: frames further apart end a window
  } ball;
  struct Axis {
    int min_cycles = 4;
    double min_distance = 0.04;    // m or rad from the target when the command is given
    double brake_margin = 0.01;    // m or rad beyond the braking distance
    double target_tolerance = 0.002;  // m or rad: a target that moves more ends the run
    double loss_scale = 0.02;      // m/s or rad/s: the Huber loss's scale
  } slide, hinge;
  struct Randomize {
    double cut_sigmas = 2.0;  // draws cut at this many σ
    double floor = 0.1;       // a positive value stays at least this fraction of itself
  } randomize;
  struct Roll {
    double speed = 1.0, x0 = -0.45, y = 0.15, seconds = 0.8;
  } roll;

  static CalibrationConfig load(const std::filesystem::path& file);
};

}  // namespace kicker
