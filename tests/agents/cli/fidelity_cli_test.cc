// kicker fidelity: a short run prints valid JSON with a judged row for
// every figure of the three parts and the count of targets met; usage
// errors name the option.
#include <gtest/gtest.h>

#include <set>

#include <nlohmann/json.hpp>

#include "../../world/world_test_util.h"
#include "cli_args.h"
#include "commands.h"
#include "kicker/env/games/plots.h"

namespace kicker {
namespace {

int run(std::vector<std::string> args) {
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  return cli::cmd_fidelity(static_cast<int>(argv.size()), argv.data());
}

TEST(FidelityCli, AShortRunPrintsJsonWithEveryRowJudged) {
  test::ScratchDir dir;
  const auto png = dir.path() / "fidelity.png";
  testing::internal::CaptureStdout();
  const int rc = run({"--rod", "defender", "--trials", "2", "--minutes", "0.1", "--goals", "1", "--json", "--plot",
                      png.string()});
  const std::string out = testing::internal::GetCapturedStdout();
  ASSERT_EQ(rc, 0);
  const nlohmann::json j = nlohmann::json::parse(out);
  std::set<std::string> keys;
  int targets = 0, met = 0;
  for (const nlohmann::json& r : j["rows"]) {
    keys.insert(r["key"].get<std::string>());
    for (const char* field : {"part", "group", "name", "measured", "target", "thesis_text", "verdict", "met"})
      EXPECT_TRUE(r.contains(field)) << r.dump();
    if (r["verdict"] != "-") ++targets;
    met += r["met"].get<bool>();
  }
  EXPECT_EQ(j["targets"], targets);
  EXPECT_EQ(j["targets_met"], met);
  // every game on the defender, the ball height and the four selectors of Table 7.3
  for (const char* key : {"defender.lockfast.slow", "defender.lockfast.fast", "defender.passparallel.success",
                          "defender.passshortback.success", "defender.passlongback.success", "defender.touch.touch",
                          "defender.touch.lockslow", "defender.kickimmediately.kicked",
                          "defender.kickslow.left.intended", "defender.kickslow.left.wrong_side",
                          "defender.kickslow.right.intended", "defender.kickslow.right.wrong_side",
                          "defender.kickfast.left.intended", "defender.kickfast.left.wrong_side",
                          "defender.kickfast.right.intended", "defender.kickfast.right.wrong_side",
                          "ball_height.low_fraction", "ball_height.flights_per_minute",
                          "ball_height.high_or_out_per_hour", "ball_height.overruled_share", "ball_height.max_height",
                          "table_7_3.decision_tree.seconds", "table_7_3.decision_tree.kicks",
                          "table_7_3.clear_model.seconds", "table_7_3.clear_model.kicks",
                          "table_7_3.combined_dribble.seconds", "table_7_3.combined_dribble.kicks",
                          "table_7_3.single_dribble.seconds", "table_7_3.single_dribble.kicks"})
    EXPECT_TRUE(keys.count(key)) << key;
  EXPECT_EQ(j["action_games"].size(), 8u);
  EXPECT_EQ(j["table_7_3"].size(), 4u);
  EXPECT_GE(j["ball_height"]["sim_seconds"].get<double>(), 6.0 - 1e-9);
  // Table 7.3's tables: the fidelity config's pretrained ones unless told
  const std::string combined = j["table_7_3"][2]["source"], single = j["table_7_3"][3]["source"];
  EXPECT_NE(combined.find("assets/tables/blocked_combined_30h.table (learning on while it plays)"), std::string::npos)
      << combined;
  EXPECT_NE(single.find("assets/tables/blocked_single_30h.table (learning on while it plays)"), std::string::npos)
      << single;
  EXPECT_GT(read_plot_png(png).width, 0);
}

TEST(FidelityCli, RodAndAllTogetherAreAUsageError) {
  EXPECT_THROW(run({"--rod", "defender", "--all"}), cli::UsageError);
  try {
    run({"--rod", "striker"});
    FAIL() << "expected a UsageError";
  } catch (const cli::UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("--rod"), std::string::npos) << e.what();
  }
  EXPECT_THROW(run({"--trials", "0"}), cli::UsageError);
  EXPECT_THROW(run({"--minutes", "0"}), cli::UsageError);
}

}  // namespace
}  // namespace kicker
