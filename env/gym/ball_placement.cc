#include "kicker/env/gym/ball_placement.h"

#include <algorithm>
#include <cmath>

#include "kicker/env/world/geometry.h"

namespace kicker {

BallPlacementConfig BallPlacementConfig::read(const JsonConfig::Node& n, const TableConfig& t) {
  BallPlacementConfig c;
  const double still = t.speed_classes.still, slow = t.speed_classes.slow;
  c.y_margin = n.number("y_margin", 0.0, 0.05);
  c.lock_dx = n.number("lock_dx", t.bands.kickable, t.bands.lock_outer);
  c.kickable_dx = n.number("kickable_dx", 0.0, t.bands.kickable);
  c.locked_angle = n.number("locked_angle", 0.0, 0.5 * M_PI);
  c.figure_clearance = n.number("figure_clearance", 0.0, 0.2);
  c.approach_gap = n.number("approach_gap", 0.0, 0.05);
  c.low_speed = n.numbers<2>("low_speed", still, slow);
  if (c.low_speed[0] > c.low_speed[1]) n.fail("low_speed", "needs lo <= hi");
  c.rolling_speed = n.numbers<2>("rolling_speed", still, slow);
  if (c.rolling_speed[0] > c.rolling_speed[1]) n.fail("rolling_speed", "needs lo <= hi");
  c.opponent_dx = n.number("opponent_dx", 0.0, t.bands.lock_outer);
  c.watch_cycles = n.integer("watch_cycles", 0, 100);
  return c;
}

namespace {

// the y interval of a robot rod's region (team frame), goalkeeper folded
std::array<double, 2> region_interval(const TableConfig& t, RodRole rod, Region r) {
  const double w = t.regions.width;
  const int i = static_cast<int>(r);
  double lo = (i - 2.5) * w, hi = (i - 1.5) * w;
  const bool outer_lo = r == Region::Right1 || (rod == RodRole::Goalkeeper && r == Region::Right0);
  const bool outer_hi = r == Region::Left1 || (rod == RodRole::Goalkeeper && r == Region::Left0);
  if (outer_lo) lo = -1.0;
  if (outer_hi) hi = 1.0;
  return {lo, hi};
}

// the slide (within the travel) that keeps every figure of the rod farthest
// from y, up to `clearance`; the nearest such slide to 0 among equals
double slide_clear_of(const TableConfig& t, RodRole rod, double y, double clearance) {
  const RodTypeConfig& rt = t.rod_type(rod);
  double best = 0, best_gap = -1;
  const int steps = 64;
  for (int k = 0; k <= steps; ++k) {
    const double s = -rt.travel + 2 * rt.travel * k / steps;
    double gap = 1e9;
    for (int f = 0; f < rt.figures; ++f) gap = std::min(gap, std::abs(figure_y(t, rod, f, s) - y));
    gap = std::min(gap, clearance);
    if (gap > best_gap + 1e-12 || (std::abs(gap - best_gap) <= 1e-12 && std::abs(s) < std::abs(best))) {
      best_gap = gap;
      best = s;
    }
  }
  return best;
}

}  // namespace

std::optional<BallPlacement> place_ball_for(MdpState target, const TableConfig& t, const BallPlacementConfig& c,
                                            std::mt19937_64& rng, std::string* why) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const StateInfo& info = state_info(target);
  const double r = t.ball.radius;
  auto fail = [&](const std::string& what) -> std::optional<BallPlacement> {
    if (why) *why = what;
    return std::nullopt;
  };
  BallPlacement p;
  p.target = target;
  if (info.set == StateSet::Goal) return fail("a goal state has no placement");

  if (info.set == StateSet::OpponentStart) {
    // OpponentDefender stands for the opponent's goalkeeper and defender
    RodRole rod = *info.rod;
    if (rod == RodRole::Defender && u(rng) < 0.5) rod = RodRole::Goalkeeper;
    p.opponent_rod = rod;
    std::array<double, 2> reach = figures_y_reach(t, rod, c.y_margin);
    const double y_own = reach[0] + (reach[1] - reach[0]) * u(rng);  // the opponent's frame
    // in front of it (its +x is the world's −x), mirrored into the world frame
    const double x = rod_x(t, Team::Opponent, rod) - c.opponent_dx;
    p.position = {x, -y_own, t.rest_height(x, -y_own)};
    return p;
  }

  // a robot rod's region state
  const RodRole rod = *info.rod;
  const std::array<double, 2> reach = figures_y_reach(t, rod, c.y_margin);
  const std::array<double, 2> region = region_interval(t, rod, *info.region);
  const double lo = std::max(reach[0], region[0] + c.y_margin), hi = std::min(reach[1], region[1] - c.y_margin);
  if (lo > hi)
    return fail(std::string("region ") + region_name(*info.region) + " lies outside the " +
                "reach of the rod's figures (narrowed by y_margin)");
  const double y = lo + (hi - lo) * u(rng);
  const double x_rod = rod_x(t, Team::Robot, rod);
  const double side_random = u(rng) < 0.5 ? -1.0 : 1.0;
  BallPlacement::RodPose pose;
  pose.rod = rod;
  pose.slide = slide_clear_of(t, rod, y, c.figure_clearance);
  pose.angle = 0;
  auto still_at = [&](double dx) { p.position = {x_rod + dx, y, r}; };
  switch (info.kind) {
    case StateKind::NegativeLock:
    case StateKind::PositiveLock: {
      const double side = info.kind == StateKind::PositiveLock ? 1.0 : -1.0;
      still_at(side * c.lock_dx);
      pose.slide = slide_for(t, rod, figure_for(t, rod, y), y);
      pose.angle = side * c.locked_angle;
      break;
    }
    case StateKind::NegativeLockStill:
    case StateKind::PositiveLockStill:
      still_at((info.kind == StateKind::PositiveLockStill ? 1.0 : -1.0) * c.lock_dx);
      break;
    case StateKind::KickableStill:
    case StateKind::Still:
      still_at(side_random * c.kickable_dx);
      break;
    case StateKind::LowSpeed: {
      still_at(side_random * c.kickable_dx);
      // along the rod, away from the nearest figure
      double nearest = 1e9, dir = 1;
      for (int f = 0; f < t.rod_type(rod).figures; ++f) {
        const double d = y - figure_y(t, rod, f, pose.slide);
        if (std::abs(d) < nearest) {
          nearest = std::abs(d);
          dir = d >= 0 ? 1.0 : -1.0;
        }
      }
      const double v = c.low_speed[0] + (c.low_speed[1] - c.low_speed[0]) * u(rng);
      p.velocity = {0, dir * v, 0};
      p.angular_velocity = {-dir * v / r, 0, 0};
      break;
    }
    case StateKind::Rolling: {
      // from just outside a lock band, across the rod towards its axis
      p.position = {x_rod + side_random * (t.bands.lock_outer + c.approach_gap), y, r};
      const double v = c.rolling_speed[0] + (c.rolling_speed[1] - c.rolling_speed[0]) * u(rng);
      const double vx = -side_random * v;
      p.velocity = {vx, 0, 0};
      p.angular_velocity = {0, vx / r, 0};
      break;
    }
    default:
      return fail("no placement for this kind of state");
  }
  p.position.z = t.rest_height(p.position.x, p.position.y);
  p.rod = pose;
  // a ball at rest is watched until the world model has it still
  if (p.velocity.x == 0 && p.velocity.y == 0) p.watch_cycles = c.watch_cycles;
  if (info.set == StateSet::KickStart) p.start_in = StateSet::KickStart;
  return p;
}

void apply_placement(const BallPlacement& p, SimTable& sim) {
  if (p.rod) sim.place_rod(Team::Robot, p.rod->rod, p.rod->slide, p.rod->angle);
  sim.place_ball(p.position, p.velocity, p.angular_velocity);
}

}  // namespace kicker
