// kicker table map (Fig. 7.6): a state-action pair's learned transitions as
// counts and probabilities, printed, as JSON and drawn on the table; bad
// names are refused naming them.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "../../world/world_test_util.h"
#include "cli_args.h"
#include "commands.h"
#include "kicker/agents/adp/table_file.h"
#include "kicker/env/games/plots.h"

namespace kicker {
namespace {

// a table whose OpponentAttacker went 3 times to OpponentDefender, once
// into the own goal and 4 times to the defender's middle lock
std::filesystem::path small_table(const test::ScratchDir& dir) {
  MdpModel model(DribbleForm::Combined);
  AdpAgent agent(model, AdpConfig::load(test::config_path("adp.json")), Rewards{}, 1);
  const MdpState s = *state_from_name("OpponentAttacker");
  const MdpAction a = to_action(BasicAction::SoftBlock);
  auto add = [&](const char* next, int n) {
    for (int i = 0; i < n; ++i) agent.observe(Transition{Module::Opponent, s, a, *state_from_name(next), 1, 0, false});
  };
  add("OpponentDefender", 3);
  add("OwnGoal", 1);
  add("DefenderMiddleNegativeLock", 4);
  const auto file = dir.path() / "t.table";
  save_table(file, TableData::from_agent(agent, PlayerConfig::load(test::config_path("player.json")), {}), &agent);
  return file;
}

int run(std::vector<std::string> args) {
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  return cli::cmd_table(static_cast<int>(argv.size()), argv.data());
}

TEST(TableMap, PrintsTheCountsAndProbabilitiesOfAPairAndDrawsThem) {
  test::ScratchDir dir;
  const auto file = small_table(dir);
  const auto png = dir.path() / "map.png";
  testing::internal::CaptureStdout();
  EXPECT_EQ(run({"map", file.string(), "OpponentAttacker:SoftBlock", "--json", "--plot", png.string()}), 0);
  const std::string out = testing::internal::GetCapturedStdout();
  const nlohmann::json j = nlohmann::json::parse(out.substr(out.find("\n[") + 1));
  ASSERT_EQ(j.size(), 1u);
  EXPECT_EQ(j[0]["state"], "OpponentAttacker");
  EXPECT_EQ(j[0]["action"], "SoftBlock");
  EXPECT_EQ(j[0]["transitions"], 8);
  EXPECT_EQ(j[0]["next"].size(), 3u);
  EXPECT_DOUBLE_EQ(j[0]["next"]["OpponentDefender"]["probability"].get<double>(), 0.375);
  EXPECT_DOUBLE_EQ(j[0]["next"]["OwnGoal"]["probability"].get<double>(), 0.125);
  EXPECT_EQ(j[0]["next"]["DefenderMiddleNegativeLock"]["count"], 4);
  EXPECT_NE(out.find("OwnGoal"), std::string::npos);
  Image img = read_plot_png(png);
  EXPECT_GT(img.width, 0);
}

TEST(TableMap, WithoutAnActionTheMostTriedPairIsShown) {
  test::ScratchDir dir;
  const auto file = small_table(dir);
  testing::internal::CaptureStdout();
  EXPECT_EQ(run({"map", file.string(), "OpponentAttacker", "--json"}), 0);
  const std::string out = testing::internal::GetCapturedStdout();
  const nlohmann::json j = nlohmann::json::parse(out.substr(out.find("\n[") + 1));
  EXPECT_EQ(j[0]["action"], "SoftBlock");
}

TEST(TableMap, AnUnknownStateOrActionIsRefusedByName) {
  test::ScratchDir dir;
  const auto file = small_table(dir);
  try {
    run({"map", file.string(), "OpponentStriker"});
    FAIL() << "expected a UsageError";
  } catch (const cli::UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("OpponentStriker"), std::string::npos) << e.what();
  }
  try {
    run({"map", file.string(), "OpponentAttacker:KickFastForward"});
    FAIL() << "expected a UsageError";
  } catch (const cli::UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("KickFastForward"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace kicker
