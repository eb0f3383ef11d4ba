#include "kicker/env/games/game_field.h"

#include <cmath>
#include <limits>

namespace kicker {

void GameField::pass(double speed, double target_y, double min_distance, double release_offset) {
  const TableConfig& t = table();
  const double x_rod = rod_x(t, Team::Robot, rod());
  // the nearest opponent rod at least min_distance ahead of the playing rod
  double from = std::numeric_limits<double>::infinity();
  for (int r = 0; r < kRodsPerTeam; ++r) {
    const double x = rod_x(t, Team::Opponent, static_cast<RodRole>(r));
    if (x - x_rod >= min_distance - 1e-9 && x < from) from = x;
  }
  if (!std::isfinite(from)) from = 0.5 * t.field.length - t.ball.radius;
  // released just in front of the passing rod, aimed at target_y on the rod
  const Vec2 p{from - release_offset, target_y};
  const Vec2 d{x_rod - p.x, 0.0};
  const double len = std::hypot(d.x, d.y);
  roll_ball(p, {speed * d.x / len, speed * d.y / len});
}

}  // namespace kicker
