// Observation: what the robot senses in one cycle (SPEC §2): the camera's
// ball position (noisy, delayed, sometimes missing) and its own rods from the
// motor encoders. Opponent rods are present only in the privileged mode of
// an environment; the robot itself never sees them.
#pragma once

#include <array>
#include <optional>

#include "kicker/env/world/geometry.h"

namespace kicker {

// one rod's encoder reading in its team's own frame (see RodCommand)
struct RodState {
  double slide = 0;           // m
  double angle = 0;           // rad, unwrapped
  double slide_velocity = 0;  // m/s
  double angle_velocity = 0;  // rad/s
};
using RodStates = std::array<RodState, kRodsPerTeam>;

struct Observation {
  double time = 0;                   // s, when this observation was read
  std::optional<Vec2> ball;          // camera position (m); nullopt when unseen
  double ball_time = 0;              // s, when the camera frame was taken
  RodStates rods{};                  // own rods, by RodRole
  std::optional<RodStates> opponent_rods;  // privileged: the other team's rods
};

}  // namespace kicker
