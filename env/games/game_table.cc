#include "kicker/env/games/game_table.h"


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

void place_rolling_ball(SimTable& sim, Vec2 p, Vec2 v) {
  const double r = sim.table().ball.radius;
  // rolling without slipping: v = ω × (r ẑ)
  sim.place_ball({p.x, p.y, r}, {v.x, v.y, 0.0}, {-v.y / r, v.x / r, 0.0});
}

void GameTable::roll_ball(Vec2 p, Vec2 v) { place_rolling_ball(sim_, p, v); }

void GameTable::place_rod(RodRole rod, double angle) {
  sim_.place_rod(Team::Robot, rod, 0.0, angle);
  commands_[static_cast<int>(rod)].angle = angle;
}

FieldBall GameTable::ball() const {
  const BallState b = sim_.ball();
  return {{b.position.x, b.position.y}, b.position.z, {b.velocity.x, b.velocity.y}};
}

ActionStatus GameTable::cycle(AtomicAction* action) {
  world_.update(sim_.read());
  ActionStatus status = ActionStatus::Running;
  if (action) status = action->tick(world_, commands_);
  sim_.write(commands_);
  return status;
}

}  // namespace kicker
