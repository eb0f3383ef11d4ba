// The action games on the hardware runner: `kicker virtual-table --game`
// plays a game through the runner (rendered camera, emulated drives) and
// writes the JSON `kicker game` writes in simulation, every trial counted;
// an unknown game or rod is a usage error naming the command.
#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_args.h"
#include "commands.h"

namespace kicker {
namespace {

using Command = int (*)(int, char**);

std::string run_json(Command cmd, std::vector<std::string> args) {
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  testing::internal::CaptureStdout();
  const int rc = cmd(static_cast<int>(argv.size()), argv.data());
  const std::string out = testing::internal::GetCapturedStdout();
  EXPECT_EQ(rc, 0);
  return out;
}

std::set<std::string> keys_of(const nlohmann::json& j) {
  std::set<std::string> k;
  for (auto it = j.begin(); it != j.end(); ++it) k.insert(it.key());
  return k;
}

TEST(RunnerGame, TheVirtualTableWritesTheJsonKickerGameWritesEveryTrialCounted) {
  const nlohmann::json table = nlohmann::json::parse(run_json(
      cli::cmd_virtual_table,
      {"--selector", "decision-tree", "--game", "lockfast", "--rod", "defender", "--trials", "2", "--json"}));
  const nlohmann::json sim = nlohmann::json::parse(
      run_json(cli::cmd_game, {"lockfast", "--rod", "defender", "--trials", "2", "--json"}));
  EXPECT_EQ(keys_of(table), keys_of(sim));
  EXPECT_EQ(table["game"], "lockfast");
  EXPECT_EQ(table["rod"], "defender");
  // LockFast counts every trial: locked or not
  EXPECT_EQ(table["trials"], 2);
  int counted = 0;
  for (auto it = table["outcomes"].begin(); it != table["outcomes"].end(); ++it) counted += it.value().get<int>();
  EXPECT_EQ(counted, 2);
  int by_class = 0;
  for (const nlohmann::json& c : table["speed_classes"]) by_class += c["trials"].get<int>();
  EXPECT_EQ(by_class, 2);
  EXPECT_GT(table["sim_seconds"].get<double>(), 0.0);
}

void expect_usage_error(std::vector<std::string> args, const std::string& says) {
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  try {
    cli::cmd_virtual_table(static_cast<int>(argv.size()), argv.data());
    ADD_FAILURE() << "accepted";
  } catch (const cli::UsageError& e) {
    EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
  }
}

TEST(RunnerGame, AnUnknownGameOrRodIsAUsageErrorNamingTheCommand) {
  expect_usage_error({"--selector", "decision-tree", "--game", "penalty"}, "kicker virtual-table: unknown game 'penalty'");
  expect_usage_error({"--selector", "decision-tree", "--game", "touch", "--rod", "striker"},
                     "kicker virtual-table: --rod must be");
  expect_usage_error({"--selector", "decision-tree", "--game", "touch", "--trials", "0"},
                     "kicker virtual-table: --trials must be");
}

}  // namespace
}  // namespace kicker
