// StopActions that catch the ball (thesis §3.1, Fig. 3.3, 3.5):
// LockFast for a ball rolling towards the rod, LockSlow for a slow ball in
// the control range rolling roughly along the rod. Both pre-turn the figure
// to the raised angle so that the press itself is short, then press the
// ball onto the surface with a low torque limit. LockFast times its turn
// down to the ball's arrival: it goes out on the last cycle before waiting
// would make it late, slowed so that it ends when the ball comes (§3.1),
// and meets a ball slower than lock.slow_below at lock.slow_point, nearer
// the axis than lock.point, where a pinned ball can still be passed back.
#pragma once

#include "kicker/env/actions/action_config.h"
#include "kicker/env/actions/atomic_action.h"
#include "kicker/env/actions/rod_motion.h"

namespace kicker {

// the press of both locks: the acting figure over the ball's y, turned
// down towards `side` (+1: ball ahead, −1: behind), a ball still beyond
// `point` (|dx|, m) met there; at full torque while
// the leg is still well above the ball (turning at most `turn_speed` and
// `turn_accel`), then with the lock torque
RodCommand press_command(const WorldModel& world, const ActionConfig& config, RodRole rod,
                         int figure, double side, double y, double point, double turn_speed = RodCommand::kMax,
                         double turn_accel = RodCommand::kMax);

class LockFast final : public AtomicAction {
 public:
  LockFast(RodRole rod, const ActionConfig& config) : AtomicAction(rod), config_(config.for_rod(rod)) {}
  const char* name() const override { return "LockFast"; }
  void reset() override;
  ActionStatus tick(const WorldModel& world, RodCommands& commands) override;

 private:
  enum class Phase { Approach, Press };
  const ActionConfig config_;  // the rod's parameters (ActionConfig::for_rod)
  Phase phase_ = Phase::Approach;
  double side_ = 1;
  double turn_speed_ = 0;       // the turn's top speed, timed to the ball's arrival (rad/s)
  double point_ = 0;            // the lock point for this ball: lock.point, or slow_point for a slow ball (m)
  double last_time_ = -1;       // the world's time at the previous tick (s)
};

class LockSlow final : public AtomicAction {
 public:
  LockSlow(RodRole rod, const ActionConfig& config) : AtomicAction(rod), config_(config.for_rod(rod)) {}
  const char* name() const override { return "LockSlow"; }
  void reset() override;
  ActionStatus tick(const WorldModel& world, RodCommands& commands) override;
  // the press has begun (a ball that stays in the kick-able band is never pressed)
  bool pressed() const { return phase_ == Phase::Press; }

 private:
  enum class Phase { Prepare, Follow, Press };
  const ActionConfig config_;  // the rod's parameters (ActionConfig::for_rod)
  Phase phase_ = Phase::Prepare;
  double side_ = 1;
  SafeTurn turn_;
};

}  // namespace kicker
