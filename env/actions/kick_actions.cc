#include "kicker/env/actions/kick_actions.h"

#include <cmath>

#include "kicker/env/actions/block_actions.h"
#include "kicker/env/actions/rod_motion.h"
#include "kicker/env/world/geometry.h"

namespace kicker {

namespace {
// the rotary torque that holds the rod's figures against gravity at angle a
// (each figure's mass taken at the middle of its leg)
double weight_torque(const TableConfig& t, RodRole rod, double a) {
  const double arm = 0.5 * (t.figure.top_offset + t.leg_length());
  return t.rod_type(rod).figures * t.figure.mass * t.physics.gravity * arm * std::abs(std::sin(a));
}

const char* kick_name(KickSpeed s, KickDirection d) {
  static const char* names[2][3] = {{"KickFastForward", "KickFastLeft", "KickFastRight"},
                                    {"KickSlowForward", "KickSlowLeft", "KickSlowRight"}};
  return names[static_cast<int>(s)][static_cast<int>(d)];
}
}  // namespace

Kick::Kick(RodRole rod, const ActionConfig& config, KickSpeed speed, KickDirection direction)
    : AtomicAction(rod), config_(config.for_rod(rod)), speed_(speed), direction_(direction),
      name_(kick_name(speed, direction)), block_(rod, config) {}

void Kick::reset() {
  phase_ = Phase::Ready;
  turn_.reset();
  wound_set_ = false;
}

ActionStatus Kick::tick(const WorldModel& world, RodCommands& commands) {
  RodCommand& c = commands[static_cast<int>(rod())];
  const ActionConfig::Kick& k = config_.kick;
  const Band band = world.band(rod());
  const double dx = world.ball_known() ? world.dx(rod()) : 0.0;
  const bool in_reach = beyond_bands_ && dx > 0 && dx < rod_reach(world.table());
  // a far ball: the kick is a Block until the ball comes
  if (!world.ball_known() || (band == Band::None && !in_reach && phase_ == Phase::Ready)) {
    block_.tick(world, commands);
    reset();
    return ActionStatus::Running;
  }
  // Left: the figure beside the ball's right side pushes it to the left (+y)
  double offset = 0;
  if (direction_ == KickDirection::Left) offset = -k.side_offset;
  if (direction_ == KickDirection::Right) offset = k.side_offset;
  const double y = world.ball_in(config_.lock.slow_lead * 0.5).y + offset;
  const int f = figure_for(world.table(), rod(), y, world.figure(rod()));
  const double a = world.rod(rod()).angle;

  if (phase_ == Phase::Ready) {
    // a figure pinning the ball lifts off it slowly first: a fast lift
    // drags the ball's top along and rolls it away before the swing
    const double side = dx >= 0 ? 1.0 : -1.0;
    const double on_ball = side * std::remainder(a, 2 * M_PI);
    if (!wound_set_ && (band == Band::PositiveLock || band == Band::NegativeLock) && on_ball > 0 &&
        on_ball < contact_angle(world.table(), dx) + config_.lock.contact_margin) {
      c = RodCommand{};
      c.slide = world.rod(rod()).slide;
      c.angle = angle_nearest(a, side * config_.angles.raised);
      c.angle_speed = k.lift_speed;
      // gently, with little more torque than the figures' weight: the
      // drive's reference may still lie below the contact (the lock's press
      // aims there), and at full torque the foot squeezes the ball out
      // forwards or presses it into the field, and it springs out of the
      // feet's reach once the foot lifts
      c.torque_limit = weight_torque(world.table(), rod(), a) + k.lift_margin;
      return ActionStatus::Running;
    }
    if (!wound_set_) {
      // wind up forwards over the top: a foot that touches the ball on the
      // way pushes it forwards, never back towards the robot's goal; a
      // figure already turned back goes the short way
      int dir = std::remainder(a, 2 * M_PI) < -config_.motion.low_zone * 0.5 ? -1 : 1;
      wound_ = angle_ahead(a, -k.wind_angle, dir);
      wound_set_ = true;
      turn_.reset();
    }
    c = RodCommand{};
    bool ready = turn_.tick(world, config_, rod(), f, y, wound_, c);
    const bool kickable = band == Band::Kickable || band == Band::PositiveLock || in_reach;
    if (ready && kickable) phase_ = Phase::Swing;
    if (!ready || !kickable) return ActionStatus::Running;
  }
  // the swing: through the vertical to the follow-through angle
  c = RodCommand{};
  c.slide = slide_to(world, rod(), f, y);
  c.angle = wound_ + k.wind_angle + k.follow_angle;
  const bool fast = speed_ == KickSpeed::Fast;
  c.angle_speed = fast ? k.fast_speed : k.slow_speed;
  c.torque_limit = fast ? k.fast_torque : k.slow_torque;
  // kicked: the ball leaves forwards
  const double vx = world.ball_velocity().x;
  if (vx > world.table().speed_classes.slow && world.dx(rod()) > 0) return ActionStatus::Done;
  if (std::abs(a - c.angle) < config_.motion.turned) {
    // a miss: wind up again at once, turning on over the top
    phase_ = Phase::Ready;
    wound_ = angle_ahead(a, -k.wind_angle, 1);
    turn_.reset();
  }
  return ActionStatus::Running;
}

}  // namespace kicker
