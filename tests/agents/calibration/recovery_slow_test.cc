// kicker fit recovers a foreign table, the full version: three minutes of
// the calibration routine as configured (configs/calibration_routine.json:
// slides with the figures up while a simulated person rolls the ball
// across the field, full turns, kicks of a ball laid still) on a foreign
// virtual table (foreign_tables.h) are recorded; the fit, starting from the
// defaults, must find each changed value within 10 %: the rolling
// deceleration (as the table's rolling friction), the walls' restitution
// (as their contact damping ratio), each slide drive's acceleration, the
// slide speed of the rod whose travel lets it cruise (the defender), the
// rotary drives' speed; and the camera's latency in cycles exactly. The
// other slide speeds cannot show on this table's travels and are not fitted.
#include <cmath>

#include <gtest/gtest.h>

#include "foreign_table.h"
#include "foreign_tables.h"

namespace kicker {
namespace {

TEST(RecoverySlow, ThreeMinutesOfTheCalibrationRoutineGiveEveryValueWithinTenPercent) {
  const auto dir = test::scratch("recovery_slow");
  const auto rec = test::record_foreign(dir, test::kForeignTable, 3.0, 11);
  ASSERT_EQ(test::run_command(cli::cmd_fit, {"--record", rec.string(), "--out", (dir / "fit.json").string()}), 0);
  const nlohmann::json fit = test::read_json(dir / "fit.json");
  test::expect_recovered(fit, test::kForeignTable, true);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace kicker
