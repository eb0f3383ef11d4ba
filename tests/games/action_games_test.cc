// The action games on the simulated table, seeded: what they measure is
// what docs/fidelity.md reports. Small trial counts here; the
// full runs are in action_games_slow_test.cc (label `slow`).
#include "kicker/env/games/action_games.h"

#include <gtest/gtest.h>

#include "../world/world_test_util.h"

#include "kicker/env/world/geometry.h"
#include "kicker/env/world/paths.h"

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

GameResult play(GameKind kind, int trials, std::uint64_t seed, RodRole rod = GameOptions{}.rod) {
  GameTable table(table_config());
  GameOptions o;
  o.kind = kind;
  o.rod = rod;
  o.trials = trials;
  o.seed = seed;
  return play_game(table, GameConfig::load(config_path("games.json")), o);
}

// the attacker's figure holding a ball in Left0 has 30 mm of travel left
// towards the middle: its PassParallel starts in Left1
TEST(ActionGames, ARodWhoseFiguresCannotPassFromTheSharedStartStartsElsewhere) {
  const GameConfig c = GameConfig::load(config_path("games.json"));
  EXPECT_EQ(c.start(GameKind::PassParallel, RodRole::Defender), Region::Left0);
  EXPECT_EQ(c.start(GameKind::PassParallel, RodRole::Attacker), Region::Left1);
  EXPECT_EQ(c.start(GameKind::PassShortBack, RodRole::Attacker), c.shortback_start);
}

// PassShortBack's foot slips off the ball only after 20-30 mm of travel:
// a figure with less left towards the middle passes the other way
TEST(ActionGames, PassShortBackTurnsFromTheMiddleWhenTheFigureHasNoTravelLeftThatWay) {
  const GameConfig c = GameConfig::load(config_path("games.json"));
  const TableConfig t = TableConfig::load(config_path("table.json"));
  const double end = t.rod_type(RodRole::Attacker).travel;
  // the attacker's outer figure locking in Left0, its rod near the end of its travel
  const double ball_y = figure_y(t, RodRole::Attacker, 2, -end + 0.01);
  ASSERT_GT(ball_y, 0.0);
  ASSERT_LT(0.01, c.shortback_travel);
  EXPECT_EQ(pass_direction(c, t, GameKind::PassShortBack, RodRole::Attacker, ball_y, -end + 0.01), PassDirection::Left);
  EXPECT_EQ(pass_direction(c, t, GameKind::PassParallel, RodRole::Attacker, ball_y, -end + 0.01), PassDirection::Right)
      << "the other passes still go towards the middle";
  // room enough towards the middle: towards the middle, on either side
  EXPECT_EQ(pass_direction(c, t, GameKind::PassShortBack, RodRole::Defender, 0.13, 0.0), PassDirection::Right);
  EXPECT_EQ(pass_direction(c, t, GameKind::PassShortBack, RodRole::Defender, -0.13, 0.0), PassDirection::Left);
}

TEST(ActionGames, GameNamesRoundTrip) {
  for (int i = 0; i < kGameKinds; ++i)
    EXPECT_EQ(game_from_name(game_name(static_cast<GameKind>(i))), static_cast<GameKind>(i));
  EXPECT_FALSE(game_from_name("lockslow").has_value());
}

TEST(ActionGames, LockFastCatchesSlowPassesAndRarelyFastOnes) {
  GameResult r = play(GameKind::LockFast, 60, 5);
  ASSERT_EQ(r.trials, 60);
  ASSERT_EQ(r.speed_classes.size(), 4u);
  const SpeedClassCount& slow = r.speed_classes.front();
  const SpeedClassCount& fast = r.speed_classes.back();
  // the trials take the speed classes in turn (15 each, give or take the
  // balls that slow down into the next class before they arrive)
  for (const SpeedClassCount& k : r.speed_classes) EXPECT_GE(k.trials, 10) << k.label;
  // Fig. 7.1: every lock below 0.5 m/s, rarely one above 1.3 m/s
  EXPECT_GE(static_cast<double>(slow.successes) / slow.trials, 0.85);
  EXPECT_LE(static_cast<double>(fast.successes) / fast.trials, 0.4);
}

TEST(ActionGames, TheSameSeedPlaysTheSameGames) {
  GameResult a = play(GameKind::LockFast, 8, 9), b = play(GameKind::LockFast, 8, 9);
  EXPECT_EQ(a.to_json().dump(), b.to_json().dump());
}

TEST(ActionGames, KickImmediatelyKicksTheBlockedBallForwardHard) {
  GameResult r = play(GameKind::KickImmediately, 10, 2);
  ASSERT_GE(r.trials, 8);
  EXPECT_GE(r.rate(), 0.8);
  EXPECT_GT(r.mean_kick_speed, 2.0);
}

TEST(ActionGames, AFastKickIsFasterThanASlowOne) {
  GameResult fast = play(GameKind::KickFast, 8, 4), slow = play(GameKind::KickSlow, 8, 4);
  ASSERT_GT(fast.mean_kick_speed, 0);
  ASSERT_GT(slow.mean_kick_speed, 0);
  EXPECT_GT(fast.mean_kick_speed, 1.5 * slow.mean_kick_speed);
}

// every aimed kick is counted once, by the side it aimed at: in the
// intended direction, forward, to the wrong side, or missed; the intended
// ones are the game's successes, and the named outcomes still add up
TEST(ActionGames, AimedKicksAreCountedBySideAimedAt) {
  for (GameKind kind : {GameKind::KickSlow, GameKind::KickFast}) {
    GameResult r = play(kind, 8, 6);
    ASSERT_GT(r.trials, 0) << game_name(kind);
    EXPECT_EQ(r.kick_left.kicks + r.kick_right.kicks, r.trials) << game_name(kind);
    for (const AimedKicks* a : {&r.kick_left, &r.kick_right})
      EXPECT_EQ(a->intended + a->forward + a->wrong_side + a->missed, a->kicks) << game_name(kind);
    EXPECT_EQ(r.kick_left.intended + r.kick_right.intended, r.successes) << game_name(kind);
    int missed = 0, forward = 0;
    for (auto& [name, n] : r.outcomes) {
      if (name == "missed") missed = n;
      if (name == "kicked forward") forward = n;
    }
    EXPECT_EQ(r.kick_left.missed + r.kick_right.missed, missed) << game_name(kind);
    EXPECT_EQ(r.kick_left.forward + r.kick_right.forward, forward) << game_name(kind);
    const nlohmann::json j = r.to_json();
    EXPECT_EQ(j["aimed"]["left"]["kicks"], r.kick_left.kicks);
    EXPECT_EQ(j["aimed"]["right"]["wrong_side"], r.kick_right.wrong_side);
  }
}

TEST(ActionGames, PassMapsCountEveryStayOfAReachedCell) {
  GameResult r = play(GameKind::PassParallel, 6, 3);
  ASSERT_GT(r.trials, 0);
  ASSERT_TRUE(r.start_cell.has_value());
  for (const CellCounts& c : r.cells) {
    EXPECT_EQ(c.reached, c.stay_short + c.stay_mid + c.stay_long) << cell_name(c.cell);
    EXPECT_LE(c.reached, r.trials);
  }
}

TEST(ActionGames, PassParallelMovesTheBallIntoTheNextRegion) {
  GameResult r = play(GameKind::PassParallel, 10, 3);
  ASSERT_GE(r.trials, 8);
  EXPECT_GE(r.rate(), 0.7);
}

TEST(ActionGames, PassShortBackRollsTheBallToTheOtherLockBand) {
  GameResult r = play(GameKind::PassShortBack, 10, 3);
  ASSERT_GE(r.trials, 8);
  // the rate (thesis ~60 %) is a fidelity target (`kicker fidelity`), met
  // on the defender and the goalkeeper, not yet on the midfield and the
  // attacker (docs/fidelity.md); here: the pass works at all
  EXPECT_GT(r.successes, 0);
}

// what the rod does after the pass, while the stays are counted: the
// figures turned up (the ball rolls), or the thesis's LockSlow that locks
// the ball again; anything else is named
TEST(ActionGames, AfterThePassTheRodLetsTheBallRollOrLocksItAgain) {
  test::ScratchDir dir;
  nlohmann::json j = test::read_json(config_path("games.json"));
  const double up = ActionConfig::load(config_path("actions.json")).angles.up;
  auto last_angle = [&](const char* after) {
    j["after_pass"] = after;
    test::write_json(dir / "games.json", j);
    GameTable table(table_config());
    GameOptions o;
    o.kind = GameKind::PassShortBack;
    o.trials = 2;
    o.seed = 3;
    play_game(table, GameConfig::load(dir / "games.json"), o);
    return std::abs(table.world().rod(o.rod).angle);
  };
  EXPECT_NEAR(last_angle("roll"), up, 0.05);
  EXPECT_LT(last_angle("lockslow"), up - 0.2) << "LockSlow holds its figure raised or pressed, not up";
  j["after_pass"] = "hold";
  test::write_json(dir / "games.json", j);
  const std::string msg = test::config_error_of([&] { GameConfig::load(dir / "games.json"); });
  EXPECT_CONTAINS(msg, test::key_of("after_pass"));
  EXPECT_CONTAINS(msg, "hold");
}

TEST(ActionGames, PassLongBackSometimesBringsTheBallFromTheWallToTheCentre) {
  GameResult r = play(GameKind::PassLongBack, 10, 3);
  ASSERT_GE(r.trials, 8);
  EXPECT_GE(r.rate(), 0.2);
  EXPECT_LE(r.rate(), 1.0);
}

// the thesis's PassLongBack starts at the wall (Left1, from 0.204 m); the
// goalkeeper's one figure reaches 0.1 m short of it, so its game starts in
// Left0 and says why
TEST(ActionGames, AStartNoFigureOfTheRodReachesIsMovedTowardsTheMiddleAndRecorded) {
  const GameResult gk = play(GameKind::PassLongBack, 2, 3, RodRole::Goalkeeper);
  ASSERT_TRUE(gk.moved_start.has_value());
  EXPECT_EQ(gk.moved_start->wanted, Region::Left1);
  EXPECT_EQ(gk.moved_start->played, Region::Left0);
  EXPECT_LT(gk.reach_y, 0.204 - 0.1 + 0.005);
  const GameResult d = play(GameKind::PassLongBack, 2, 3, RodRole::Defender);
  EXPECT_FALSE(d.moved_start.has_value());
  ASSERT_TRUE(d.start_cell.has_value());
  EXPECT_EQ(d.start_cell->region, Region::Left1);
}

TEST(ActionGames, TouchCountsBothActionsOfTable71) {
  GameResult r = play(GameKind::Touch, 6, 1);
  EXPECT_EQ(r.trials, 6);
  EXPECT_GT(r.touch_success + r.touch_failure, 0);
  // every game that locked ended with a LockSlow success
  EXPECT_EQ(r.successes, r.lockslow_success);
}

TEST(ActionGames, ThePlotIsWritten) {
  GameResult r = play(GameKind::LockFast, 4, 1);
  std::filesystem::path png = std::filesystem::temp_directory_path() / "kicker_lockfast_test.png";
  plot_game(r, TableConfig::load(config_path("table.json")), png);
  EXPECT_GT(std::filesystem::file_size(png), 1000u);
  std::filesystem::remove(png);
}

}  // namespace
}  // namespace kicker
