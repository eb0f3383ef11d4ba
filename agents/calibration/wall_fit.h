// The wall fit of `kicker fit`: the ball's bounces off the side walls, cut
// from a recording's camera track (the hand rolls of the calibration
// routine cross the field and meet them). Each bounce's speed towards the
// wall before and away from it after comes from a parabola through the
// frames on either side (those within impact_margin of the wall left out:
// the impact and the wall's raised strip), taken where the parabola meets
// the line at which the ball touches the wall; the restitution is their ratio, averaged over the bounces, σ from
// their spread.
#pragma once

#include <vector>

#include "kicker/agents/calibration/ball_fit.h"
#include "kicker/agents/calibration/calibration_config.h"
#include "kicker/agents/calibration/estimate.h"
#include "kicker/env/world/table_config.h"
#include "kicker/hardware/runner/cycle_recording.h"

namespace kicker {

struct Bounce {
  double t = 0;          // s, the frame nearest the wall
  double normal_in = 0;  // m/s towards the wall before (> 0)
  double normal_out = 0; // m/s away from it after (> 0)
  double tangent = 0;    // m/s along the wall before (≥ 0)
  double rms = 0;        // m, the worse of the two lines' residual rms
};

struct WallFit {
  Estimate restitution;       // normal_out / normal_in
  int candidates = 0;         // bounces found
  int bounces = 0;            // of them, those used (clean lines)
  double normal_speed = 0;    // m/s, their mean speed towards the wall
  double tangent_speed = 0;   // m/s, along it
  std::vector<Bounce> used;   // the bounces used
};

// every robot figure within `tolerance` rad of horizontal in this cycle
bool figures_up(const CycleRecord& r, double tolerance);
// the camera's frames: each new frame that saw the ball, by its arrival;
// with `up_tolerance`, only those of cycles with every figure up
std::vector<BallFrame> camera_track(const Recording& rec, double up_tolerance = 2.0);
// the bounces off the side walls in a track of frames `period` apart
std::vector<Bounce> side_wall_bounces(const std::vector<BallFrame>& track, const TableConfig& table,
                                      const CalibrationConfig::Wall& config, double period);
// the restitution over the bounces whose lines are clean (rms at most
// residual_factor × the median)
WallFit fit_wall_bounces(const std::vector<Bounce>& bounces, const CalibrationConfig::Wall& config);

}  // namespace kicker
