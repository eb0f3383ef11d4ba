#include "kicker/env/actions/rod_motion.h"

#include <algorithm>
#include <cmath>

#include "kicker/env/world/geometry.h"

namespace kicker {

namespace {
constexpr double kTwoPi = 2 * M_PI;
}

RodCommand hold_command(const WorldModel& world, RodRole rod) {
  RodCommand c;
  c.slide = world.rod(rod).slide;
  c.angle = world.rod(rod).angle;
  return c;
}

double slide_to(const WorldModel& world, RodRole rod, int figure, double y) {
  return slide_for(world.table(), rod, figure, y);
}

double figure_y_at(const WorldModel& world, RodRole rod, int figure, double slide) {
  return kicker::figure_y(world.table(), rod, figure, slide);
}

double angle_ahead(double from, double target, int direction) {
  double d = std::remainder(target - from, kTwoPi);  // (−π, π]
  if (direction > 0 && d < 0) d += kTwoPi;
  if (direction < 0 && d > 0) d -= kTwoPi;
  return from + d;
}

double angle_nearest(double from, double target) {
  return from + std::remainder(target - from, kTwoPi);
}

bool sweeps_low(double a, double b, double low_zone) {
  // the foot passes the vertical (a multiple of 2π) on the way, or ends low
  double lo = std::min(a, b), hi = std::max(a, b);
  double k = std::ceil(lo / kTwoPi);
  bool crosses = kTwoPi * k < hi && !(kTwoPi * k == lo);
  return crosses || std::abs(std::remainder(b, kTwoPi)) < low_zone;
}

double profile_time(double distance, double speed, double accel) {
  distance = std::abs(distance);
  if (distance * accel >= speed * speed) return distance / speed + speed / accel;
  return 2 * std::sqrt(distance / accel);
}

double profile_speed_for(double distance, double duration, double speed, double accel) {
  distance = std::abs(distance);
  if (duration <= profile_time(distance, speed, accel)) return speed;
  // distance / v + v / accel = duration, the root with v² ≤ accel · distance
  const double b = accel * duration;
  const double disc = b * b - 4 * accel * distance;
  return std::min(speed, (b - std::sqrt(std::max(0.0, disc))) / 2);
}

double contact_angle(const TableConfig& t, double dx) {
  // in the plane of the swing the figure is a capsule: the segment from the
  // axis to the foot centre, thickened by the foot's radius. Coming down
  // from above, it touches the ball when the ball centre is a radius plus a
  // foot radius from that segment: from its side while the foot point
  // nearest the ball lies on the segment, else from its end (the toe).
  const double h = t.rod.axis_height - t.ball.radius;
  const double d = std::hypot(dx, h);
  const double c = t.ball.radius + t.foot_radius();
  const double phi = std::atan2(std::abs(dx), h);
  if (d <= c) return phi;
  const double side = std::asin(c / d);
  if (d * std::cos(side) <= t.foot_centre()) return phi + side;
  const double s = t.foot_centre();
  const double cos_toe = (d * d + s * s - c * c) / (2 * d * s);
  return cos_toe >= 1 ? phi : phi + std::acos(cos_toe);
}

bool figure_over_ball(const WorldModel& world, RodRole rod, int figure, double clear_y) {
  if (!world.ball_known()) return false;
  if (std::abs(world.dx(rod)) > rod_reach(world.table())) return false;
  return std::abs(world.figure_y(rod, figure) - world.ball().y) < clear_y;
}

bool SafeTurn::tick(const WorldModel& world, const ActionConfig& config, RodRole rod, int figure,
                    double y, double angle, RodCommand& command, int aside_side) {
  const ActionConfig::Motion& m = config.motion;
  const double a = world.rod(rod).angle;
  if (phase_ == Phase::Start) {
    angle_ = angle;
    // starting low is safe only for a figure lying on the ball's top that
    // keeps turning the same way (it lifts off the ball)
    const double dx = world.dx(rod);
    const bool starts_low = std::abs(std::remainder(a, kTwoPi)) < m.low_zone;
    const double a0 = std::remainder(a, kTwoPi);
    const bool on_top = std::abs(a0) >= contact_angle(world.table(), dx) - m.turned;
    const bool lifts_off = a0 * dx > 0 && (angle_ - a) * dx > 0 && on_top;
    const bool sweeps = sweeps_low(a, angle_, m.low_zone) || (starts_low && !lifts_off);
    // the figure that could touch the ball on the turn: the acting one, or
    // another figure of the rod standing over the ball (the acting figure
    // may be a neighbour coming from far away)
    int over = figure;
    risky_ = sweeps && figure_over_ball(world, rod, figure, m.clear_y);
    for (int f = 0; sweeps && !risky_ && f < world.table().rod_type(rod).figures; ++f)
      if (f != figure && figure_over_ball(world, rod, f, m.clear_y)) {
        over = f;
        risky_ = true;
      }
    // a raised figure whose way to the target passes the ball (the
    // goalkeeper's one figure going round it to push it back) moves there
    // first and turns at the target, beside the ball
    const double by = world.ball().y;
    const double target_slide = slide_to(world, rod, figure, y);
    const double from_y = world.figure_y(rod, figure);
    const double to_y = figure_y_at(world, rod, figure, target_slide);
    const bool crosses = world.ball_known() && std::abs(dx) <= rod_reach(world.table()) &&
                         (from_y - by) * (to_y - by) < 0;
    if (sweeps && !risky_ && !starts_low && crosses) {
      risky_ = true;
      aside_slide_ = target_slide;
      phase_ = Phase::Aside;
    } else if (risky_) {
      // aside on the side the figure is already on, if the travel allows it;
      // another figure goes aside on the side it ends on, so that moving
      // the turned rod back to the target does not sweep it through the ball
      double side = world.figure_y(rod, over) >= by ? 1.0 : -1.0;
      if (over != figure) {
        const double end = figure_y_at(world, rod, over, target_slide);
        side = end >= by ? 1.0 : -1.0;
      } else if (aside_side != 0) {
        side = aside_side > 0 ? 1.0 : -1.0;
      }
      double want = by + side * m.aside;
      double reach = figure_y_at(world, rod, over, slide_to(world, rod, over, want));
      if (std::abs(reach - by) < m.clear_y) want = by - side * m.aside;
      aside_slide_ = slide_to(world, rod, over, want);
      reach = figure_y_at(world, rod, over, aside_slide_);
      phase_ = Phase::Aside;
      // no room on either side (the end of the travel): turn where it is
      if (std::abs(reach - by) < m.clear_y) {
        risky_ = false;
        phase_ = Phase::Turn;
      }
    } else {
      phase_ = Phase::Turn;
    }
  }
  command.angle = angle_;
  switch (phase_) {
    case Phase::Aside:
      command.slide = aside_slide_;
      command.angle = a;  // no turning until the figure is clear of the ball
      if (std::abs(world.rod(rod).slide - command.slide) < m.aligned) phase_ = Phase::Turn;
      return false;
    case Phase::Turn:
      // turning in place beside the ball; with nothing in the way, move too
      command.slide = risky_ ? world.rod(rod).slide : slide_to(world, rod, figure, y);
      if (std::abs(a - angle_) < m.turned) phase_ = Phase::Back;
      return false;
    case Phase::Back:
    case Phase::There:
      command.slide = slide_to(world, rod, figure, y);
      phase_ = std::abs(world.rod(rod).slide - command.slide) < m.aligned ? Phase::There : Phase::Back;
      return phase_ == Phase::There;
    case Phase::Start:
      break;
  }
  return false;
}

}  // namespace kicker
