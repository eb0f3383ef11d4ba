#include "kicker/env/opponents/back_tap.h"

#include <cmath>

#include "kicker/env/actions/block_actions.h"
#include "kicker/env/world/geometry.h"

namespace kicker {

void BackTap::reset() {
  phase_ = Phase::Ready;
  turn_.reset();
}

ActionStatus BackTap::tick(const WorldModel& world, RodCommands& commands) {
  RodCommand& c = commands[static_cast<int>(rod())];
  if (!world.ball_known()) {
    c = hold_command(world, rod());
    return ActionStatus::Running;
  }
  const double y = world.ball().y;
  const int f = figure_for(world.table(), rod(), y, world.figure(rod()));
  const double a = world.rod(rod()).angle;
  if (phase_ == Phase::Ready) {
    // the foot forward of the vertical, over the ball's y (the ball is
    // behind: moving aside first if turning there could touch it)
    const double ready = angle_nearest(a, kReadyAngle);
    c = RodCommand{};
    if (!turn_.tick(world, config_, rod(), f, y, ready, c)) return ActionStatus::Running;
    phase_ = Phase::Swing;
    start_ = ready;
    end_ = ready - kReadyAngle - config_.kick.follow_angle;
  }
  c = RodCommand{};
  c.slide = slide_to(world, rod(), f, y);
  c.angle = end_;
  c.angle_speed = speed_;
  c.torque_limit = torque_;
  if (world.ball_velocity().x < -world.table().speed_classes.slow) return ActionStatus::Done;
  if (std::abs(a - end_) < config_.motion.turned) return ActionStatus::Done;
  return ActionStatus::Running;
}

}  // namespace kicker
