#include "kicker/agents/calibration/roll_reference.h"

#include <cmath>
#include <memory>
#include <numbers>

#include "kicker/agents/calibration/ball_fit.h"
#include "kicker/agents/calibration/figures_up.h"
#include "kicker/env/sim/sim_table.h"

namespace kicker {

double simulated_roll_deceleration(const SimConfig& config, const CalibrationConfig& calibration) {
  SimTable sim(config);
  const RodCommands up_commands = lift_figures(sim);
  const CalibrationConfig::Roll& r = calibration.roll;
  const double radius = config.table.ball.radius;
  // rolling without slipping: ω_y = v / r
  sim.place_ball({r.x0, r.y, radius}, {r.speed, 0, 0}, {0, r.speed / radius, 0});
  RollWindow all;
  const int cycles = static_cast<int>(std::lround(r.seconds / config.control_period));
  for (int k = 0; k < cycles; ++k) {
    sim.write(up_commands);
    const BallState b = sim.ball();
    all.push_back({sim.time(), b.position.x, b.position.y});
  }
  CalibrationConfig::Ball one = calibration.ball;
  one.window_frames = static_cast<int>(all.size());
  one.residual_factor = 1e9;
  return fit_ball_rolls({all}, one).deceleration.value;
}

}  // namespace kicker
