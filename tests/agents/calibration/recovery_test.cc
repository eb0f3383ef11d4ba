// kicker fit recovers a foreign table, the short version: half a minute of
// the runner playing a foreign virtual table (foreign_tables.h) is
// recorded; the fit, starting from the defaults, finds the slide drives'
// acceleration limits within 10 % on the rods that move far enough in that
// time. The full recovery (three minutes, every value) is
// recovery_slow_test.cc.
#include <cmath>

#include <gtest/gtest.h>

#include "foreign_table.h"
#include "foreign_tables.h"

namespace kicker {
namespace {

TEST(Recovery, HalfAMinuteOnAForeignTableGivesItsSlideAccelerationsWithinTenPercent) {
  const auto dir = test::scratch("recovery");
  const auto rec = test::record_foreign(dir, test::kForeignTable, 0.5, 11);
  ASSERT_EQ(test::run_command(cli::cmd_fit, {"--record", rec.string(), "--params", "slide", "--out",
                                             (dir / "fit.json").string()}),
            0);
  const nlohmann::json fit = test::read_json(dir / "fit.json");
  for (const char* rod : {"goalkeeper", "defender", "attacker"}) {
    const double truth = test::kForeignTable["table.json"]["rods"][rod]["slide_accel"].get<double>();
    const double v = test::fitted(fit, "table.json", std::string("rods.") + rod + ".slide_accel");
    EXPECT_NEAR(v, truth, 0.1 * truth) << rod << " slide acceleration fitted " << v << ", the foreign table's " << truth;
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace kicker
