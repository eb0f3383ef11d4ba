// Shared set-up for the opponent tests: the project's configs, a SimTable
// whose opponent is one of the scripted models, and the robot's rods.
#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include "kicker/env/actions/action_config.h"
#include "kicker/env/opponents/opponent_models.h"
#include "kicker/env/opponents/registry.h"
#include "kicker/env/sim/sim_table.h"
#include "kicker/env/world/world_model.h"

namespace kicker::test {

inline std::filesystem::path config_dir() {
  return std::filesystem::path(KICKER_SOURCE_DIR) / "configs";
}

inline SimConfig sim_config() { return SimConfig::load(config_dir() / "sim.json"); }

// every robot rod at slide 0, figures at `angle` (up = out of the ball's way)
inline RodCommands robot_rods(double angle) {
  RodCommands c{};
  for (RodCommand& r : c) {
    r = RodCommand{};
    r.angle = angle;
  }
  return c;
}

// a new trial: the table reset, the robot's rods at `robot_angle`, the
// opponent's rods centred and hanging, the ball at rest at p (world frame)
// or rolling with v
inline void start_trial(SimTable& sim, std::uint64_t seed, double robot_angle, Vec2 p, Vec2 v = {}) {
  sim.reset(seed);
  for (int i = 0; i < kRodsPerTeam; ++i) {
    sim.place_rod(Team::Robot, static_cast<RodRole>(i), 0.0, robot_angle);
    sim.place_rod(Team::Opponent, static_cast<RodRole>(i), 0.0, 0.0);
  }
  const double r = sim.table().ball.radius;
  sim.place_ball({p.x, p.y, r}, {v.x, v.y, 0.0}, {-v.y / r, v.x / r, 0.0});
}

}  // namespace kicker::test
