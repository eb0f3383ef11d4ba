#include "kicker/env/mdp/decision_context.h"

namespace kicker {

DecisionContext decision_context(const WorldModel& world) {
  DecisionContext c;
  c.time = world.time();
  c.ball_known = world.ball_known();
  c.ball = world.ball();
  c.ball_velocity = world.ball_velocity();
  c.rods = world.rods();
  return c;
}

}  // namespace kicker
