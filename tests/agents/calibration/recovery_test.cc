// kicker fit recovers a foreign table, the short version: half a minute of
// the runner playing a foreign virtual table (foreign_tables.h) is
// recorded; the fit, starting from the defaults, finds the goalkeeper's
// slide acceleration within 10 % (in half a minute of the decision tree's
// play only the goalkeeper makes enough long moves towards a target that
// stays put; the other rods' values need longer recordings). The full
// recovery (three minutes, every value) is recovery_slow_test.cc.
#include <cmath>

#include <gtest/gtest.h>

#include "foreign_table.h"
#include "foreign_tables.h"
#include "kicker/env/world/paths.h"

namespace kicker {
namespace {

TEST(Recovery, HalfAMinuteOnAForeignTableGivesTheGoalkeepersSlideAccelerationWithinTenPercent) {
  const auto dir = test::scratch("recovery");
  const auto rec = test::record_foreign(dir, test::kForeignTable, 0.5, 11);
  // the recording keeps the robot's configs only: the defaults, not the foreign table
  const nlohmann::json configs = test::read_json(rec / "configs.json");
  const nlohmann::json defaults = test::read_json(data_path("configs/table.json"));
  int tables = 0;
  for (auto it = configs.begin(); it != configs.end(); ++it) {
    if (it.key().size() < 10 || it.key().substr(it.key().size() - 10) != "table.json") continue;
    ++tables;
    EXPECT_EQ(it.value()["contacts"], defaults["contacts"]) << it.key();
    EXPECT_EQ(it.value()["rods"], defaults["rods"]) << it.key();
  }
  EXPECT_GE(tables, 1);
  ASSERT_EQ(test::run_command(cli::cmd_fit, {"--record", rec.string(), "--params", "slide", "--out",
                                             (dir / "fit.json").string()}),
            0);
  const nlohmann::json fit = test::read_json(dir / "fit.json");
  const double truth = test::kForeignTable["table.json"]["rods"]["goalkeeper"]["slide_accel"].get<double>();
  const double v = test::fitted(fit, "table.json", "rods.goalkeeper.slide_accel");
  EXPECT_NEAR(v, truth, 0.1 * truth) << "goalkeeper slide acceleration fitted " << v << ", the foreign table's " << truth;
  // and it moved from the default (4.1 m/s²) towards the foreign value
  EXPECT_LT(v, 3.8);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace kicker
