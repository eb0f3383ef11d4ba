// live_step: MuJoCo 2.2.2's mj_step, in its order, with a position stage
// that poses only the geoms and sites a caller names. mj_kinematics poses
// every geom and site of the model each step; in the table and its ball
// worlds the world's geoms never move and a step's contact pairs test the
// ball and at most a few figures, so posing the rest is wasted. The poses
// of the geoms and sites left out stay as the last full position stage
// (mj_forward, mj_kinematics) left them; every other result is mj_step's,
// bit for bit (tests/sim/sim_table_test.cc, StepsAsMjStepBitForBit).
//
// Written by hand because MuJoCo has no option to pose a subset; it calls
// MuJoCo's own stage functions only. mjData's timers are filled as
// mj_step fills them when mjcb_time is set.
#pragma once

#include <span>

struct mjModel_;
struct mjData_;

namespace kicker {

// one step of `m` (its Euler integrator) posing the bodies, then the
// geoms `geoms` and the sites `sites` (the model's counts are restored
// before it returns)
void live_step(mjModel_* m, mjData_* d, std::span<const int> geoms, std::span<const int> sites);

}  // namespace kicker
