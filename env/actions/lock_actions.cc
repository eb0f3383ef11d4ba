#include "kicker/env/actions/lock_actions.h"

#include <algorithm>
#include <cmath>

#include "kicker/env/actions/block_actions.h"
#include "kicker/env/world/geometry.h"

namespace kicker {

namespace {
bool locked_here(const WorldModel& world, RodRole rod) {
  const Situation& s = world.situation();
  return s.locked && s.controller == Controller::Robot && s.rod == rod;
}
}  // namespace

RodCommand press_command(const WorldModel& world, const ActionConfig& config, RodRole rod,
                         int figure, double side, double y, double point, double turn_speed, double turn_accel) {
  RodCommand c;
  c.slide = slide_to(world, rod, figure, y);
  const double a = world.rod(rod).angle;
  // a ball still coming (beyond the lock point) is met at the lock point
  const double contact = contact_angle(world.table(), std::min(std::abs(world.dx(rod)), point));
  const double above = side * std::remainder(a, 2 * M_PI) - contact;
  if (above >= config.lock.contact_margin) {
    // descend (at full torque, as fast as the turn was timed), but stop
    // just above the ball: a foot that arrives fast strikes the ball
    // instead of pinning it
    c.angle = angle_nearest(a, side * (contact + config.lock.hover));
    c.angle_speed = turn_speed;
    c.angle_accel = turn_accel;
  } else {
    c.angle = angle_nearest(a, side * config.lock.press_angle);
    c.angle_speed = config.lock.press_speed;
    c.torque_limit = config.lock.torque;
  }
  return c;
}

void LockFast::reset() {
  phase_ = Phase::Approach;
  last_time_ = -1;
}

ActionStatus LockFast::tick(const WorldModel& world, RodCommands& commands) {
  RodCommand& c = commands[static_cast<int>(rod())];
  const ActionConfig::Lock& k = config_.lock;
  if (!world.ball_known()) {
    c = hold_command(world, rod());
    return ActionStatus::Running;
  }
  const double dx = world.dx(rod());
  const double vx = world.ball_velocity().x;
  const int f = world.figure(rod());
  const Band band = world.band(rod());

  // the side the ball comes from: it rolls towards the rod from there
  if (phase_ == Phase::Approach) {
    // a slow ball is met nearer the axis: the foot meets a resting ball's
    // top about 50 mm out, and a ball pinned beyond that is pressed on its
    // near side, where no pass can bring it back (docs/fidelity.md)
    point_ = std::abs(vx) < k.slow_below ? k.slow_point : k.point;
    if (std::abs(dx) > point_ && dx * vx < 0) side_ = dx > 0 ? 1.0 : -1.0;
    else if (band == Band::PositiveLock || band == Band::NegativeLock) side_ = dx > 0 ? 1.0 : -1.0;
  }
  const double lock_x = world.rod_x(rod()) + side_ * point_;
  std::optional<double> t = world.time_to_x(lock_x);
  double y = world.ball().y;
  if (t && *t < config_.block.horizon) y = world.ball_in(*t).y;

  // the time to the next tick: a turn that would be late if it waited for
  // it starts now (thesis §3.1), timed to the ball's arrival
  const double period = last_time_ >= 0 ? world.time() - last_time_ : 0.0;
  last_time_ = world.time();
  if (phase_ == Phase::Approach) {
    c = RodCommand{};
    c.slide = slide_to(world, rod(), f, y);
    c.angle = angle_nearest(world.rod(rod()).angle, side_ * config_.lock.ready_angle);
    const bool in_band = side_ * dx > 0 && std::abs(dx) <= world.table().bands.lock_outer;
    // the turn from where the leg is to the hover over the lock point
    const double hover = contact_angle(world.table(), point_) + k.hover;
    const double turn = std::max(0.0, side_ * std::remainder(world.rod(rod()).angle, 2 * M_PI) - hover);
    const double shortest = profile_time(turn, k.turn_speed, k.turn_accel);
    if (t && *t - k.lead_time <= shortest + period) {
      phase_ = Phase::Press;
      turn_speed_ = profile_speed_for(turn, *t - k.lead_time, k.turn_speed, k.turn_accel);
    } else if (in_band && !t) {
      phase_ = Phase::Press;
      turn_speed_ = k.turn_speed;
    }
  }
  if (phase_ == Phase::Press) {
    c = press_command(world, config_, rod(), f, side_, world.ball().y, point_, turn_speed_, k.turn_accel);
    if (locked_here(world, rod())) return ActionStatus::Done;
    // the ball got away: try again from the start when it comes back
    if (std::abs(dx) > world.table().bands.lock_outer + point_) {
      phase_ = Phase::Approach;
      return dx * vx > 0 ? ActionStatus::Failed : ActionStatus::Running;
    }
  }
  return ActionStatus::Running;
}

void LockSlow::reset() {
  phase_ = Phase::Prepare;
  turn_.reset();
}

ActionStatus LockSlow::tick(const WorldModel& world, RodCommands& commands) {
  RodCommand& c = commands[static_cast<int>(rod())];
  if (!world.ball_known()) {
    c = hold_command(world, rod());
    return ActionStatus::Running;
  }
  const double dx = world.dx(rod());
  const int f = world.figure(rod());
  const Band band = world.band(rod());
  // aim where the ball will be: it rolls along the rod
  const double y = world.ball_in(config_.lock.slow_lead).y;

  if (phase_ == Phase::Prepare) {
    side_ = dx >= 0 ? 1.0 : -1.0;
    c = RodCommand{};
    double target = side_ * config_.angles.raised;
    if (turn_.tick(world, config_, rod(), f, y, angle_nearest(world.rod(rod()).angle, target), c))
      phase_ = Phase::Follow;
  }
  if (phase_ == Phase::Follow) {
    c = RodCommand{};
    c.slide = slide_to(world, rod(), f, y);
    c.angle = angle_nearest(world.rod(rod()).angle, side_ * config_.angles.raised);
    // the ball changed sides of the rod: turn again, away from it
    if ((dx >= 0 ? 1.0 : -1.0) != side_ && band != Band::Kickable) {
      phase_ = Phase::Prepare;
      turn_.reset();
      return ActionStatus::Running;
    }
    const bool lock_band = band == Band::PositiveLock || band == Band::NegativeLock;
    const bool over = std::abs(world.figure_y(rod(), f) - y) < config_.lock.slow_y_tolerance;
    if (lock_band && over) phase_ = Phase::Press;
  }
  if (phase_ == Phase::Press) {
    c = press_command(world, config_, rod(), f, side_, world.ball().y, config_.lock.point);
    if (locked_here(world, rod())) return ActionStatus::Done;
    if (band == Band::None) {
      reset();
      return ActionStatus::Failed;
    }
  }
  return ActionStatus::Running;
}

}  // namespace kicker
