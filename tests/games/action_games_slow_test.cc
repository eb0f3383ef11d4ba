// The chapter 7.1 reproduction at the fidelity page's trial counts (label `slow`):
// the targets of the fidelity table, on its seeds and counts (docs/fidelity.md).
#include "kicker/env/games/action_games.h"

#include <gtest/gtest.h>

#include "../world/world_test_util.h"

namespace kicker {
namespace {

using test::config_path;

GameResult play(GameKind kind, int trials) {
  GameTableConfig c;
  c.sim = SimConfig::load(config_path("sim.json"));
  c.world = WorldModelConfig::load(config_path("world.json"));
  c.actions = ActionConfig::load(config_path("actions.json"));
  GameTable table(c);
  GameOptions o;
  o.kind = kind;
  o.trials = trials;
  o.seed = 1;
  return play_game(table, GameConfig::load(config_path("games.json")), o);
}

TEST(ActionGamesSlow, PassParallelReachesTheNextRegionAtLeast85Percent) {
  EXPECT_GE(play(GameKind::PassParallel, 40).rate(), 0.85);
}

TEST(ActionGamesSlow, PassShortBackReachesTheOtherLockBandAtLeast55Percent) {
  EXPECT_GE(play(GameKind::PassShortBack, 40).rate(), 0.55);
}

TEST(ActionGamesSlow, PassLongBackBringsTheBallFromTheWallToTheCentreAtLeast35Percent) {
  EXPECT_GE(play(GameKind::PassLongBack, 40).rate(), 0.35);
}

TEST(ActionGamesSlow, TouchSucceedsAtLeast90PercentAndLockSlow70Percent) {
  GameResult r = play(GameKind::Touch, 40);
  int touches = r.touch_success + r.touch_failure;
  int locks = r.lockslow_success + r.lockslow_failure;
  ASSERT_GT(touches, 20);
  ASSERT_GT(locks, 20);
  EXPECT_GE(double(r.touch_success) / touches, 0.9);
  EXPECT_GE(double(r.lockslow_success) / locks, 0.7);
}

TEST(ActionGamesSlow, LockFastIsAtLeast95PercentBelowHalfAMetrePerSecondAndFallsWithSpeed) {
  GameResult r = play(GameKind::LockFast, 200);
  ASSERT_EQ(r.speed_classes.size(), 4u);
  auto rate = [](const SpeedClassCount& s) { return s.trials ? double(s.successes) / s.trials : 0.0; };
  EXPECT_GE(rate(r.speed_classes[0]), 0.95);
  EXPECT_GT(rate(r.speed_classes[0]), rate(r.speed_classes[3]) + 0.5);
  EXPECT_GE(rate(r.speed_classes[1]), rate(r.speed_classes[3]));
}

}  // namespace
}  // namespace kicker
