// The simulated free roll that maps a fitted rolling deceleration onto the
// table's rolling friction (table.json contacts.ball_field.friction[2]):
// the ball placed rolling on the simulated table with every figure turned
// up, its true positions fitted as a recording's free rolls are. A rolling
// sphere's deceleration is proportional to its rolling friction
// (a = 5 μ g / 7 r), so the fitted friction is μ · d_fit / d_sim.
#pragma once

#include "kicker/agents/calibration/calibration_config.h"
#include "kicker/env/sim/sim_config.h"

namespace kicker {

// the deceleration (m/s²) of a free roll on the table `config` simulates
double simulated_roll_deceleration(const SimConfig& config, const CalibrationConfig& calibration);

}  // namespace kicker
