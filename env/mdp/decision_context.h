// DecisionContext: what the robot knows at a decision point beyond the MDP
// state — its world model's ball estimate and its own encoders — for a
// Selector that plans (agents/planning). It is built from the WorldModel
// alone, which only ever sees Observations (camera ball, own encoders):
// the opponent's rods and the simulation's true state are not in it.
#pragma once

#include "kicker/env/world/observation.h"
#include "kicker/env/world/world_model.h"

namespace kicker {

struct DecisionContext {
  double time = 0;          // s, of the world model's last observation
  bool ball_known = false;  // the filter has a ball
  Vec2 ball;                // the ball now (m, world frame)
  Vec2 ball_velocity;       // m/s
  RodStates rods{};         // the robot's own rods (encoders)
};

// the context of the robot whose world model is `world`
DecisionContext decision_context(const WorldModel& world);

}  // namespace kicker
