// DrivesConfig: the "drives" section of configs/hardware.json with the
// limits of configs/table.json, validated with errors naming file and key.
#include "kicker/hardware/drives/drive_config.h"

#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "drives_test_util.h"

namespace kicker {
namespace {

// the shipped file with one edit, written beside a copy of table.json
class EditedConfig {
 public:
  explicit EditedConfig(const std::function<void(nlohmann::json&)>& edit) {
    std::random_device rd;
    dir_ = std::filesystem::temp_directory_path() / ("kicker_drives_test_" + std::to_string(rd()));
    std::filesystem::create_directories(dir_);
    std::filesystem::copy_file(std::filesystem::path(KICKER_SOURCE_DIR) / "configs" / "table.json", dir_ / "table.json");
    std::ifstream in(test::hardware_config());
    nlohmann::json j = nlohmann::json::parse(in);
    edit(j);
    std::ofstream(dir_ / "hardware.json") << j.dump(2);
  }
  ~EditedConfig() {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
  std::filesystem::path file() const { return dir_ / "hardware.json"; }

 private:
  std::filesystem::path dir_;
};

std::string error_of(const std::function<void(nlohmann::json&)>& edit) {
  EditedConfig c(edit);
  try {
    DrivesConfig::load(c.file());
  } catch (const ConfigError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected a ConfigError";
  return "";
}

TEST(DrivesConfig, ShippedConfigHasEightAxesWithDistinctNodes) {
  const DrivesConfig& c = test::shipped_drives();
  std::set<int> nodes;
  for (const AxisConfig& a : c.axes) nodes.insert(a.node_id);
  EXPECT_EQ(nodes.size(), 8u);
  EXPECT_FALSE(nodes.count(c.master_node_id));
  EXPECT_EQ(c.axis(RodRole::Goalkeeper, AxisKind::Slide).node_id, 0x11);
  EXPECT_EQ(c.axis(RodRole::Attacker, AxisKind::Turn).node_id, 0x42);
  EXPECT_EQ(c.axis(RodRole::Defender, AxisKind::Turn).name, "defender.turn");
  EXPECT_EQ(c.mode, DrivesConfig::Mode::CyclicSynchronousPosition);
  EXPECT_DOUBLE_EQ(c.sync_period, 0.02);
}

TEST(DrivesConfig, LimitsComeFromTheTable) {
  const DrivesConfig& c = test::shipped_drives();
  TableConfig table = TableConfig::load(std::filesystem::path(KICKER_SOURCE_DIR) / "configs" / "table.json");
  for (int r = 0; r < kRodsPerTeam; ++r) {
    const auto role = static_cast<RodRole>(r);
    const AxisConfig& s = c.axis(role, AxisKind::Slide);
    const AxisConfig& t = c.axis(role, AxisKind::Turn);
    EXPECT_DOUBLE_EQ(s.max_position, table.rod_type(role).travel);
    EXPECT_DOUBLE_EQ(s.min_position, -table.rod_type(role).travel);
    EXPECT_DOUBLE_EQ(s.max_speed, table.rod_type(role).slide_speed);
    EXPECT_DOUBLE_EQ(s.max_force, table.rod_type(role).slide_force_max);
    EXPECT_TRUE(s.position_limited);
    EXPECT_DOUBLE_EQ(t.max_speed, table.rotary.speed);
    EXPECT_DOUBLE_EQ(t.max_force, table.rod_type(role).torque_max);
    EXPECT_FALSE(t.position_limited);  // the hinge turns without end
  }
}

TEST(DrivesConfig, SyncPeriodIsTheSimulatorsControlPeriod) {
  std::ifstream in(std::filesystem::path(KICKER_SOURCE_DIR) / "configs" / "sim.json");
  nlohmann::json sim = nlohmann::json::parse(in);
  EXPECT_DOUBLE_EQ(test::shipped_drives().sync_period, sim.at("control_period").get<double>());
}

TEST(DrivesConfig, DuplicateNodeIdNamesTheKey) {
  std::string msg = error_of([](nlohmann::json& j) { j["drives"]["rods"]["midfield"]["turn_node"] = 17; });
  EXPECT_NE(msg.find("drives.rods.midfield.turn_node"), std::string::npos) << msg;
  EXPECT_NE(msg.find("used twice"), std::string::npos) << msg;
}

TEST(DrivesConfig, UnknownModeNamesTheKey) {
  std::string msg = error_of([](nlohmann::json& j) { j["drives"]["mode"] = "velocity"; });
  EXPECT_NE(msg.find("drives.mode"), std::string::npos) << msg;
  EXPECT_NE(msg.find("hardware.json"), std::string::npos) << msg;
}

TEST(DrivesConfig, PeakCurrentBelowTheTablesForceLimitIsRejected) {
  std::string msg = error_of([](nlohmann::json& j) {
    j["drives"]["turn"]["peak_current"] = 5.0;
    j["drives"]["turn"]["rated_current"] = 4.0;
  });  // the midfield needs 6 N m / 1 N m/A = 6 A
  EXPECT_NE(msg.find("drives.turn.peak_current"), std::string::npos) << msg;
  EXPECT_NE(msg.find("midfield.turn"), std::string::npos) << msg;
}

TEST(DrivesConfig, MasterThatCannotSeeDriveHeartbeatsInTimeIsRejected) {
  std::string msg = error_of([](nlohmann::json& j) { j["drives"]["heartbeat"]["drive_period"] = 0.1; });
  EXPECT_NE(msg.find("drives.heartbeat.master_timeout_cycles"), std::string::npos) << msg;
}

TEST(DrivesConfig, DirectionMustBePlusOrMinusOne) {
  std::string msg = error_of([](nlohmann::json& j) { j["drives"]["rods"]["defender"]["slide_direction"] = 0; });
  EXPECT_NE(msg.find("drives.rods.defender.slide_direction"), std::string::npos) << msg;
}

TEST(DrivesConfig, MisspeltKeyIsRejectedButOtherSectionsAreNot) {
  std::string msg = error_of([](nlohmann::json& j) { j["drives"]["boot_timout"] = 1.0; });
  EXPECT_NE(msg.find("drives.boot_timout"), std::string::npos) << msg;
  EditedConfig ok([](nlohmann::json& j) { j["camera"] = {{"device", "/dev/video0"}}; });
  EXPECT_NO_THROW(DrivesConfig::load(ok.file()));
}

}  // namespace
}  // namespace kicker
