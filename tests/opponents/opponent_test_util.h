// Shared set-up for the opponent tests: the project's configs, a SimTable
// whose opponent is one of the scripted models, the robot's rods out of the
// way, and the robot's emulated shot.
#pragma once

#include <cmath>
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

inline double up_angle() { return ActionConfig::load(config_dir() / "actions.json").angles.up; }

// every robot rod at slide 0, figures at `angle` (up: out of the ball's way)
inline RodCommands robot_rods(double angle) {
  RodCommands c{};
  for (RodCommand& r : c) {
    r = RodCommand{};
    r.angle = angle;
  }
  return c;
}

// a rolling (not slipping) ball at p with velocity v, world frame
inline void roll_ball(SimTable& sim, Vec2 p, Vec2 v) {
  const double r = sim.table().ball.radius;
  sim.place_ball({p.x, p.y, r}, {v.x, v.y, 0.0}, {-v.y / r, v.x / r, 0.0});
}

// a new trial: the table reset with `seed`, the robot's rods at
// `robot_angle`, the opponent's rods at `opponent_angle`, all centred, the
// ball at p (world frame), rolling with v
inline void start_trial(SimTable& sim, std::uint64_t seed, double robot_angle, Vec2 p, Vec2 v = {},
                        double opponent_angle = 0.0) {
  sim.reset(seed);
  for (int i = 0; i < kRodsPerTeam; ++i) {
    sim.place_rod(Team::Robot, static_cast<RodRole>(i), 0.0, robot_angle);
    sim.place_rod(Team::Opponent, static_cast<RodRole>(i), 0.0, opponent_angle);
  }
  roll_ball(sim, p, v);
}

inline double speed(const BallState& b) { return std::hypot(b.velocity.x, b.velocity.y); }

// The robot's shot, emulated: the ball lies still just in front of the
// robot's attacker at (robot attacker x + 10 mm, y) for `hold` seconds (the
// robot has it: every player sees it), then leaves rolling at `speed`
// towards `target` (world frame); the trial ends at a goal or `after`
// seconds later. The robot's rods stay turned up: only the opponent plays.
// (The robot's own Kick is not used: at 2-4 m/s it lifts the ball off the
// surface, over the 7 cm goal mouth; see the report of this change.)
struct ShotSpec {
  double y = 0;
  Vec2 target{0.6, 0.0};
  double speed = 3.5;
  double hold = 1.0;
  double after = 1.5;
};

inline GoalEvent robot_shot(SimTable& sim, std::uint64_t seed, const ShotSpec& s) {
  const double up = up_angle();
  const Vec2 from{rod_x(sim.table(), Team::Robot, RodRole::Attacker) + 0.01, s.y};
  start_trial(sim, seed, up, from);
  const RodCommands cmd = robot_rods(up);
  const int hold = static_cast<int>(std::lround(s.hold / sim.config().control_period));
  const int after = static_cast<int>(std::lround(s.after / sim.config().control_period));
  for (int k = 0; k < hold; ++k) sim.write(cmd);
  const double dx = s.target.x - from.x, dy = s.target.y - from.y, len = std::hypot(dx, dy);
  roll_ball(sim, from, {s.speed * dx / len, s.speed * dy / len});
  for (int k = 0; k < after && sim.goal() == GoalEvent::None; ++k) sim.write(cmd);
  return sim.goal();
}

}  // namespace kicker::test
