// Soak: 10⁶ RodEnv cycles (about 5.6 simulated hours) of random extreme
// actions — every rod slammed from end to end, spun to ±π and anywhere
// between, at full speed and full torque, new targets every few cycles.
// Every observation must be finite, and the ball inside the table or a goal
// in every cycle but those it leaves the table in (a real table loses a
// ball now and then: at most one escape per simulated hour). About 2
// minutes here (RodEnv runs about 11,000 cycles/s).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include "kicker/env/gym/rod_env.h"

namespace kicker {
namespace {

TEST(RodEnvSoak, AMillionCyclesOfRandomExtremeActionsStayFiniteAndOnTheTable) {
  RodEnvConfig config = RodEnvConfig::load(KICKER_SOURCE_DIR "/configs/rod_env.json");
  RodEnv env(config);
  const TableConfig& table = config.sim.table;
  const double half_x = 0.5 * table.field.length + table.field.goal_depth + table.ball.radius;
  const double half_y = 0.5 * table.field.width + table.ball.radius;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(-1, 1);
  std::uniform_int_distribution<int> hold(1, 8);
  auto extreme = [&](double lo, double hi) {
    const int k = static_cast<int>(rng() % 3);  // an end, the other end, or anywhere
    return k == 0 ? lo : k == 1 ? hi : lo + (hi - lo) * 0.5 * (1 + unit(rng));
  };
  std::vector<double> action(16);
  int left = 0;
  constexpr long kCycles = 1'000'000;
  long escapes = 0, outside = 0, non_finite = 0, episodes = 1, goals = 0;
  env.reset(1);
  for (long c = 0; c < kCycles; ++c) {
    if (left-- <= 0) {
      for (int i = 0; i < 4; ++i) {
        action[4 * i + 0] = extreme(-1, 1);
        action[4 * i + 1] = extreme(-std::numbers::pi, std::numbers::pi);
        action[4 * i + 2] = rng() % 4 ? 1.0 : 0.5 * (1 + unit(rng));
        action[4 * i + 3] = rng() % 4 ? 1.0 : 0.5 * (1 + unit(rng));
      }
      left = hold(rng);
    }
    const StepResult r = env.step(action);
    for (double v : r.observation) non_finite += !std::isfinite(v);
    const Vec3& b = r.info.true_ball.position;
    non_finite += !std::isfinite(b.x) + !std::isfinite(b.y) + !std::isfinite(b.z);
    const bool escaped = r.info.truncation == Truncation::OutOfPlay;
    escapes += escaped;
    if (!escaped && (std::abs(b.x) > half_x || std::abs(b.y) > half_y)) ++outside;
    goals += r.terminated;
    if (r.terminated || r.truncated) {
      env.reset();
      ++episodes;
    }
  }
  const double hours = static_cast<double>(kCycles) * config.sim.control_period / 3600.0;
  std::printf("%ld cycles (%.2f simulated hours), %ld episodes, %ld goals; escapes %ld (%.2f per hour); "
              "outside the table without escaping %ld; non-finite values %ld\n",
              kCycles, hours, episodes, goals, escapes, static_cast<double>(escapes) / hours, outside, non_finite);
  EXPECT_EQ(non_finite, 0);
  EXPECT_EQ(outside, 0);
  EXPECT_LE(escapes, static_cast<long>(std::floor(hours))) << "at most one escape per simulated hour";
}

}  // namespace
}  // namespace kicker
