// Strike: a kick for the scripted opponents that also plays a ball lying
// behind the rod (negative lock band), where the robot's Kick waits: a
// human simply swings the foot back over the ball and through it. The
// figure is wound up behind the ball (moved aside first when the turn
// would touch it, as SafeTurn does) and swung forward at the given speed
// and torque. Done once the ball leaves forwards.
#pragma once

#include "kicker/env/actions/action_config.h"
#include "kicker/env/actions/atomic_action.h"
#include "kicker/env/actions/rod_motion.h"

namespace kicker {

class Strike final : public AtomicAction {
 public:
  // speed (rad/s) and torque (N m) are read at every swing, so a caller may
  // change them between strikes (a new player's shot speed)
  Strike(RodRole rod, const ActionConfig& config, const double& speed, const double& torque)
      : AtomicAction(rod), config_(config), speed_(speed), torque_(torque) {}
  const char* name() const override { return "Strike"; }
  void reset() override;
  ActionStatus tick(const WorldModel& world, RodCommands& commands) override;

 private:
  enum class Phase { Ready, Swing };
  const ActionConfig& config_;
  const double& speed_;
  const double& torque_;
  Phase phase_ = Phase::Ready;
  SafeTurn turn_;
  double wound_ = 0;
  bool wound_set_ = false;
};

}  // namespace kicker
