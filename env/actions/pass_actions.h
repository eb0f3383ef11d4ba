// PassActions (thesis §3.3, Fig. 3.7, 3.8): moving a still, controlled ball
// along the rod. PassLongBack, PassShortBack and PassParallel start from a
// locked ball; Touch from a still ball that is not locked. Left = +y in the
// team's frame. After a pass the figure is lifted (turned to the raised
// angle) so the ball rolls on undisturbed; the action is then done.
#pragma once

#include "kicker/env/actions/action_config.h"
#include "kicker/env/actions/atomic_action.h"
#include "kicker/env/actions/rod_motion.h"

namespace kicker {

enum class PassDirection { Left, Right };

// the locking figure moved along the rod while pressing, then lifted:
// LongBack (110 mm, slow, torque by the ball's distance from the axis),
// ShortBack (very low torque and speed: the figure slips off the ball's
// top), Parallel (medium speed, lifted before it slips; later when the
// ball drifted away from the axis)
class LockedPass final : public AtomicAction {
 public:
  enum class Kind { LongBack, ShortBack, Parallel };
  LockedPass(RodRole rod, const ActionConfig& config, Kind kind, PassDirection direction);
  const char* name() const override { return name_; }
  void reset() override;
  ActionStatus tick(const WorldModel& world, RodCommands& commands) override;

 private:
  enum class Phase { Start, Move, Escape, Lift };
  const ActionConfig config_;  // the rod's parameters (ActionConfig::for_rod)
  Kind kind_;
  PassDirection direction_;
  const char* name_;
  Phase phase_ = Phase::Start;
  int figure_ = 0;
  double side_ = 1;      // +1: ball ahead of the rod (positive lock band)
  double start_y_ = 0;   // figure y at the start
  double start_dx_ = 0;  // |dx| at the start
  double start_offset_ = 0;  // figure ahead of the ball in the pass direction at the start (m)
  double lift_at_ = 0;   // figure travel at which to lift (m)
  double torque_ = 0;
  struct Move {
    double distance = 0, speed = 0, accel = 0;  // m, m/s, m/s²
    double angle = 0;                           // rad, towards the ball's side
  } move_;
  double lift_time_ = -1;
  double escape_y_ = 0;
  double escape_angle_ = 0;  // the leg's angle held while escaping (rad)
};

// Touch: the still ball placed between two figures, one figure moved
// slowly against its side with the leg at the height of the ball's centre
class Touch final : public AtomicAction {
 public:
  Touch(RodRole rod, const ActionConfig& config, PassDirection direction);
  const char* name() const override { return name_; }
  // a ball in the kick-able band is also rolled towards the nearer lock
  // band (touch.turn; on by default) so that LockSlow can lock it; off, it
  // stays in the kick-able band (a dribble to a Still target)
  void set_roll_to_lock(bool on) { roll_ = on; }
  void reset() override;
  ActionStatus tick(const WorldModel& world, RodCommands& commands) override;

 private:
  enum class Phase { Start, Prepare, Push };
  const ActionConfig config_;  // the rod's parameters (ActionConfig::for_rod)
  PassDirection direction_;
  const char* name_;
  Phase phase_ = Phase::Start;
  SafeTurn turn_;
  int figure_ = 0;
  double ball_y_ = 0, angle_ = 0, start_dx_ = 0;
  bool roll_ = true;
};

}  // namespace kicker
