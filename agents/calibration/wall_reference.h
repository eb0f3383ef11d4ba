// The simulated bounce that maps a measured wall restitution onto the
// table's walls (table.json contacts.ball_wall.solref[1], the contact's
// damping ratio): the ball rolled at a side wall on the simulated table with
// every figure up, its true positions cut into bounces as a recording's
// camera frames are (wall_fit.h), and the damping ratio whose bounces give
// the measured restitution found by Ceres (one parameter, a central numeric
// derivative). A simulated bounce's restitution depends on its speeds (the
// ball's spin, the wall's raised strip), so the reference is the mean over
// bounces at the measured ones (at most wall_reference.bounces of them,
// evenly chosen), matched to the measured mean of the same bounces.
#pragma once

#include "kicker/agents/calibration/calibration_config.h"
#include "kicker/agents/calibration/estimate.h"
#include "kicker/agents/calibration/wall_fit.h"
#include "kicker/env/sim/sim_config.h"
#include "kicker/env/sim/sim_table.h"

namespace kicker {

// the restitution of a simulated bounce at `normal_speed` towards a side
// wall and `tangent_speed` along it: the mean over wall_reference.phases
// starts spread over one frame's travel, of those whose frames cut a clean
// bounce (a camera meets a bounce at any phase, and whether the frame
// nearest the wall is within the impact margin depends on it); NaN when none does
// (`sim` is reset for each start, so one table serves any number of bounces)
double simulated_wall_restitution(SimTable& sim, const CalibrationConfig& calibration, double normal_speed,
                                  double tangent_speed);
// the same on a table built from `config`
double simulated_wall_restitution(const SimConfig& config, const CalibrationConfig& calibration, double normal_speed,
                                  double tangent_speed);
// `config` with the walls' damping ratio set (its MJCF generated)
SimConfig with_wall_damping(SimConfig config, double damping_ratio);
// the walls' damping ratio that reproduces `fit`'s bounces (σ from its restitution's σ)
Estimate wall_damping_ratio(const SimConfig& config, const CalibrationConfig& calibration, const WallFit& fit);

}  // namespace kicker
