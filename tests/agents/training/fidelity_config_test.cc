// configs/fidelity.json: the project's targets load; a bad or unknown key
// is a ConfigError naming the file and the key.
#include "kicker/agents/training/fidelity_config.h"

#include <cmath>

#include <gtest/gtest.h>

#include "../../world/world_test_util.h"

namespace kicker {
namespace {

nlohmann::json project_config() { return test::read_json(test::config_path("fidelity.json")); }

// loads `j` written to a scratch file and returns the ConfigError's message
std::string error_of(const nlohmann::json& j) {
  test::ScratchDir dir;
  test::write_json(dir / "fidelity.json", j);
  return test::config_error_of([&] { FidelityConfig::load(dir / "fidelity.json"); });
}

TEST(FidelityConfig, TheProjectTargetsLoad) {
  const FidelityConfig c = FidelityConfig::load(test::config_path("fidelity.json"));
  EXPECT_DOUBLE_EQ(c.defender_tolerance, 0.10);
  EXPECT_DOUBLE_EQ(c.other_rods_tolerance, 0.15);
  EXPECT_DOUBLE_EQ(c.lockfast_slow_min, 0.95);
  EXPECT_DOUBLE_EQ(c.passshortback_thesis, 0.60);
  EXPECT_EQ(c.touch_thesis, (std::array<int, 2>{76, 3}));
  EXPECT_EQ(c.lockslow_thesis, (std::array<int, 2>{29, 11}));
  EXPECT_EQ(c.height_opponent, "blocked");
  EXPECT_EQ(c.table73_opponent, "clear");
  EXPECT_EQ(c.table73_serve, ServeMode::PassToAttacker);
  EXPECT_TRUE(c.table73_small_game);  // the thesis's Dribble modules had learned in its small game
  EXPECT_EQ(c.goals, 40);  // the thesis played to 10; 40 give its figures per 10 with half the spread
  EXPECT_DOUBLE_EQ(c.decision_tree.seconds, 172);
  EXPECT_DOUBLE_EQ(c.single_dribble.kicks, 11);
}

TEST(FidelityConfig, EachActionGamePlaysEnoughTrialsThatItsIntervalLiesWithinTheTolerance) {
  const FidelityConfig c = FidelityConfig::load(test::config_path("fidelity.json"));
  // a rate's 95 % interval at the worst case p = 0.5: 1.96 * sqrt(p (1 - p) / n)
  const double half_width = 1.96 * std::sqrt(0.25 / c.trials);
  EXPECT_LT(half_width, c.defender_tolerance);
  nlohmann::json j = project_config();
  j["action_games"]["trials"] = 0;
  EXPECT_CONTAINS(error_of(j), test::key_of("action_games.trials"));
}

TEST(FidelityConfig, TableSevenThreeIsPlayedByTheCommittedPretrainedTables) {
  const FidelityConfig c = FidelityConfig::load(test::config_path("fidelity.json"));
  for (const std::string& t : {c.table73_combined_table, c.table73_single_table}) {
    ASSERT_FALSE(t.empty());
    EXPECT_TRUE(std::filesystem::is_regular_file(test::source_dir() / t)) << t;
  }
}

TEST(FidelityConfig, AnUnknownKeyIsRejectedNamingFileAndKey) {
  nlohmann::json j = project_config();
  j["ball_height"]["flights"]["max_per_minut"] = 0.5;
  const std::string msg = error_of(j);
  EXPECT_CONTAINS(msg, "fidelity.json");
  EXPECT_CONTAINS(msg, "ball_height.flights.max_per_minut");
}

TEST(FidelityConfig, ARulingOutOnTheDefenderOrWithoutAReasonIsRejectedByName) {
  nlohmann::json j = project_config();
  j["action_games"]["ruled_out"]["passlongback"]["defender"] = "a reason";
  std::string msg = error_of(j);
  EXPECT_CONTAINS(msg, test::key_of("action_games.ruled_out.passlongback.defender"));
  EXPECT_CONTAINS(msg, "thesis's");
  j = project_config();
  j["action_games"]["ruled_out"]["passshortback"]["midfield"] = "";
  msg = error_of(j);
  EXPECT_CONTAINS(msg, test::key_of("action_games.ruled_out.passshortback.midfield"));
  EXPECT_CONTAINS(msg, "reason");
}

TEST(FidelityConfig, AValueOutOfRangeIsRejectedNamingFileAndKey) {
  nlohmann::json j = project_config();
  j["action_games"]["tolerance"]["defender"] = 1.5;
  const std::string msg = error_of(j);
  EXPECT_CONTAINS(msg, "fidelity.json");
  EXPECT_CONTAINS(msg, test::key_of("action_games.tolerance.defender"));
}

TEST(FidelityConfig, AMissingKeyAndAnUnknownOpponentAreRejectedByName) {
  nlohmann::json j = project_config();
  j["table_7_3"]["thesis"].erase("clear_model");
  EXPECT_CONTAINS(error_of(j), "table_7_3.thesis.clear_model");
  j = project_config();
  j["table_7_3"]["opponent"] = "striker";
  const std::string msg = error_of(j);
  EXPECT_CONTAINS(msg, test::key_of("table_7_3.opponent"));
  EXPECT_CONTAINS(msg, "striker");
}

TEST(FidelityConfig, TableSevenThreesActionsAreTheSmallGamesOrAll) {
  nlohmann::json j = project_config();
  j["table_7_3"]["actions"] = "all";
  test::ScratchDir dir;
  test::write_json(dir / "fidelity.json", j);
  EXPECT_FALSE(FidelityConfig::load(dir / "fidelity.json").table73_small_game);
  j["table_7_3"]["actions"] = "kick_only";
  const std::string msg = error_of(j);
  EXPECT_CONTAINS(msg, test::key_of("table_7_3.actions"));
  EXPECT_CONTAINS(msg, "kick_only");
}

TEST(FidelityConfig, TableCountsMustBeWholeNumbers) {
  nlohmann::json j = project_config();
  j["action_games"]["touch_thesis"] = {76.5, 3};
  EXPECT_CONTAINS(error_of(j), test::key_of("action_games.touch_thesis"));
}

}  // namespace
}  // namespace kicker
