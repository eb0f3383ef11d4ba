// kicker eval --selector planner --learn: one planner plays the games in
// order, each against a fresh opponent, and the JSON says what its reaction
// counts learned; --learn is refused for a selector that cannot learn.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_args.h"
#include "commands.h"

namespace kicker {
namespace {

int run(std::vector<std::string> args) {
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  return cli::cmd_eval(static_cast<int>(argv.size()), argv.data());
}

TEST(EvalPlanner, LearningAcrossGamesReportsTheShareOfEachReaction) {
  testing::internal::CaptureStdout();
  const int rc = run({"--selector", "planner", "--learn", "--opponent", "centered", "--games", "3", "--seconds", "20",
                      "--seed", "2", "--json"});
  const std::string out = testing::internal::GetCapturedStdout();
  ASSERT_EQ(rc, 0);
  const nlohmann::json j = nlohmann::json::parse(out);
  EXPECT_EQ(j["games"], 3);
  EXPECT_EQ(j["planner"]["learn"], true);
  const nlohmann::json& shares = j["planner"]["reactions_counted"];
  ASSERT_EQ(shares.size(), 3u);  // configs/planner.json: centered, blocked, dynamic
  double sum = 0;
  for (const char* h : {"centered", "blocked", "dynamic"}) {
    ASSERT_TRUE(shares.contains(h)) << shares.dump();
    const double s = shares[h].get<double>();
    EXPECT_GE(s, 0.0);
    sum += s;
  }
  // shares of what was counted: they sum to one once anything was
  if (sum > 0) {
    EXPECT_NEAR(sum, 1.0, 1e-9);
  }
}

TEST(EvalPlanner, TheDecisionTreeCannotLearn) {
  try {
    run({"--selector", "decision-tree", "--learn", "--games", "1"});
    FAIL() << "accepted --learn for the decision tree";
  } catch (const cli::UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("--learn"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace kicker
