// The fidelity rows of each part, from results made up here (no
// simulation): which figure is judged against which target, the rod's
// tolerance, the aimed kicks' two rules, and Table 7.3 without a goal.
#include "kicker/agents/training/fidelity.h"

#include <gtest/gtest.h>

#include "../../world/world_test_util.h"

namespace kicker {
namespace {

FidelityConfig targets() { return FidelityConfig::load(test::config_path("fidelity.json")); }

// a copy: the rows are often a temporary
FidelityRow row(const std::vector<FidelityRow>& rows, const std::string& key) {
  for (const FidelityRow& r : rows)
    if (r.key == key) return r;
  throw std::runtime_error("no row " + key);
}

GameResult game(GameKind kind, RodRole rod, int trials, int successes) {
  GameResult r;
  r.options.kind = kind;
  r.options.rod = rod;
  r.trials = trials;
  r.successes = successes;
  return r;
}

TEST(Fidelity, APassGameIsJudgedWithinTheDefendersToleranceOnTheDefender) {
  // PassShortBack, thesis 60 %: the defender within ±10 points, the others ±15
  const GameResult d = game(GameKind::PassShortBack, RodRole::Defender, 20, 15);  // 75 %
  EXPECT_EQ(row(action_game_rows(d, targets()), "defender.passshortback.success").verdict, Verdict::Missed);
  const GameResult a = game(GameKind::PassShortBack, RodRole::Goalkeeper, 20, 15);
  const FidelityRow& r = row(action_game_rows(a, targets()), "goalkeeper.passshortback.success");
  EXPECT_EQ(r.verdict, Verdict::Met);
  EXPECT_DOUBLE_EQ(*r.thesis, 0.60);
  EXPECT_EQ(r.detail, "(15/20)");
}

TEST(Fidelity, APassGameWhoseStartTheRodCannotReachIsRuledOutByGeometryNotJudged) {
  GameResult gk = game(GameKind::PassLongBack, RodRole::Goalkeeper, 60, 60);  // 100 %: outside 25-55 %
  gk.moved_start = GameResult::MovedStart{Region::Left1, Region::Left0};
  gk.reach_y = 0.095;
  gk.start_cell = RegionCell{RodRole::Goalkeeper, Region::Middle, Band::PositiveLock};
  const FidelityRow& r = row(action_game_rows(gk, targets()), "goalkeeper.passlongback.success");
  EXPECT_EQ(r.verdict, Verdict::RuledOut);
  EXPECT_CONTAINS(r.ruled_out, "Left1");
  EXPECT_CONTAINS(r.ruled_out, "0.095 m");
  EXPECT_CONTAINS(r.ruled_out, "played from Left0");
  EXPECT_CONTAINS(r.ruled_out, "locks landing in Middle");
  EXPECT_EQ(std::string(verdict_name(r.verdict)), "geometry");
  // the defender is the thesis's own rod: never ruled out
  GameResult d = game(GameKind::PassLongBack, RodRole::Defender, 60, 60);
  d.moved_start = GameResult::MovedStart{Region::Left1, Region::Left0};
  EXPECT_EQ(row(action_game_rows(d, targets()), "defender.passlongback.success").verdict, Verdict::Missed);
  // reached starts are judged as usual
  const GameResult a = game(GameKind::PassLongBack, RodRole::Attacker, 60, 60);
  EXPECT_EQ(row(action_game_rows(a, targets()), "attacker.passlongback.success").verdict, Verdict::Missed);
}

TEST(Fidelity, APassGameTheTargetsRuleOutOnARodIsShownAsGeometryWithItsReason) {
  // configs/fidelity.json: PassShortBack on the midfield and the attacker,
  // with open field behind their back lock bands
  const FidelityConfig c = targets();
  for (RodRole rod : {RodRole::Midfield, RodRole::Attacker}) {
    const GameResult g = game(GameKind::PassShortBack, rod, 240, 63);
    const FidelityRow& r = row(action_game_rows(g, c), std::string(rod_role_name(rod)) + ".passshortback.success");
    EXPECT_EQ(r.verdict, Verdict::RuledOut);
    EXPECT_CONTAINS(r.ruled_out, "corner ramps");
    EXPECT_DOUBLE_EQ(*r.measured, 63.0 / 240);  // still shown
  }
  // only where the targets say so: the same rate on the goalkeeper is missed
  const GameResult gk = game(GameKind::PassShortBack, RodRole::Goalkeeper, 240, 63);
  EXPECT_EQ(row(action_game_rows(gk, c), "goalkeeper.passshortback.success").verdict, Verdict::Missed);
}

TEST(Fidelity, LockFastIsJudgedBySpeedClass) {
  GameResult r = game(GameKind::LockFast, RodRole::Defender, 40, 0);
  r.speed_classes = {{"< 0.5 m/s", 0, 0.5, 20, 19},  // 95 %: met
                     {"0.5-0.9 m/s", 0.5, 0.9, 5, 1},
                     {"0.9-1.3 m/s", 0.9, 1.3, 0, 0},
                     {"> 1.3 m/s", 1.3, 1e9, 5, 2}};  // 40 %: above 20 %
  const std::vector<FidelityRow> rows = action_game_rows(r, targets());
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(row(rows, "defender.lockfast.slow").verdict, Verdict::Met);
  EXPECT_EQ(row(rows, "defender.lockfast.fast").verdict, Verdict::Missed);
  EXPECT_EQ(row(rows, "defender.lockfast.fast").thesis_string(), "rare");
  EXPECT_EQ(rows[1].verdict, Verdict::NoTarget);
  EXPECT_EQ(rows[2].verdict, Verdict::NoTarget);
}

TEST(Fidelity, LockFastOnTheOtherRodsIsJudgedFivePointsWider) {
  // their tolerance (15 points) is five wider than the defender's (10)
  GameResult r = game(GameKind::LockFast, RodRole::Midfield, 40, 0);
  r.speed_classes = {{"< 0.5 m/s", 0, 0.5, 20, 18},  // 90 %: met (the defender needs 95 %)
                     {"0.5-0.9 m/s", 0.5, 0.9, 5, 1},
                     {"0.9-1.3 m/s", 0.9, 1.3, 0, 0},
                     {"> 1.3 m/s", 1.3, 1e9, 20, 5}};  // 25 %: met (the defender's bound is 20 %)
  std::vector<FidelityRow> rows = action_game_rows(r, targets());
  EXPECT_EQ(row(rows, "midfield.lockfast.slow").verdict, Verdict::Met);
  EXPECT_EQ(row(rows, "midfield.lockfast.fast").verdict, Verdict::Met);
  r.speed_classes[0].successes = 17, r.speed_classes[3].successes = 6;  // 85 %, 30 %
  rows = action_game_rows(r, targets());
  EXPECT_EQ(row(rows, "midfield.lockfast.slow").verdict, Verdict::Missed);
  EXPECT_EQ(row(rows, "midfield.lockfast.fast").verdict, Verdict::Missed);
}

TEST(Fidelity, TouchAndLockSlowAreJudgedAgainstTable71) {
  GameResult r = game(GameKind::Touch, RodRole::Defender, 40, 0);
  r.touch_success = 38, r.touch_failure = 2;        // 95 % against 96 %
  r.lockslow_success = 20, r.lockslow_failure = 20;  // 50 % against 72.5 %
  const std::vector<FidelityRow> rows = action_game_rows(r, targets());
  EXPECT_EQ(row(rows, "defender.touch.touch").verdict, Verdict::Met);
  EXPECT_NEAR(*row(rows, "defender.touch.touch").thesis, 76.0 / 79.0, 1e-12);
  EXPECT_EQ(row(rows, "defender.touch.lockslow").verdict, Verdict::Missed);
}

TEST(Fidelity, AnAimedKickMustGoItsWayAndNotToTheOtherSideMoreThanForward) {
  GameResult r = game(GameKind::KickFast, RodRole::Midfield, 20, 12);
  r.kick_left = {10, 7, 1, 2, 0};   // 70 % intended; 2 wrong against 1 forward
  r.kick_right = {10, 5, 3, 1, 1};  // 50 % intended; 1 wrong against 3 forward
  const std::vector<FidelityRow> rows = action_game_rows(r, targets());
  EXPECT_EQ(row(rows, "midfield.kickfast.left.intended").verdict, Verdict::Met);
  EXPECT_EQ(row(rows, "midfield.kickfast.left.wrong_side").verdict, Verdict::Missed);
  EXPECT_EQ(row(rows, "midfield.kickfast.right.intended").verdict, Verdict::Missed);
  EXPECT_EQ(row(rows, "midfield.kickfast.right.wrong_side").verdict, Verdict::Met);
  // no kicks to one side: no data, not a pass
  r.kick_left = {};
  EXPECT_EQ(row(action_game_rows(r, targets()), "midfield.kickfast.left.intended").verdict, Verdict::NoData);
  EXPECT_EQ(row(action_game_rows(r, targets()), "midfield.kickfast.left.wrong_side").verdict, Verdict::NoData);
}

TEST(Fidelity, BallHeightFiguresAreJudgedAgainstTheirLimits) {
  BallHeightStats s;
  s.cycles = 3000;  // one simulated minute
  s.seconds = 60;
  s.cycles_above_low = 30;  // 1 %: at the limit
  s.flights = 1;            // 1 a minute: above 0.5
  s.high_or_out = 0;
  s.max_height = 0.04;
  const std::vector<FidelityRow> rows = ball_height_rows(s, targets());
  EXPECT_EQ(row(rows, "ball_height.low_fraction").verdict, Verdict::Met);
  EXPECT_EQ(row(rows, "ball_height.flights_per_minute").verdict, Verdict::Missed);
  EXPECT_EQ(row(rows, "ball_height.high_or_out_per_hour").verdict, Verdict::Met);
  EXPECT_EQ(row(rows, "ball_height.overruled_share").verdict, Verdict::NoData);  // no goal perceived
  EXPECT_EQ(row(rows, "ball_height.max_height").verdict, Verdict::NoTarget);
}

TEST(Fidelity, Table73IsJudgedWithinAFactorOfTheThesisAndNoGoalIsNoData) {
  Table73Run run{"decision_tree", "decision tree", "", targets().decision_tree, {}};
  run.stats.goals_for = 10;
  run.stats.sim_seconds = 300;  // within 86-344 s
  run.stats.kicks = 150;        // above 134
  std::vector<FidelityRow> rows = table73_rows(run, targets());
  EXPECT_EQ(row(rows, "table_7_3.decision_tree.seconds").verdict, Verdict::Met);
  EXPECT_EQ(row(rows, "table_7_3.decision_tree.kicks").verdict, Verdict::Missed);
  EXPECT_EQ(row(rows, "table_7_3.decision_tree.seconds").detail, "");
  run.stats = PlayStats{};
  run.stats.sim_seconds = 600;
  rows = table73_rows(run, targets());
  EXPECT_EQ(row(rows, "table_7_3.decision_tree.seconds").verdict, Verdict::NoData);
  EXPECT_EQ(row(rows, "table_7_3.decision_tree.kicks").verdict, Verdict::NoData);
}

TEST(Fidelity, LockFastBoundsMustBeSpeedClassBoundsOfTheGames) {
  FidelityConfig c = targets();
  GameConfig games = GameConfig::load(test::config_path("games.json"));
  EXPECT_NO_THROW(check_speed_classes(c, games));
  c.lockfast_slow_below = 0.4;
  const std::string msg = test::config_error_of([&] { check_speed_classes(c, games); });
  EXPECT_CONTAINS(msg, "fidelity.json");
  EXPECT_CONTAINS(msg, test::key_of("action_games.lockfast.slow_below"));
}

TEST(Fidelity, LockFastPlaysTheTrialsOfAGameInEachSpeedClass) {
  GameConfig games = GameConfig::load(test::config_path("games.json"));
  ASSERT_EQ(games.speed_classes.size(), 3u);  // four classes: below, between, above the bounds
  EXPECT_EQ(action_game_trials(games, GameKind::LockFast, 60), 240);
  EXPECT_EQ(action_game_trials(games, GameKind::PassShortBack, 60), 60);
  EXPECT_EQ(action_game_trials(games, GameKind::Touch, 1), 1);
}

}  // namespace
}  // namespace kicker
