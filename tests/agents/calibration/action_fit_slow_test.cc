// The action-level fit (kicker fit --record --games), the full version, the
// loop as on a real table: on the foreign virtual table (foreign_tables.h)
// the hardware runner records three minutes of the calibration routine (a
// simulated person beside it) and plays the defender's eight action games
// (kicker virtual-table --game NAME --json); `kicker fit` fits everything
// from the defaults, the trajectories' values first, then the contact
// parameters with the configured trials and evaluations. The fitted overlay
// must cut the games' summed rate mismatch against the foreign table (its
// physics in simulation) by at least 70 % from the defaults, on fresh
// seeds, and the recordings' values must still be recovered.
#include <cstdio>

#include <gtest/gtest.h>

#include "action_fit_check.h"
#include "foreign_table.h"
#include "foreign_tables.h"

namespace kicker {
namespace {

TEST(ActionFitSlow, TheRoutineAndTheGamesOnTheForeignVirtualTableGiveEveryValue) {
  const auto dir = test::scratch("action_fit_slow");
  const auto rec = test::record_foreign(dir, test::kForeignTable, 3.0, 11);
  const auto games = dir / "games";
  test::record_foreign_games(games, test::kForeignTable, 60, 201);
  const nlohmann::json fit =
      test::fit_contacts_cli(dir, {"--record", rec.string(), "--games", games.string()}, nlohmann::json::object());
  test::expect_recovered(fit, test::kForeignTable, true);
  for (auto it = test::kForeignContacts.begin(); it != test::kForeignContacts.end(); ++it)
    std::printf("%-24s foreign %.3g, fitted %s\n", it.key().c_str(), it.value().get<double>(),
                test::fitted_contact(fit, it.key()).dump().c_str());
  const test::Mismatch m = test::fresh_mismatch(fit, test::kForeignTable, 100, 90001);
  std::printf("mismatch on fresh seeds: defaults %.3f, fitted %.3f\n", m.defaults, m.fitted);
  EXPECT_LE(m.fitted, 0.3 * m.defaults) << "defaults " << m.defaults << ", fitted " << m.fitted;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace kicker
