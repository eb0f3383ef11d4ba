// VirtualTableConfig::load: the "virtual_table" section of hardware.json and
// the files it names (mdp_env.json, camera.json, the drives section); bad
// values and misspelt keys are errors naming the file and the key.
#include "kicker/hardware/virtual_table/virtual_table.h"

#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <string>

#include <nlohmann/json.hpp>

#include "kicker/env/world/config_error.h"
#include "virtual_table_test_util.h"

namespace kicker {
namespace {

// a copy of the shipped hardware.json in a scratch folder, its file names
// made absolute, edited by `edit`
class EditedHardwareJson {
 public:
  template <class F>
  explicit EditedHardwareJson(F edit) {
    std::random_device rd;
    dir_ = std::filesystem::temp_directory_path() / ("kicker_vt_config_" + std::to_string(rd()));
    std::filesystem::create_directories(dir_);
    std::ifstream in(test::hardware_json());
    nlohmann::json j = nlohmann::json::parse(in);
    const std::string configs = std::string(KICKER_SOURCE_DIR) + "/configs/";
    j["drives"]["table"] = configs + "table.json";
    j["virtual_table"]["env"] = configs + "mdp_env.json";
    j["virtual_table"]["camera"] = configs + "camera.json";
    edit(j);
    std::ofstream(file()) << j.dump(2);
  }
  ~EditedHardwareJson() { std::filesystem::remove_all(dir_); }
  std::filesystem::path file() const { return dir_ / "hardware.json"; }

 private:
  std::filesystem::path dir_;
};

std::string load_error(const std::filesystem::path& file) {
  try {
    VirtualTableConfig::load(file);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

TEST(VirtualTableConfig, ShippedSectionLoadsWithTheFilesItNames) {
  const VirtualTableConfig& c = test::shipped_virtual_table();
  EXPECT_DOUBLE_EQ(c.pixel_noise, 2.0);
  EXPECT_DOUBLE_EQ(c.drive_step, 0.001);
  EXPECT_DOUBLE_EQ(c.serve_delay, 1.0);
  EXPECT_DOUBLE_EQ(c.startup_seconds, 0.5);
  EXPECT_DOUBLE_EQ(c.env.sim.control_period, 0.02);  // mdp_env.json → sim.json
  EXPECT_EQ(c.camera.source.width, 384);            // camera.json
  EXPECT_EQ(c.drives.axes[0].name, "goalkeeper.slide");
  EXPECT_DOUBLE_EQ(c.drives.sync_period, c.env.sim.control_period);
  EXPECT_EQ(c.env.opponent, "blocked");  // the section's, not mdp_env.json's
}

TEST(VirtualTableConfig, UnknownOpponentNamesTheKey) {
  EditedHardwareJson f([](nlohmann::json& j) { j["virtual_table"]["opponent"] = "goalie"; });
  const std::string e = load_error(f.file());
  EXPECT_NE(e.find("virtual_table.opponent"), std::string::npos) << e;
}

TEST(VirtualTableConfig, MisspeltKeyNamesFileAndKey) {
  EditedHardwareJson f([](nlohmann::json& j) { j["virtual_table"]["serve_dealy"] = 1.0; });
  const std::string e = load_error(f.file());
  EXPECT_NE(e.find(f.file().string()), std::string::npos) << e;
  EXPECT_NE(e.find("virtual_table.serve_dealy"), std::string::npos) << e;
}

TEST(VirtualTableConfig, NegativePixelNoiseNamesTheKey) {
  EditedHardwareJson f([](nlohmann::json& j) { j["virtual_table"]["pixel_noise"] = -1.0; });
  EXPECT_NE(load_error(f.file()).find("virtual_table.pixel_noise"), std::string::npos);
}

TEST(VirtualTableConfig, DriveStepMustDivideTheControlPeriod) {
  EditedHardwareJson f([](nlohmann::json& j) { j["virtual_table"]["drive_step"] = 0.003; });
  const std::string e = load_error(f.file());
  EXPECT_NE(e.find("virtual_table.drive_step"), std::string::npos) << e;
}

TEST(VirtualTableConfig, MissingEnvFileIsAnError) {
  EditedHardwareJson f([](nlohmann::json& j) { j["virtual_table"]["env"] = "/nonexistent/mdp_env.json"; });
  EXPECT_NE(load_error(f.file()).find("/nonexistent/mdp_env.json"), std::string::npos);
}

TEST(VirtualTableConfig, ASyncPeriodOtherThanTheSimsControlPeriodNamesEnv) {
  EditedHardwareJson f([](nlohmann::json& j) { j["drives"]["sync_period"] = 0.01; });
  const std::string e = load_error(f.file());
  EXPECT_NE(e.find("virtual_table.env"), std::string::npos) << e;
}

}  // namespace
}  // namespace kicker
