#include "kicker/env/opponents/strike.h"

#include <cmath>

#include "kicker/env/actions/block_actions.h"
#include "kicker/env/world/geometry.h"

namespace kicker {

void Strike::reset() {
  phase_ = Phase::Ready;
  turn_.reset();
  wound_set_ = false;
}

ActionStatus Strike::tick(const WorldModel& world, RodCommands& commands) {
  RodCommand& c = commands[static_cast<int>(rod())];
  const ActionConfig::Kick& k = config_.kick;
  const Band band = world.band(rod());
  if (!world.ball_known() || (band == Band::None && phase_ == Phase::Ready)) {
    Block block(rod(), config_);
    block.tick(world, commands);
    reset();
    return ActionStatus::Running;
  }
  const double y = world.ball_in(config_.lock.slow_lead * 0.5).y;
  const int f = figure_for(world.table(), rod(), y, world.figure(rod()));
  const double a = world.rod(rod()).angle;
  if (phase_ == Phase::Ready) {
    if (!wound_set_) {
      // a figure in front of the ball winds up over the top, never back through it
      int dir = std::remainder(a, 2 * M_PI) > config_.motion.low_zone * 0.5 ? 1 : -1;
      wound_ = angle_ahead(a, -k.wind_angle, dir);
      wound_set_ = true;
      turn_.reset();
    }
    c = RodCommand{};
    if (!turn_.tick(world, config_, rod(), f, y, wound_, c)) return ActionStatus::Running;
    phase_ = Phase::Swing;
  }
  c = RodCommand{};
  c.slide = slide_to(world, rod(), f, y);
  c.angle = wound_ + k.wind_angle + k.follow_angle;
  c.angle_speed = speed_;
  c.torque_limit = torque_;
  if (world.ball_velocity().x > world.table().speed_classes.slow && world.dx(rod()) > -0.5 * world.table().bands.kickable)
    return ActionStatus::Done;
  if (std::abs(a - c.angle) < config_.motion.turned) {
    // a miss: wind up again at once, over the top
    phase_ = Phase::Ready;
    wound_ = angle_ahead(a, -k.wind_angle, 1);
    turn_.reset();
  }
  return ActionStatus::Running;
}

}  // namespace kicker
