// GameTable: the simulated table as the action games use it (thesis
// §6.2.2), a GameField: a SimTable, the robot's WorldModel fed only from
// what the robot senses, the rods' commands kept from cycle to cycle, and
// the opponent's pass that starts most games. Ground truth (the sim's ball)
// is used only to set trials up and to check outcomes, never by the actions.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <random>

#include "kicker/env/actions/action_config.h"
#include "kicker/env/actions/atomic_action.h"
#include "kicker/env/games/game_field.h"
#include "kicker/env/sim/sim_table.h"
#include "kicker/env/world/world_model.h"

namespace kicker {

struct GameTableConfig {
  SimConfig sim;
  WorldModelConfig world;
  ActionConfig actions;
};

// the ball rolling without slipping (or at rest) at p with velocity v on `sim` (world frame)
void place_rolling_ball(SimTable& sim, Vec2 p, Vec2 v);

class GameTable final : public GameField {
 public:
  explicit GameTable(const GameTableConfig& config);

  // a new trial: the table reset with `seed`, every rod but `rod` (and every
  // opponent rod) turned up out of the ball's way
  void reset(std::uint64_t seed, RodRole rod) override;
  void roll_ball(Vec2 p, Vec2 v) override;
  void place_rod(RodRole rod, double angle) override;
  // one 20 ms cycle: observe, update the world model, let `action` (if any)
  // write its rod's command, send the commands; returns the action's status
  ActionStatus cycle(AtomicAction* action) override;

  const WorldModel& world() const override { return world_; }
  SimTable& sim() { return sim_; }
  const SimTable& sim() const { return sim_; }
  const ActionConfig& actions() const override { return config_.actions; }
  const TableConfig& table() const override { return sim_.table(); }
  RodCommands& commands() override { return commands_; }
  double time() const { return sim_.time(); }
  double trial_time() const override { return sim_.time(); }
  double period() const override { return sim_.config().control_period; }
  RodRole rod() const override { return rod_; }
  FieldBall ball() const override;
  bool goal() const override { return sim_.goal() != GoalEvent::None; }
  bool ball_out_of_play() const override { return sim_.ball_out_of_play(); }

 private:
  GameTableConfig config_;
  SimTable sim_;
  WorldModel world_;
  RodCommands commands_{};
  RodRole rod_ = RodRole::Defender;
};

}  // namespace kicker
