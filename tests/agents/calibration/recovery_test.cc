// kicker fit recovers a foreign table, the short version: half a minute of
// the calibration routine (kicker run --selector calibration, its phases
// shortened: 12 s of slides with the figures up while a simulated person
// rolls the ball across the field, 4 s of full turns, 10 s of kicks of a
// ball laid still) on a foreign virtual table (foreign_tables.h) is
// recorded; the fit, starting from the defaults, finds within 10 % the
// rolling deceleration (as the rolling friction), every slide drive's
// acceleration, the slide speed of the one rod whose travel lets it cruise
// (the defender), the rotary drives' speed, and the camera's latency in
// cycles exactly. The other rods' slide speeds are not fitted: their
// travel is too short for the drive to reach top speed (it is a lower
// bound, and the simulation does not depend on it either). The walls'
// restitution needs more bounces than half a minute gives: the full
// recovery is recovery_slow_test.cc.
#include <cmath>

#include <gtest/gtest.h>

#include "foreign_table.h"
#include "foreign_tables.h"
#include "kicker/env/world/paths.h"

namespace kicker {
namespace {

TEST(Recovery, HalfAMinuteOfTheCalibrationRoutineGivesTheDrivesRollingAndLatency) {
  const auto dir = test::scratch("recovery");
  const nlohmann::json shorter = {{"slides", {{"seconds", 12.0}}}, {"turns", {{"seconds", 4.0}}},
                                  {"kicks", {{"seconds", 10.0}}}};
  const auto rec = test::record_foreign(dir, test::kForeignTable, 0.5, 11, shorter);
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
  ASSERT_EQ(test::run_command(cli::cmd_fit, {"--record", rec.string(), "--params", "rolling,slide,hinge,latency",
                                             "--out", (dir / "fit.json").string()}),
            0);
  const nlohmann::json fit = test::read_json(dir / "fit.json");
  test::expect_recovered(fit, test::kForeignTable, false);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace kicker
