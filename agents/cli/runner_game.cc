#include "runner_game.h"

#include <cmath>
#include <cstdio>
#include <thread>

namespace kicker::cli {

RunnerGame::RunnerGame(Runner& runner, const RunnerConfig& config, const GameConfig& games, const Clock& clock,
                       GameStage stage, const std::atomic<bool>& stop)
    : runner_(runner), config_(config), games_(games), clock_(clock), stage_(std::move(stage)), stop_(stop),
      world_(config.table, config.world) {
  runner_.set_controller(this);
}

RunnerGame::~RunnerGame() { runner_.set_controller(nullptr); }

bool RunnerGame::update(const Observation& obs, RodCommands& commands) {
  world_.update(obs);
  status_ = action_ ? action_->tick(world_, commands_) : ActionStatus::Running;
  commands = commands_;
  return true;
}

ActionStatus RunnerGame::cycle(AtomicAction* action) {
  // stopped: no more cycles, the trial under way ends at once
  if (stop_.load()) return ActionStatus::Failed;
  action_ = action;
  runner_.cycle();
  action_ = nullptr;
  if (stage_.between) stage_.between();
  // on a real-time clock, one cycle per period as Runner::run keeps it
  if (clock_.real_time()) {
    using namespace std::chrono;
    const auto period = duration_cast<steady_clock::duration>(duration<double>(config_.period));
    const auto now = steady_clock::now();
    next_ = next_ ? *next_ + period : now + period;
    if (*next_ > now) std::this_thread::sleep_until(*next_);
    else next_ = now;  // late: keep the period from here
  }
  return status_;
}

void RunnerGame::settle(double seconds) {
  const int cycles = static_cast<int>(std::lround(seconds / config_.period));
  for (int k = 0; k < cycles && !stop_.load(); ++k) cycle(nullptr);
}

void RunnerGame::reset(std::uint64_t, RodRole rod) {
  rod_ = rod;
  if (stage_.park_ball) stage_.park_ball();
  world_.reset();
  // every rod but the playing one turned up, the playing one vertical and centred
  const double up = config_.actions.angles.up;
  for (int r = 0; r < kRodsPerTeam; ++r) {
    commands_[r] = RodCommand{};
    commands_[r].angle = static_cast<RodRole>(r) == rod ? 0.0 : up;
  }
  settle(games_.settle_seconds);
  trial_start_ = world_.time();
}

void RunnerGame::place_rod(RodRole rod, double angle) {
  RodCommand& c = commands_[static_cast<int>(rod)];
  c = RodCommand{};
  c.angle = angle;
  settle(games_.settle_seconds);
}

void RunnerGame::roll_ball(Vec2 p, Vec2 v) {
  if (stage_.place_ball) {
    stage_.place_ball(p, v);
    return;
  }
  // the real table: the operator passes or places the ball; the trial goes
  // on once the camera sees it so (moving towards the rod, or lying still)
  const bool still = std::hypot(v.x, v.y) < 1e-9;
  std::fprintf(stderr, still ? "game: place the ball still at (%.2f, %.2f) m\n"
                             : "game: pass the ball from (%.2f, %.2f) m towards the rod at %.1f m/s\n",
               p.x, p.y, std::hypot(v.x, v.y));
  const int cycles = static_cast<int>(std::lround(games_.operator_seconds / config_.period));
  for (int k = 0; k < cycles && !stop_.load(); ++k) {
    cycle(nullptr);
    if (!world_.ball_known()) continue;
    if (still ? world_.situation().speed == SpeedClass::Still : world_.ball_velocity().x < -0.1) return;
  }
}

FieldBall RunnerGame::ball() const {
  if (stage_.truth) return stage_.truth();
  // the robot's own estimate: what the real table's referee has
  return {world_.ball(), 0.0, world_.ball_velocity()};
}

bool RunnerGame::ball_out_of_play() const {
  if (stage_.out_of_play) return stage_.out_of_play();
  return !world_.ball_known();  // the real table: the ball gone from the camera's view
}

}  // namespace kicker::cli
