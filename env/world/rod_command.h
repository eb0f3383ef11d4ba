// RodCommand: what an action controller asks of one rod for one 20 ms cycle.
// Targets are absolute (slide in m along the team's +y, angle in rad, 0 =
// figures hanging down, positive = feet swing towards the team's forward
// direction; the hinge is unlimited, so an angle of 2π is a full turn).
// Limits are clipped to the drive's hardware limits; +inf means "as fast /
// as strong as the drive can". The force/torque limit is the thesis's
// "peak motor current".
#pragma once

#include <array>
#include <limits>

#include "kicker/env/world/table_config.h"

namespace kicker {

struct RodCommand {
  static constexpr double kMax = std::numeric_limits<double>::infinity();
  double slide = 0;                 // target slide (m)
  double angle = 0;                 // target angle (rad)
  double slide_speed = kMax;        // m/s
  double slide_accel = kMax;        // m/s²
  double angle_speed = kMax;        // rad/s
  double angle_accel = kMax;        // rad/s²
  double force_limit = kMax;        // slide drive (N)
  double torque_limit = kMax;       // rotary drive (N m)
};

// one command per rod, indexed by RodRole
using RodCommands = std::array<RodCommand, kRodsPerTeam>;

}  // namespace kicker
