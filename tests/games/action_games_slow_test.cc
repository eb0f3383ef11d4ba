// The chapter 7.1 reproduction at the README's trial counts (label `slow`):
// LockFast by speed class as in Fig. 7.1, measured on 200 seeded passes.
#include "kicker/env/games/action_games.h"

#include <gtest/gtest.h>

namespace kicker {
namespace {

std::filesystem::path config(const char* name) {
  return std::filesystem::path(KICKER_SOURCE_DIR) / "configs" / name;
}

TEST(ActionGamesSlow, LockFastIsAtLeast95PercentBelowHalfAMetrePerSecondAndFallsWithSpeed) {
  GameTableConfig c;
  c.sim = SimConfig::load(config("sim.json"));
  c.world = WorldModelConfig::load(config("world.json"));
  c.actions = ActionConfig::load(config("actions.json"));
  GameTable table(c);
  GameOptions o;
  o.trials = 200;
  o.seed = 1;
  GameResult r = play_game(table, GameConfig::load(config("games.json")), o);
  ASSERT_EQ(r.speed_classes.size(), 4u);
  auto rate = [](const SpeedClassCount& s) { return s.trials ? double(s.successes) / s.trials : 0.0; };
  EXPECT_GE(rate(r.speed_classes[0]), 0.95);
  EXPECT_GT(rate(r.speed_classes[0]), rate(r.speed_classes[3]) + 0.5);
  EXPECT_GE(rate(r.speed_classes[1]), rate(r.speed_classes[3]));
}

}  // namespace
}  // namespace kicker
