// The ball-only fit of `kicker fit`: free rolls cut from a recording's
// camera frames, and one Ceres least-squares problem over all of them: each
// window its own start position and velocity, all sharing one rolling
// deceleration (along the motion). The camera's position noise comes from
// the residuals; the deceleration's uncertainty from Ceres' covariance.
#pragma once

#include <vector>

#include "kicker/agents/calibration/calibration_config.h"
#include "kicker/agents/calibration/estimate.h"
#include "kicker/env/world/table_config.h"
#include "kicker/hardware/runner/cycle_recording.h"

namespace kicker {

struct BallFrame {
  double t, x, y;  // s (the frame's arrival), m
};
using RollWindow = std::vector<BallFrame>;

struct BallFit {
  Estimate deceleration;  // m/s², along the motion
  Estimate noise;         // m, σ of the camera's position per axis
  int candidates = 0;     // windows that passed the position and speed checks
  int windows = 0;        // of them, those without a contact (used)
};

// windows of consecutive frames with the ball on the flat field (margins
// from the walls) and every robot figure up, moving at min_speed..max_speed
// on average
std::vector<RollWindow> free_roll_windows(const Recording& rec, const TableConfig& table,
                                          const CalibrationConfig::Ball& config);
// the joint fit; windows whose own quadratic fit leaves more than
// residual_factor × the median rms are left out (a contact)
BallFit fit_ball_rolls(const std::vector<RollWindow>& windows, const CalibrationConfig::Ball& config);

}  // namespace kicker
