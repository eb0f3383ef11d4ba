// The chapter 7.1 reproduction on the defender (label `slow`): the targets of
// the fidelity table (configs/fidelity.json, docs/fidelity.md) at its trial
// counts, on seed 1 of `kicker game`.
#include "kicker/env/games/action_games.h"

#include <gtest/gtest.h>

#include <fstream>

#include "../world/world_test_util.h"

#include "kicker/env/sim/mjcf_writer.h"

namespace kicker {
namespace {

using test::config_path;

GameTableConfig table_config() {
  GameTableConfig c;
  c.sim = SimConfig::load(config_path("sim.json"));
  c.world = WorldModelConfig::load(config_path("world.json"));
  c.actions = ActionConfig::load(config_path("actions.json"));
  return c;
}

GameResult play_on(const GameTableConfig& c, GameKind kind, int trials, RodRole rod = RodRole::Defender) {
  GameTable table(c);
  GameOptions o;
  o.kind = kind;
  o.rod = rod;
  o.trials = trials;
  o.seed = 1;
  return play_game(table, GameConfig::load(config_path("games.json")), o);
}

GameResult play(GameKind kind, int trials) { return play_on(table_config(), kind, trials); }

// the defender's pass games within ±10 points of the thesis (Fig. 7.2–7.4:
// 90, 60 and 40 %), as configs/fidelity.json judges them, at its 60 trials
TEST(ActionGamesSlow, PassParallelReachesTheNextRegionWithinTenPointsOfTheThesis) {
  EXPECT_GE(play(GameKind::PassParallel, 60).rate(), 0.80);
}

TEST(ActionGamesSlow, PassShortBackReachesTheOtherLockBandWithinTenPointsOfTheThesis) {
  const double rate = play(GameKind::PassShortBack, 60).rate();
  EXPECT_GE(rate, 0.50);
  EXPECT_LE(rate, 0.70);
}

// The defender's 60 % leans on the table: its back lock band ends on the
// corner ramps, which roll a ball passed back too fast into it again. On
// flat corners it falls far; behind the midfield's and the attacker's back
// bands lies open field, and their rates stay. This is the premise on which
// configs/fidelity.json rules the thesis's figure out on those two rods.
TEST(ActionGamesSlow, PassShortBackOnTheDefenderLeansOnTheCornerRampsWhichTheMidfieldAndAttackerLack) {
  const GameTableConfig ramps = table_config();
  GameTableConfig flat = ramps;
  flat.sim.table.field.corner_ramp_height = 0;
  test::ScratchDir dir;
  flat.sim.model_file = dir.path() / "flat_corners.xml";
  std::ofstream(flat.sim.model_file) << table_mjcf(flat.sim.table);
  const int trials = 120;
  const double defender = play_on(ramps, GameKind::PassShortBack, trials).rate();
  const double defender_flat = play_on(flat, GameKind::PassShortBack, trials).rate();
  EXPECT_GE(defender - defender_flat, 0.25) << defender << " with the ramps, " << defender_flat << " without";
  for (RodRole rod : {RodRole::Midfield, RodRole::Attacker}) {
    const double with = play_on(ramps, GameKind::PassShortBack, trials, rod).rate();
    const double without = play_on(flat, GameKind::PassShortBack, trials, rod).rate();
    EXPECT_NEAR(with, without, 0.05) << rod_role_name(rod);
  }
}

TEST(ActionGamesSlow, PassLongBackBringsTheBallFromTheWallToTheCentreWithinTenPointsOfTheThesis) {
  const double rate = play(GameKind::PassLongBack, 60).rate();
  EXPECT_GE(rate, 0.30);
  EXPECT_LE(rate, 0.50);
}

// Table 7.1 (Touch 76 : 3, LockSlow 29 : 11) within ±10 points
TEST(ActionGamesSlow, TouchAndLockSlowAreWithinTenPointsOfTable71) {
  GameResult r = play(GameKind::Touch, 60);
  int touches = r.touch_success + r.touch_failure;
  int locks = r.lockslow_success + r.lockslow_failure;
  ASSERT_GT(touches, 20);
  ASSERT_GT(locks, 20);
  EXPECT_GE(double(r.touch_success) / touches, 76.0 / 79.0 - 0.10);
  EXPECT_NEAR(double(r.lockslow_success) / locks, 29.0 / 40.0, 0.10);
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
