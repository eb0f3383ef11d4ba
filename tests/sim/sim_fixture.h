// Shared set-up for simulator tests: the project's own configs, with the
// camera's noise and dropped frames switched off unless a test wants them.
#pragma once

#include <cmath>
#include <memory>
#include <numbers>

#include "kicker/env/sim/sim_table.h"

namespace kicker::test {

inline SimConfig quiet_sim_config() {
  SimConfig c = SimConfig::load(KICKER_SOURCE_DIR "/configs/sim.json");
  c.camera.noise_sigma = 0;
  c.camera.drop_probability = 0;
  return c;
}

// every rod of a team turned up (figures horizontal), so the ball passes under
struct FiguresUp final : OpponentPolicy {
  void reset(std::uint64_t) override {}
  void act(const Observation&, RodCommands& c) override {
    for (RodCommand& r : c) {
      r = RodCommand{};
      r.angle = std::numbers::pi / 2;
    }
  }
};

inline RodCommands figures_up() {
  RodCommands c{};
  for (RodCommand& r : c) r.angle = std::numbers::pi / 2;
  return c;
}

// a table with every figure turned up, ball free to roll end to end
inline void clear_the_field(SimTable& sim) {
  for (int i = 0; i < kRodsPerTeam; ++i) {
    sim.place_rod(Team::Robot, static_cast<RodRole>(i), 0, std::numbers::pi / 2);
    sim.place_rod(Team::Opponent, static_cast<RodRole>(i), 0, std::numbers::pi / 2);
  }
  sim.set_opponent(std::make_shared<FiguresUp>());
}

// a rolling ball's spin for velocity (vx, vy)
inline Vec3 rolling_spin(double vx, double vy, double r) { return {-vy / r, vx / r, 0}; }

}  // namespace kicker::test
