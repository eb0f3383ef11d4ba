#include "kicker/env/actions/block_actions.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "kicker/env/actions/rod_motion.h"
#include "kicker/env/world/geometry.h"

namespace kicker {

double block_y(const WorldModel& world, RodRole rod, double horizon) {
  if (!world.ball_known()) return 0.0;
  std::optional<double> t = world.time_to_x(world.rod_x(rod));
  double y = world.ball().y;
  if (t && *t <= horizon) y = world.ball_in(*t).y;
  // the ball stays on the field: fold predictions at the side walls
  const double half = 0.5 * world.table().field.width - world.table().ball.radius;
  if (y > half) y = 2 * half - y;
  if (y < -half) y = -2 * half - y;
  return std::clamp(y, -half, half);
}

ActionStatus DefaultAction::tick(const WorldModel& world, RodCommands& commands) {
  RodCommand& c = commands[static_cast<int>(rod())];
  c = RodCommand{};
  c.slide = 0;
  c.angle = angle_nearest(world.rod(rod()).angle, 0.0);
  bool there = std::abs(world.rod(rod()).slide) < config_.motion.aligned &&
               std::abs(world.rod(rod()).angle - c.angle) < config_.motion.turned;
  return there ? ActionStatus::Done : ActionStatus::Running;
}

ActionStatus Block::tick(const WorldModel& world, RodCommands& commands) {
  RodCommand& c = commands[static_cast<int>(rod())];
  c = RodCommand{};
  double y = block_y(world, rod(), config_.block.horizon);
  int f = figure_for(world.table(), rod(), y, world.figure(rod()));
  c.slide = slide_to(world, rod(), f, y);
  c.angle = angle_nearest(world.rod(rod()).angle, 0.0);
  if (soft_) c.torque_limit = config_.block.soft_torque;
  return ActionStatus::Running;
}

ActionStatus BlockAtPos::tick(const WorldModel& world, RodCommands& commands) {
  RodCommand& c = commands[static_cast<int>(rod())];
  c = RodCommand{};
  int f = figure_for(world.table(), rod(), y_, world.figure(rod()));
  c.slide = slide_to(world, rod(), f, y_);
  c.angle = angle_nearest(world.rod(rod()).angle, 0.0);
  bool there = std::abs(world.rod(rod()).slide - c.slide) < config_.motion.aligned;
  return there ? ActionStatus::Done : ActionStatus::Running;
}

ActionStatus Clear::tick(const WorldModel& world, RodCommands& commands) {
  RodCommand& c = commands[static_cast<int>(rod())];
  c = RodCommand{};
  c.slide = world.rod(rod()).slide;
  c.angle = angle_nearest(world.rod(rod()).angle, config_.angles.up);
  bool there = std::abs(world.rod(rod()).angle - c.angle) < config_.motion.turned;
  return there ? ActionStatus::Done : ActionStatus::Running;
}

ActionStatus ClearAtPos::tick(const WorldModel& world, RodCommands& commands) {
  RodCommand& c = commands[static_cast<int>(rod())];
  c = RodCommand{};
  const TableConfig& t = world.table();
  const RodTypeConfig& r = t.rod_type(rod());
  // the reachable slide that keeps every figure farthest from y
  double best_slide = 0, best_gap = -1;
  const int samples = 64;
  for (int i = 0; i <= samples; ++i) {
    double s = -r.travel + 2 * r.travel * i / samples;
    double gap = std::numeric_limits<double>::infinity();
    for (int f = 0; f < r.figures; ++f)
      gap = std::min(gap, std::abs(kicker::figure_y(t, rod(), f, s) - y_));
    if (gap > best_gap) {
      best_gap = gap;
      best_slide = s;
    }
  }
  c.slide = best_slide;
  c.angle = angle_nearest(world.rod(rod()).angle, 0.0);
  bool there = std::abs(world.rod(rod()).slide - c.slide) < config_.motion.aligned;
  return there ? ActionStatus::Done : ActionStatus::Running;
}

ActionStatus DoNothing::tick(const WorldModel&, RodCommands&) {
  // the command of the previous cycle stays (callers keep RodCommands)
  return ActionStatus::Running;
}

}  // namespace kicker
