// RunnerConfig: the "runner" section of configs/hardware.json and the
// files it names; errors name the file and the key.
#include "kicker/hardware/runner/runner_config.h"

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "kicker/env/world/config_error.h"

namespace kicker {
namespace {

const std::filesystem::path kShipped = KICKER_SOURCE_DIR "/configs/hardware.json";

// the shipped file with one change, written next to it (relative paths resolve)
std::filesystem::path variant(const std::function<void(nlohmann::json&)>& change, const char* name) {
  std::ifstream in(kShipped);
  nlohmann::json j = nlohmann::json::parse(in);
  change(j);
  std::filesystem::path p = std::filesystem::path(KICKER_SOURCE_DIR) / "configs" / name;
  std::ofstream(p) << j.dump(2);
  return p;
}

TEST(RunnerConfig, LoadsTheShippedConfig) {
  RunnerConfig c = RunnerConfig::load(kShipped);
  EXPECT_DOUBLE_EQ(c.period, 0.02);
  EXPECT_DOUBLE_EQ(c.period, c.drives.sync_period);
  EXPECT_EQ(c.safety.command_timeout_cycles, 2);
  EXPECT_DOUBLE_EQ(c.safety.camera_stale, 0.1);
  EXPECT_EQ(c.camera.source.width, 384);
  EXPECT_GT(c.table.rod_type(RodRole::Attacker).travel, 0);
}

TEST(RunnerConfig, AnUnknownKeyIsNamed) {
  const auto p = variant([](nlohmann::json& j) { j["runner"]["safety"]["camera_stael"] = 0.1; }, ".runner_config_test_a.json");
  try {
    RunnerConfig::load(p);
    FAIL() << "loaded";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("camera_stael"), std::string::npos) << e.what();
  }
  std::filesystem::remove(p);
}

TEST(RunnerConfig, ThePeriodMustBeTheSyncPeriod) {
  const auto p = variant([](nlohmann::json& j) { j["runner"]["period"] = 0.01; }, ".runner_config_test_b.json");
  try {
    RunnerConfig::load(p);
    FAIL() << "loaded";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("runner.period"), std::string::npos) << e.what();
  }
  std::filesystem::remove(p);
}

}  // namespace
}  // namespace kicker
