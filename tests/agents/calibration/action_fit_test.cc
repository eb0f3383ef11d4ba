// The action-level fit (kicker fit --games), the short version: the eight
// action games of the defender are played in simulation on the foreign
// table (foreign_tables.h, env/games, as `kicker game NAME --json` plays
// them) and written as their JSON; `kicker fit --games DIR --params
// contacts`, with the foreign table's other values already in place (as the
// recordings' fits leave them: kForeignTrajectories, an overlay), fits the
// contact parameters with fewer trials and evaluations than configured. The
// fitted overlay must cut the games' summed rate mismatch against the
// foreign table by at least 70 % from the defaults, measured on fresh seeds
// (not the fit's own). The full version, the games recorded on the foreign
// virtual table through the hardware runner: action_fit_slow_test.cc.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "action_fit_check.h"
#include "foreign_table.h"
#include "foreign_tables.h"
#include "kicker/env/world/config_error.h"

namespace kicker {
namespace {

TEST(ActionFit, RecordedGamesAreReadAndCheckedByFile) {
  const auto dir = test::scratch("action_fit_read");
  test::write_json(dir / "lockfast.json", {{"game", "lockfast"}, {"rod", "defender"}, {"trials", 20}, {"successes", 15}});
  const std::vector<RecordedGame> one = load_recorded_games({dir});
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0].kind, GameKind::LockFast);
  EXPECT_DOUBLE_EQ(one[0].rate(), 0.75);
  // a game the configured list needs is missing
  try {
    games_in_order(one, {"lockfast", "touch"});
    ADD_FAILURE() << "a missing game was not refused";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("touch"), std::string::npos) << e.what();
  }
  // more successes than trials: refused, naming the file
  test::write_json(dir / "touch.json", {{"game", "touch"}, {"rod", "defender"}, {"trials", 5}, {"successes", 6}});
  try {
    load_recorded_games({dir / "touch.json"});
    ADD_FAILURE() << "a bad count was not refused";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("touch.json"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

TEST(ActionFit, TheDefendersGamesGiveTheContactParameters) {
  const auto dir = test::scratch("action_fit");
  const auto games = dir / "games";
  test::play_foreign_games(games, test::kForeignTable, 16, 101);
  // the fit shortened: fewer trials per evaluation, fewer evaluations
  const nlohmann::json shorter = {{"contacts", {{"trials", 16}, {"max_evaluations", 24}}}};
  const nlohmann::json fit = test::fit_contacts_cli(dir, {"--games", games.string(), "--params", "contacts"}, shorter,
                                                    test::kForeignTrajectories);
  for (auto it = test::kForeignContacts.begin(); it != test::kForeignContacts.end(); ++it)
    std::printf("%-24s fitted %s\n", it.key().c_str(), test::fitted_contact(fit, it.key()).dump().c_str());
  const test::Mismatch m = test::fresh_mismatch(fit, test::kForeignTable, 50, 90001, test::kForeignTrajectories);
  std::printf("mismatch on fresh seeds: defaults %.3f, fitted %.3f\n", m.defaults, m.fitted);
  EXPECT_LE(m.fitted, 0.3 * m.defaults) << "defaults " << m.defaults << ", fitted " << m.fitted;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace kicker
