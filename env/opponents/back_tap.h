// BackTap: the scripted opponents' answer to a ball lying behind one of
// their rods (negative lock band), where the robot's Kick only waits and a
// forward swing comes down on the ball's top and jams it (measured: 0 of 45
// forward swings from 25-44 mm behind the axis freed the ball, 44 of 45 back
// taps did). The figure, a little forward of the vertical, is swung
// backwards through the ball's front at the given speed and torque: the ball
// rolls back towards the rod behind (or, beside the goal mouth, off the end
// wall). Done once the ball rolls away backwards, or the swing ended.
#pragma once

#include "kicker/env/actions/action_config.h"
#include "kicker/env/actions/atomic_action.h"
#include "kicker/env/actions/rod_motion.h"

namespace kicker {

class BackTap final : public AtomicAction {
 public:
  // speed (rad/s) and torque (N m) are read at every tap (a caller may
  // change them between taps)
  BackTap(RodRole rod, const ActionConfig& config, const double& speed, const double& torque)
      : AtomicAction(rod), config_(config.for_rod(rod)), speed_(speed), torque_(torque) {}
  const char* name() const override { return "BackTap"; }
  void reset() override;
  ActionStatus tick(const WorldModel& world, RodCommands& commands) override;

  static constexpr double kReadyAngle = 0.4;  // the foot this far forward before the tap (rad)

 private:
  enum class Phase { Ready, Swing };
  const ActionConfig config_;  // the rod's parameters (ActionConfig::for_rod)
  const double& speed_;
  const double& torque_;
  Phase phase_ = Phase::Ready;
  SafeTurn turn_;
  double start_ = 0, end_ = 0;
};

}  // namespace kicker
