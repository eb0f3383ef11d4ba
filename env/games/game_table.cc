#include "kicker/env/games/game_table.h"

#include <cmath>
#include <limits>

#include "kicker/env/world/geometry.h"

namespace kicker {

namespace {
// the opponent keeps every figure turned up: no opponent rod touches the ball
class FiguresUp final : public OpponentPolicy {
 public:
  explicit FiguresUp(double up) : up_(up) {}
  void reset(std::uint64_t) override {}
  void act(const Observation& view, RodCommands& commands) override {
    for (int r = 0; r < kRodsPerTeam; ++r) {
      commands[r] = RodCommand{};
      commands[r].slide = view.rods[r].slide;
      commands[r].angle = up_;
    }
  }

 private:
  double up_;
};
}  // namespace

GameTable::GameTable(const GameTableConfig& config)
    : config_(config), sim_(config.sim), world_(config.sim.table, config.world) {
  sim_.set_opponent(std::make_shared<FiguresUp>(config_.actions.angles.up));
}

void GameTable::reset(std::uint64_t seed, RodRole rod) {
  rod_ = rod;
  sim_.reset(seed);
  world_.reset();
  const double up = config_.actions.angles.up;
  for (int r = 0; r < kRodsPerTeam; ++r) {
    RodRole role = static_cast<RodRole>(r);
    double angle = role == rod ? 0.0 : up;
    sim_.place_rod(Team::Robot, role, 0.0, angle);
    sim_.place_rod(Team::Opponent, role, 0.0, up);
    commands_[r] = RodCommand{};
    commands_[r].angle = angle;
  }
  // park the ball out of the way until the trial places it
  sim_.place_ball({0.0, 0.0, table().ball.radius});
}

void GameTable::roll_ball(Vec2 p, Vec2 v) {
  const double r = table().ball.radius;
  // rolling without slipping: v = ω × (r ẑ)
  sim_.place_ball({p.x, p.y, r}, {v.x, v.y, 0.0}, {-v.y / r, v.x / r, 0.0});
}

void GameTable::pass(double speed, double target_y, double min_distance, double release_offset) {
  const TableConfig& t = table();
  const double x_rod = rod_x(t, Team::Robot, rod_);
  // the nearest opponent rod at least min_distance ahead of the playing rod
  double from = std::numeric_limits<double>::infinity();
  for (int r = 0; r < kRodsPerTeam; ++r) {
    double x = rod_x(t, Team::Opponent, static_cast<RodRole>(r));
    if (x - x_rod >= min_distance - 1e-9 && x < from) from = x;
  }
  if (!std::isfinite(from)) from = 0.5 * t.field.length - t.ball.radius;
  // released just in front of the passing rod, aimed at target_y on the rod
  Vec2 p{from - release_offset, target_y};
  Vec2 d{x_rod - p.x, 0.0};
  double len = std::hypot(d.x, d.y);
  roll_ball(p, {speed * d.x / len, speed * d.y / len});
}

ActionStatus GameTable::cycle(AtomicAction* action) {
  world_.update(sim_.read());
  ActionStatus status = ActionStatus::Running;
  if (action) status = action->tick(world_, commands_);
  sim_.write(commands_);
  return status;
}

}  // namespace kicker
