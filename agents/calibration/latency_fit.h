// The camera's latency for `kicker fit`: the kicks of the calibration
// routine (a ball lying still before the kicking rod, struck at full
// speed). Each kick is timed twice: on the camera, where the straight track
// of the struck ball, run back to where it lay, gives the moment it
// started (on the frames' arrival times); on the encoders, where the rod's
// angle, interpolated between its samples (position and velocity at each
// SYNC), passes the angle at which its leg meets a ball lying there (the
// table's figure geometry). Their difference is the time from the world to
// the frame's arrival; its mean over the kicks, in control periods,
// rounded, is the latency in cycles; σ from the kicks' spread.
#pragma once

#include <vector>

#include "kicker/agents/calibration/calibration_config.h"
#include "kicker/agents/calibration/estimate.h"
#include "kicker/env/world/table_config.h"
#include "kicker/hardware/runner/cycle_recording.h"

namespace kicker {

struct KickTiming {
  double camera_start = 0;     // s: the ball's start, on the frames' arrival
  double encoder_contact = 0;  // s: the leg at the ball, on the runner's clock
  double dx = 0;               // m: where the ball lay ahead of the rod's axis
};

struct LatencyFit {
  Estimate seconds;  // s from the world to the frame's arrival
  Estimate cycles;   // the same in control periods, rounded (σ in periods)
  int kicks = 0;
};

// the angle past the vertical (towards the rod's forward, ≥ 0 or < 0) at
// which a leg swinging forward first touches a ball lying `dx` ahead of its axis
double kick_contact_angle(const TableConfig& table, double dx);
// the kicks of the configured rod found in a recording
std::vector<KickTiming> kick_timings(const Recording& rec, const TableConfig& table,
                                     const CalibrationConfig::Latency& config);
LatencyFit fit_latency(const std::vector<KickTiming>& kicks, double period, const CalibrationConfig::Latency& config);

}  // namespace kicker
