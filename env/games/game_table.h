// GameTable: the simulated table as the action games use it (thesis
// §6.2.2): a SimTable, the robot's WorldModel fed only from what the robot
// senses, the rods' commands kept from cycle to cycle, and the opponent's
// pass that starts most games. Ground truth (the sim's ball) is used only
// to set trials up and to check outcomes, never by the actions.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <random>

#include "kicker/env/actions/action_config.h"
#include "kicker/env/actions/atomic_action.h"
#include "kicker/env/sim/sim_table.h"
#include "kicker/env/world/world_model.h"

namespace kicker {

struct GameTableConfig {
  SimConfig sim;
  WorldModelConfig world;
  ActionConfig actions;
};

class GameTable {
 public:
  explicit GameTable(const GameTableConfig& config);

  // a new trial: the table reset with `seed`, every rod but `rod` (and every
  // opponent rod) turned up out of the ball's way
  void reset(std::uint64_t seed, RodRole rod);
  // the opponent rod nearest to `rod` that is at least `min_distance` ahead
  // of it in x releases a rolling ball towards it (world frame)
  void pass(double speed, double target_y, double min_distance, double release_offset);
  // the ball rolling (or at rest) at p with velocity v (world frame)
  void roll_ball(Vec2 p, Vec2 v);

  // one 20 ms cycle: observe, update the world model, let `action` (if any)
  // write its rod's command, send the commands; returns the action's status
  ActionStatus cycle(AtomicAction* action);

  const WorldModel& world() const { return world_; }
  SimTable& sim() { return sim_; }
  const SimTable& sim() const { return sim_; }
  const ActionConfig& actions() const { return config_.actions; }
  const TableConfig& table() const { return sim_.table(); }
  RodCommands& commands() { return commands_; }
  double time() const { return sim_.time(); }
  RodRole rod() const { return rod_; }

 private:
  GameTableConfig config_;
  SimTable sim_;
  WorldModel world_;
  RodCommands commands_{};
  RodRole rod_ = RodRole::Defender;
};

}  // namespace kicker
