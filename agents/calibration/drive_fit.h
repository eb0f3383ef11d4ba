// The drives' fit of `kicker fit`: from commanded vs encoder trajectories,
// each axis's acceleration and speed limits. A cycle counts when the drive
// is asked all it has: the command's own limits are at least the
// configured ones and the rod is further from its target than it needs to
// brake. In a run of such cycles the rod speeds up at its acceleration limit
// until its speed limit: |v(t)| = min(v₀ + a (t − t₀), v_max), one offset
// per run, (a, v_max) shared — one Ceres problem with a Huber loss (the
// servo's lag at the corner), σ from its covariance. A run also ends where
// the master's own interpolated setpoint (its trapezoid with the configured
// limits, reconstructed from the recorded commands) slows down: it brakes
// for its target at the configured acceleration, and a slower rod trailing
// it is slowed by it before its own braking distance. The top speed counts
// only with min_cruise_cycles at it: a travel too short for the rod to
// reach it (v_max² / a more than the travel) leaves it a lower bound.
//
// A drive faster than configured cannot show it: the drives are written
// the configured limits (0x607F, 0x60C5), so a fitted value at the
// configured one is a lower bound.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "kicker/agents/calibration/calibration_config.h"
#include "kicker/agents/calibration/estimate.h"
#include "kicker/env/world/table_config.h"
#include "kicker/hardware/runner/cycle_recording.h"

namespace kicker {

struct AxisLimitsFit {
  Estimate speed;  // m/s or rad/s; not ok (samples 0, data says why) without a cruise
  Estimate accel;  // m/s² or rad/s²
  int runs = 0;
  int cruise = 0;   // cycles at the fitted top speed
  double peak = 0;  // the highest speed in the runs (a lower bound of the top speed)
};

struct DriveFit {
  std::array<AxisLimitsFit, kRodsPerTeam> slide;  // by RodRole
  AxisLimitsFit hinge;                            // the four rotary drives together (table.json "rotary")
};

// `table`: the configured limits (what the drives were written)
DriveFit fit_drives(const std::vector<Recording>& recs, const TableConfig& table, const CalibrationConfig& config);

}  // namespace kicker
