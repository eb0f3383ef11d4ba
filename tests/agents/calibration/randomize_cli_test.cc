// kicker train --randomize: every env trains on a table drawn from the fit's
// overlay, a draw the configs refuse is drawn again (and counted), and the
// table is written.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "foreign_table.h"

namespace kicker {
namespace {

TEST(RandomizeCli, DrawsTheConfigsRefuseAreDrawnAgainAndTheTableIsWritten) {
  const std::filesystem::path dir = test::scratch("randomize_cli");
  // a torque scale fitted at 0.06 from the default 1.0: drawn across tables
  // with σ ≈ 0.94, about half of the eight envs' draws fall below the key's
  // range (0.05)
  const auto fit = dir / "fit.json";
  std::ofstream(fit) << R"({"table.json": {"rotary": {"torque_scale": 0.06}},
    "_fit": {"table.json": {"rotary.torque_scale": {"value": 0.06, "sigma": 0.01, "default": 1.0}}}})";
  const auto table = dir / "t.table";
  testing::internal::CaptureStderr();
  const int rc = test::run_command(cli::cmd_train, {"--randomize", fit.string(), "--opponent", "blocked", "--envs", "8",
                                                    "--threads", "1", "--round-seconds", "5", "--sim-hours", "0.001",
                                                    "--seed", "3", "--out", table.string()});
  const std::string err = testing::internal::GetCapturedStderr();
  ASSERT_EQ(rc, 0) << err;
  EXPECT_TRUE(std::filesystem::exists(table));
  EXPECT_NE(err.find("8 envs, each its own table drawn from 1 fitted values"), std::string::npos) << err;
  EXPECT_EQ(err.find("(0 drawn tables refused"), std::string::npos) << err;  // some were refused, and said so
  EXPECT_NE(err.find("drawn tables refused by the configs"), std::string::npos) << err;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace kicker
