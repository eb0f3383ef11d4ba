// The planning simulator's mismatch with the table it plays (the thesis's
// own finding, §2.2: Tacke's planner beat the decision tree in its
// simulator but not on the real table, whose game it matched only for a
// short while). mismatched_model() perturbs a simulator config by a
// fraction e: every contact's sliding and rolling friction ×(1 + e), every
// contact's damping ratio ×(1 − e) (bouncier), the camera's noise
// ×(1 + e), and the slide and rotary motors' speed and acceleration limits
// ×(1 − e). The MJCF is generated from the perturbed table config.
#pragma once

#include <filesystem>

#include "kicker/env/sim/sim_config.h"

namespace kicker {

// `sim` as a planning model with mismatch `e` in [0, 0.9); e = 0 returns it
// unchanged. The perturbed MJCF is written (atomically) into `dir`.
SimConfig mismatched_model(const SimConfig& sim, double e, const std::filesystem::path& dir);

}  // namespace kicker
