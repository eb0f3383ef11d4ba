// RunnerGame: the action games (env/games) on the hardware runner. A
// GameField whose cycles are the Runner's own — read (camera, encoders) →
// the game's atomic action on a world model of its own → SafetySupervisor →
// write (CAN) — so the same counting as `kicker game` runs on the real table
// and on the virtual table, and writes the same JSON. The games never see
// the hardware: they see the world model, the rods' commands and the
// referee's view, as ros2_control's controllers see handles.
//
// What the simulator does at a trial's set-up, the stage does here: the
// virtual table puts the ball on the table itself (and its truth is the
// referee); on the real table the operator passes or places the ball when
// asked, and the referee is the robot's own world model.
//
//   RunnerGame game(runner, config, games, clock, stage, stop);
//   GameResult r = play_game(game, games, options, watch);
#pragma once

#include <atomic>
#include <chrono>
#include <functional>
#include <optional>

#include "kicker/env/games/action_games.h"
#include "kicker/hardware/runner/runner.h"

namespace kicker::cli {

struct GameStage {
  // the virtual table: the ball rolling at p with v (world frame), set in
  // the simulation; empty on the real table (the operator is asked)
  std::function<void(Vec2 p, Vec2 v)> place_ball;
  // the virtual table: the ball taken off the table between trials
  std::function<void()> park_ball;
  // the virtual table's truth: the ball, a goal since the last park, out of play
  std::function<FieldBall()> truth;
  std::function<bool()> goal, out_of_play;
  // after every cycle (the virtual table's advance(), the console's boundary)
  std::function<void()> between;
};

class RunnerGame final : public GameField, private RunnerController {
 public:
  RunnerGame(Runner& runner, const RunnerConfig& config, const GameConfig& games, const Clock& clock,
             GameStage stage, const std::atomic<bool>& stop);
  ~RunnerGame() override;  // the Player plays again
  RunnerGame(const RunnerGame&) = delete;
  RunnerGame& operator=(const RunnerGame&) = delete;

  void reset(std::uint64_t seed, RodRole rod) override;
  void roll_ball(Vec2 p, Vec2 v) override;
  void place_rod(RodRole rod, double angle) override;
  ActionStatus cycle(AtomicAction* action) override;

  const WorldModel& world() const override { return world_; }
  RodCommands& commands() override { return commands_; }
  const ActionConfig& actions() const override { return config_.actions; }
  const TableConfig& table() const override { return config_.table; }
  RodRole rod() const override { return rod_; }
  double period() const override { return config_.period; }
  double trial_time() const override { return world_.time() - trial_start_; }
  FieldBall ball() const override;
  bool goal() const override { return stage_.goal && stage_.goal(); }
  bool ball_out_of_play() const override;
  bool stopped() const override { return stop_.load(); }

 private:
  bool update(const Observation& obs, RodCommands& commands) override;
  void settle(double seconds);  // cycles without an action, the rods going to their commands

  Runner& runner_;
  const RunnerConfig& config_;
  const GameConfig& games_;
  const Clock& clock_;
  GameStage stage_;
  const std::atomic<bool>& stop_;
  WorldModel world_;
  RodCommands commands_{};
  AtomicAction* action_ = nullptr;
  ActionStatus status_ = ActionStatus::Running;
  RodRole rod_ = RodRole::Defender;
  double trial_start_ = 0;
  std::optional<std::chrono::steady_clock::time_point> next_;  // real time: the next cycle's start
};

}  // namespace kicker::cli
