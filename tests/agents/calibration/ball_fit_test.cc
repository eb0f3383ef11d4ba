// The ball-only fit: free rolls of a known deceleration, seen by a camera
// of known noise, give both back within their uncertainty; a window with a
// kick in it is left out; a simulated roll on the default table
// decelerates as a rolling sphere does (a = 5 μ g / 7 r).
#include "kicker/agents/calibration/ball_fit.h"

#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "kicker/agents/calibration/roll_reference.h"
#include "kicker/env/world/paths.h"

namespace kicker {
namespace {

// `n` rolls of 25 frames at 50 Hz, decelerating at `d` along random directions
std::vector<RollWindow> synthetic_rolls(int n, double d, double noise, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> angle(0, 2 * std::numbers::pi), speed(0.4, 1.2), pos(-0.2, 0.2);
  std::normal_distribution<double> e(0, noise);
  std::vector<RollWindow> out;
  for (int k = 0; k < n; ++k) {
    const double a = angle(rng), v = speed(rng), x0 = pos(rng), y0 = pos(rng);
    RollWindow w;
    for (int i = 0; i < 25; ++i) {
      const double t = 0.02 * i, s = v * t - 0.5 * d * t * t;
      w.push_back({100.0 * k + t, x0 + s * std::cos(a) + e(rng), y0 + s * std::sin(a) + e(rng)});
    }
    out.push_back(w);
  }
  return out;
}

TEST(BallFit, KnownRollsGiveTheirDecelerationAndNoiseBack) {
  const CalibrationConfig::Ball config;
  const BallFit fit = fit_ball_rolls(synthetic_rolls(200, 0.15, 0.002, 3), config);
  EXPECT_EQ(fit.candidates, 200);
  EXPECT_GT(fit.windows, 180);  // the cut at 1.6 × the median rms keeps nearly every clean window
  EXPECT_NEAR(fit.deceleration.value, 0.15, 3 * fit.deceleration.sigma);
  EXPECT_LT(fit.deceleration.sigma, 0.015);
  EXPECT_GT(fit.deceleration.sigma, 0.0);
  EXPECT_NEAR(fit.noise.value, 0.002, 0.0001);
}

TEST(BallFit, AWindowWithAKickIsLeftOut) {
  CalibrationConfig::Ball config;
  std::vector<RollWindow> rolls = synthetic_rolls(50, 0.15, 0.002, 4);
  // a kick half way: 2.5 m/s more along x from frame 12
  for (std::size_t i = 12; i < 25; ++i) rolls[7][i].x += 0.05 * static_cast<double>(i - 11);
  const BallFit fit = fit_ball_rolls(rolls, config);
  EXPECT_EQ(fit.windows, fit.candidates - 1);
  EXPECT_NEAR(fit.deceleration.value, 0.15, 3 * fit.deceleration.sigma);
}

TEST(BallFit, NoRollsFitNothing) {
  const BallFit fit = fit_ball_rolls({}, CalibrationConfig::Ball{});
  EXPECT_FALSE(fit.deceleration.ok());
  EXPECT_FALSE(fit.noise.ok());
}

TEST(RollReference, TheDefaultTableRollsAsARollingSphereWithItsRollingFriction) {
  const SimConfig sim = SimConfig::load(data_path("configs/sim.json"));
  const CalibrationConfig calibration = CalibrationConfig::load(data_path("configs/calibration.json"));
  const double d = simulated_roll_deceleration(sim, calibration);
  const double mu = sim.table.contacts.ball_field.friction[2], r = sim.table.ball.radius;
  EXPECT_NEAR(d, 5.0 * mu * 9.81 / (7.0 * r), 0.1 * d);
}

}  // namespace
}  // namespace kicker
