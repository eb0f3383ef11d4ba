// TableConfig (configs/table.json, SPEC §1) and the loaders built on top of
// it: SimConfig (configs/sim.json) and RodEnvConfig (configs/rod_env.json).
// Error cases edit a copy of the shipped file in a scratch directory.
#include "kicker/env/world/table_config.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "kicker/env/gym/rod_env.h"
#include "kicker/env/sim/sim_config.h"
#include "world_test_util.h"

namespace kicker {
namespace {

using nlohmann::json;
using test::config_error_of;
using test::config_path;
using test::key_of;
using test::ScratchDir;
namespace fs = std::filesystem;

constexpr double kTol = 1e-12;

// a copy of configs/table.json, edited, written into a scratch directory
class EditedTable {
 public:
  EditedTable() : json_(test::read_json(config_path("table.json"))), file_(dir_ / "table.json") {}
  json& json_doc() { return json_; }
  // writes the edited copy and returns the message of the error loading it
  std::string load_error() {
    test::write_json(file_, json_);
    return config_error_of([&] { TableConfig::load(file_); });
  }
  TableConfig load() {
    test::write_json(file_, json_);
    return TableConfig::load(file_);
  }
  const fs::path& file() const { return file_; }

 private:
  ScratchDir dir_;
  json json_;
  fs::path file_;
};

// ---- the shipped table -----------------------------------------------------

TEST(TableConfig, ShippedTableLoads) { EXPECT_NO_THROW(TableConfig::load(config_path("table.json"))); }

TEST(TableConfig, ShippedFieldMatchesSpec) {
  TableConfig t = TableConfig::load(config_path("table.json"));
  EXPECT_NEAR(t.field.length, 1.2, kTol);
  EXPECT_NEAR(t.field.width, 0.68, kTol);
  EXPECT_NEAR(t.field.goal_width, 0.2, kTol);
}

TEST(TableConfig, ShippedRodPositionsMatchSpec) {
  TableConfig t = TableConfig::load(config_path("table.json"));
  EXPECT_NEAR(t.rod_type(RodRole::Goalkeeper).x, -0.525, kTol);
  EXPECT_NEAR(t.rod_type(RodRole::Defender).x, -0.375, kTol);
  EXPECT_NEAR(t.rod_type(RodRole::Midfield).x, -0.075, kTol);
  EXPECT_NEAR(t.rod_type(RodRole::Attacker).x, 0.225, kTol);
}

TEST(TableConfig, ShippedFigureCountsMatchSpec) {
  TableConfig t = TableConfig::load(config_path("table.json"));
  EXPECT_EQ(t.rod_type(RodRole::Goalkeeper).figures, 1);
  EXPECT_EQ(t.rod_type(RodRole::Defender).figures, 2);
  EXPECT_EQ(t.rod_type(RodRole::Midfield).figures, 5);
  EXPECT_EQ(t.rod_type(RodRole::Attacker).figures, 3);
}

TEST(TableConfig, ShippedFigureSpacingMatchesSpec) {
  TableConfig t = TableConfig::load(config_path("table.json"));
  EXPECT_NEAR(t.rod_type(RodRole::Defender).spacing, 0.24, kTol);
  EXPECT_NEAR(t.rod_type(RodRole::Midfield).spacing, 0.12, kTol);
  EXPECT_NEAR(t.rod_type(RodRole::Attacker).spacing, 0.205, kTol);
}

TEST(TableConfig, ShippedRodTravelMatchesSpec) {
  TableConfig t = TableConfig::load(config_path("table.json"));
  EXPECT_NEAR(t.rod_type(RodRole::Goalkeeper).travel, 0.095, kTol);
  EXPECT_NEAR(t.rod_type(RodRole::Defender).travel, 0.178, kTol);
  EXPECT_NEAR(t.rod_type(RodRole::Midfield).travel, 0.058, kTol);
  EXPECT_NEAR(t.rod_type(RodRole::Attacker).travel, 0.09, kTol);
}

TEST(TableConfig, ShippedBandsRegionsAndSpeedClassesMatchSpec) {
  TableConfig t = TableConfig::load(config_path("table.json"));
  // calibrated to the 72-12-84 figure: a pin holds 40-56 mm from the axis
  EXPECT_NEAR(t.bands.kickable, 0.035, kTol);
  EXPECT_NEAR(t.bands.lock_outer, 0.055, kTol);
  EXPECT_NEAR(t.regions.width, 0.136, kTol);
  EXPECT_NEAR(t.speed_classes.still, 0.03, kTol);
  EXPECT_NEAR(t.speed_classes.slow, 0.3, kTol);
  EXPECT_NEAR(t.speed_classes.medium, 1.3, kTol);
}

TEST(TableConfig, ShippedBallAndPhysics) {
  TableConfig t = TableConfig::load(config_path("table.json"));
  EXPECT_NEAR(t.ball.radius, 0.0175, kTol);
  EXPECT_NEAR(t.ball.mass, 0.0287, kTol);
  EXPECT_NEAR(t.contacts.ball_figure.friction[0], 0.3, kTol);
  EXPECT_NEAR(t.contacts.ball_field.solref[1], 1.0, kTol);
  EXPECT_EQ(t.contacts.ball_field.condim, 6);
  EXPECT_NEAR(t.surface.rgba[3], 0.35, kTol);
  EXPECT_NEAR(t.physics.timestep, 0.002, kTol);
  EXPECT_NEAR(t.physics.gravity, 9.81, kTol);
  EXPECT_EQ(t.cameras.offscreen_width, 1280);
}

// the table standard 72-12-84: axis 84 mm above the field, 72 mm to the
// end of the foot, a 12 mm gap under it
TEST(TableConfig, FiguresFollowTheTableStandard72_12_84) {
  TableConfig t = TableConfig::load(config_path("table.json"));
  EXPECT_NEAR(t.rod.axis_height, 0.084, kTol);
  EXPECT_NEAR(t.leg_length(), 0.072, kTol);
  EXPECT_NEAR(t.figure.foot_clearance, 0.012, kTol);
}

TEST(TableConfig, UnknownScheduleNamesFileAndKey) {
  EditedTable e;
  e.json_doc()["physics"]["schedule"] = "sometimes";
  std::string msg = e.load_error();
  EXPECT_CONTAINS(msg, e.file().string());
  EXPECT_CONTAINS(msg, key_of("physics.schedule"));
}

TEST(TableConfig, MinTimestepMustHalveTheTimestep) {
  EditedTable e;
  e.json_doc()["physics"]["min_timestep"] = 0.0003;
  std::string msg = e.load_error();
  EXPECT_CONTAINS(msg, key_of("physics.min_timestep"));
}

TEST(TableConfig, RodRoleNamesAreTheJsonKeys) {
  EXPECT_STREQ(rod_role_name(RodRole::Goalkeeper), "goalkeeper");
  EXPECT_STREQ(rod_role_name(RodRole::Defender), "defender");
  EXPECT_STREQ(rod_role_name(RodRole::Midfield), "midfield");
  EXPECT_STREQ(rod_role_name(RodRole::Attacker), "attacker");
}

TEST(TableConfig, UnchangedCopyLoadsFromAnotherDirectory) {
  EditedTable e;
  TableConfig t = e.load();
  EXPECT_NEAR(t.rod_type(RodRole::Midfield).travel, 0.058, kTol);
}

// ---- errors ----------------------------------------------------------------

TEST(TableConfig, MissingFileNamesFile) {
  ScratchDir dir;
  fs::path file = dir / "no_table.json";
  std::string msg = config_error_of([&] { TableConfig::load(file); });
  EXPECT_CONTAINS(msg, file.string());
}

TEST(TableConfig, MissingKeyNamesFileAndKey) {
  EditedTable e;
  e.json_doc()["rods"]["midfield"].erase("travel");
  std::string msg = e.load_error();
  EXPECT_CONTAINS(msg, e.file().string());
  EXPECT_CONTAINS(msg, key_of("rods.midfield.travel"));
  EXPECT_CONTAINS(msg, "missing");
}

TEST(TableConfig, MissingSectionNamesFileAndKey) {
  EditedTable e;
  e.json_doc().erase("speed_classes");
  std::string msg = e.load_error();
  EXPECT_CONTAINS(msg, e.file().string());
  EXPECT_CONTAINS(msg, key_of("speed_classes"));
}

TEST(TableConfig, StringWhereNumberBelongsNamesFileAndKey) {
  EditedTable e;
  e.json_doc()["field"]["length"] = "1.2";
  std::string msg = e.load_error();
  EXPECT_CONTAINS(msg, e.file().string());
  EXPECT_CONTAINS(msg, key_of("field.length"));
  EXPECT_CONTAINS(msg, "expected a number");
}

TEST(TableConfig, FractionalFigureCountNamesFileAndKey) {
  EditedTable e;
  e.json_doc()["rods"]["defender"]["figures"] = 2.5;
  std::string msg = e.load_error();
  EXPECT_CONTAINS(msg, e.file().string());
  EXPECT_CONTAINS(msg, key_of("rods.defender.figures"));
  EXPECT_CONTAINS(msg, "integer");
}

TEST(TableConfig, NegativeBallRadiusIsOutOfRange) {
  EditedTable e;
  e.json_doc()["ball"]["radius"] = -0.0175;
  std::string msg = e.load_error();
  EXPECT_CONTAINS(msg, e.file().string());
  EXPECT_CONTAINS(msg, key_of("ball.radius"));
  EXPECT_CONTAINS(msg, "out of range");
}

TEST(TableConfig, NonPositiveSlideSpeedNamesFileAndKey) {
  EditedTable e;
  e.json_doc()["rods"]["attacker"]["slide_speed"] = 0.0;
  std::string msg = e.load_error();
  EXPECT_CONTAINS(msg, e.file().string());
  EXPECT_CONTAINS(msg, key_of("rods.attacker.slide_speed"));
  EXPECT_CONTAINS(msg, "positive");
}

TEST(TableConfig, GoalWiderThanFieldIsOutOfRange) {
  EditedTable e;
  e.json_doc()["field"]["goal_width"] = 0.7;
  std::string msg = e.load_error();
  EXPECT_CONTAINS(msg, e.file().string());
  EXPECT_CONTAINS(msg, key_of("field.goal_width"));
}

TEST(TableConfig, TravelBeyondHalfTheFieldIsOutOfRange) {
  EditedTable e;
  e.json_doc()["rods"]["goalkeeper"]["travel"] = 0.35;
  std::string msg = e.load_error();
  EXPECT_CONTAINS(msg, e.file().string());
  EXPECT_CONTAINS(msg, key_of("rods.goalkeeper.travel"));
}

TEST(TableConfig, FrictionWithTwoElementsNamesFileAndKey) {
  EditedTable e;
  e.json_doc()["contacts"]["ball_wall"]["friction"] = json::array({0.2, 0.01});
  std::string msg = e.load_error();
  EXPECT_CONTAINS(msg, e.file().string());
  EXPECT_CONTAINS(msg, key_of("contacts.ball_wall.friction"));
}

TEST(TableConfig, SpacingNotExceedingTheBallDiameterIsRejected) {
  EditedTable e;
  e.json_doc()["rods"]["midfield"]["spacing"] = 0.03;  // ball diameter 0.035
  std::string msg = e.load_error();
  EXPECT_CONTAINS(msg, e.file().string());
  EXPECT_CONTAINS(msg, key_of("rods.midfield.spacing"));
  EXPECT_CONTAINS(msg, "ball diameter");
}

TEST(TableConfig, RodsOutOfOrderAreRejected) {
  EditedTable e;
  e.json_doc()["rods"]["defender"]["x"] = -0.6;  // behind the goalkeeper at -0.525
  std::string msg = e.load_error();
  EXPECT_CONTAINS(msg, e.file().string());
  EXPECT_CONTAINS(msg, key_of("rods.defender"));
  EXPECT_CONTAINS(msg, "increase");
}

TEST(TableConfig, LegStartingBelowItsFootIsRejected) {
  EditedTable e;
  json& j = e.json_doc();
  j["rod"]["axis_height"] = 0.035;      // the lowest allowed: the ball's diameter
  j["figure"]["foot_clearance"] = 0.02;  // leg = 0.015
  j["figure"]["top_offset"] = 0.017;     // ≤ axis_height / 2, but below the foot
  std::string msg = e.load_error();
  EXPECT_CONTAINS(msg, e.file().string());
  EXPECT_CONTAINS(msg, key_of("figure.top_offset"));
}

TEST(TableConfig, MisspeltKeyNamesFileAndKey) {
  EditedTable e;
  e.json_doc()["rods"]["attacker"]["travle"] = 0.09;
  std::string msg = e.load_error();
  EXPECT_CONTAINS(msg, e.file().string());
  EXPECT_CONTAINS(msg, key_of("rods.attacker.travle"));
  EXPECT_CONTAINS(msg, "unknown key");
}

TEST(TableConfig, UnknownSectionNamesFileAndKey) {
  EditedTable e;
  e.json_doc()["lighting"] = json{{"ambient", 0.3}};
  std::string msg = e.load_error();
  EXPECT_CONTAINS(msg, e.file().string());
  EXPECT_CONTAINS(msg, key_of("lighting"));
}

TEST(TableConfig, CommentKeysAreAllowedAnywhere) {
  EditedTable e;
  e.json_doc()["rods"]["midfield"]["_note"] = "five figures";
  EXPECT_NO_THROW(e.load());
}

TEST(TableConfig, NotAnObjectIsAConfigError) {
  EditedTable e;
  e.json_doc() = json::array({1, 2});
  std::string msg = e.load_error();
  EXPECT_CONTAINS(msg, e.file().string());
}

TEST(TableConfig, TruncatedFileNamesFileAndLine) {
  ScratchDir dir;
  fs::path file = dir / "table.json";
  std::string text = test::read_json(config_path("table.json")).dump(2);
  test::write_text(file, text.substr(0, text.size() / 2));
  std::string msg = config_error_of([&] { TableConfig::load(file); });
  EXPECT_CONTAINS(msg, file.string());
  EXPECT_CONTAINS(msg, "line ");
}

// every key of the table, as (dotted name, JSON pointer), comments skipped
void collect_keys(const json& j, const std::string& dotted, const json::json_pointer& ptr,
                  std::vector<std::pair<std::string, json::json_pointer>>& out) {
  if (!j.is_object()) return;
  for (auto it = j.begin(); it != j.end(); ++it) {
    if (!it.key().empty() && it.key()[0] == '_') continue;
    std::string name = dotted.empty() ? it.key() : dotted + "." + it.key();
    json::json_pointer p = ptr / it.key();
    out.emplace_back(name, p);
    collect_keys(it.value(), name, p, out);
  }
}

std::vector<std::pair<std::string, json::json_pointer>> table_keys() {
  std::vector<std::pair<std::string, json::json_pointer>> keys;
  collect_keys(test::read_json(config_path("table.json")), "", json::json_pointer(), keys);
  return keys;
}

TEST(TableConfig, EveryKeyIsRequired) {
  auto keys = table_keys();
  ASSERT_GT(keys.size(), 50u);
  for (const auto& [name, ptr] : keys) {
    SCOPED_TRACE("removed " + name);
    EditedTable e;
    json& parent = e.json_doc()[ptr.parent_pointer()];
    parent.erase(ptr.back());
    std::string msg = e.load_error();
    EXPECT_CONTAINS(msg, e.file().string());
    EXPECT_CONTAINS(msg, key_of(name));
  }
}

TEST(TableConfig, EveryKeyRejectsAStringWithoutCrashing) {
  for (const auto& [name, ptr] : table_keys()) {
    SCOPED_TRACE("string at " + name);
    EditedTable e;
    e.json_doc()[ptr] = "oops";
    std::string msg = e.load_error();
    EXPECT_CONTAINS(msg, e.file().string());
    EXPECT_CONTAINS(msg, key_of(name));
  }
}

TEST(TableConfig, EveryKeyRejectsNullWithoutCrashing) {
  for (const auto& [name, ptr] : table_keys()) {
    SCOPED_TRACE("null at " + name);
    EditedTable e;
    e.json_doc()[ptr] = nullptr;
    std::string msg = e.load_error();
    EXPECT_CONTAINS(msg, e.file().string());
    EXPECT_CONTAINS(msg, key_of(name));
  }
}

// A number too large for a double (1e400) makes nlohmann::json throw
// out_of_range, which JsonConfig::parse lets escape instead of turning it
// into a ConfigError. Disabled until env/world/json_config.cc is fixed.
TEST(TableConfig, HugeNumberIsAConfigErrorNotACrash) {
  ScratchDir dir;
  fs::path file = dir / "table.json";
  std::string text = test::read_json(config_path("table.json")).dump(2);
  std::string needle = "\"radius\": 0.0175";
  auto at = text.find(needle);
  ASSERT_NE(at, std::string::npos);
  text.replace(at, needle.size(), "\"radius\": 1e400");
  test::write_text(file, text);
  std::string msg = config_error_of([&] { TableConfig::load(file); });
  EXPECT_CONTAINS(msg, file.string());
}

// ---- SimConfig -------------------------------------------------------------

// a copy of configs/sim.json in a scratch directory, its table and model
// pointing back at the shipped files
class EditedSim {
 public:
  EditedSim() : json_(test::read_json(config_path("sim.json"))), file_(dir_ / "sim.json") {
    json_["table"] = config_path("table.json").string();
    json_["model"] = (test::source_dir() / "assets" / "table.xml").string();
  }
  json& json_doc() { return json_; }
  std::string load_error() {
    test::write_json(file_, json_);
    return config_error_of([&] { SimConfig::load(file_); });
  }
  SimConfig load() {
    test::write_json(file_, json_);
    return SimConfig::load(file_);
  }
  const fs::path& file() const { return file_; }
  const fs::path& dir() const { return dir_.path(); }

 private:
  ScratchDir dir_;
  json json_;
  fs::path file_;
};

TEST(SimConfig, ShippedSimLoadsWithTableAndModelNextToIt) {
  SimConfig c = SimConfig::load(config_path("sim.json"));
  EXPECT_NEAR(c.control_period, 0.02, kTol);
  EXPECT_EQ(c.substeps(), 10);
  EXPECT_NEAR(c.table.field.length, 1.2, kTol);
  EXPECT_TRUE(fs::exists(c.model_file)) << c.model_file;
  EXPECT_TRUE(fs::equivalent(c.model_file, test::source_dir() / "assets" / "table.xml"));
  EXPECT_EQ(c.camera.latency_cycles, 1);
}

TEST(SimConfig, ControlPeriodMultipleOfTimestepLoads) {
  EditedSim e;
  e.json_doc()["control_period"] = 0.004;
  SimConfig c = e.load();
  EXPECT_EQ(c.substeps(), 2);
}

TEST(SimConfig, ControlPeriodNotAMultipleOfTimestepNamesFileAndKey) {
  EditedSim e;
  e.json_doc()["control_period"] = 0.003;  // 1.5 timesteps of 0.002
  std::string msg = e.load_error();
  EXPECT_CONTAINS(msg, e.file().string());
  EXPECT_CONTAINS(msg, key_of("control_period"));
  EXPECT_CONTAINS(msg, "multiple");
}

TEST(SimConfig, MissingNestedKeyNamesFileAndKey) {
  EditedSim e;
  e.json_doc()["camera"].erase("drop_probability");
  std::string msg = e.load_error();
  EXPECT_CONTAINS(msg, e.file().string());
  EXPECT_CONTAINS(msg, key_of("camera.drop_probability"));
}

TEST(SimConfig, MisspeltKeyNamesFileAndKey) {
  EditedSim e;
  e.json_doc()["encoders"]["slide_nosie"] = 0.0;
  std::string msg = e.load_error();
  EXPECT_CONTAINS(msg, e.file().string());
  EXPECT_CONTAINS(msg, key_of("encoders.slide_nosie"));
}

TEST(SimConfig, ErrorInTheTableNamesTheTableFile) {
  EditedSim e;
  EditedTable table;
  table.json_doc()["physics"]["timestep"] = "fast";
  test::write_json(table.file(), table.json_doc());
  e.json_doc()["table"] = table.file().string();
  std::string msg = e.load_error();
  EXPECT_CONTAINS(msg, table.file().string());
  EXPECT_CONTAINS(msg, key_of("physics.timestep"));
}

TEST(SimConfig, TableIsResolvedRelativeToTheSimFile) {
  EditedSim e;
  e.json_doc()["table"] = "missing_table.json";
  std::string msg = e.load_error();
  EXPECT_CONTAINS(msg, (e.dir() / "missing_table.json").lexically_normal().string());
}

// ---- RodEnvConfig ------------------------------------------------------------

TEST(RodEnvConfig, LoadsFromAnotherWorkingDirectory) {
  ScratchDir elsewhere;
  test::CwdGuard cwd(elsewhere.path());
  RodEnvConfig c = RodEnvConfig::load(config_path("rod_env.json"));
  EXPECT_NEAR(c.episode_seconds, 60.0, kTol);
  EXPECT_EQ(c.render.camera, "top");
  EXPECT_EQ(c.render.width, 640);
  EXPECT_EQ(c.render.height, 360);
  EXPECT_NEAR(c.sim.control_period, 0.02, kTol);
  EXPECT_NEAR(c.sim.table.rod_type(RodRole::Attacker).x, 0.225, kTol);
  EXPECT_TRUE(fs::exists(c.sim.model_file)) << c.sim.model_file;
  EXPECT_TRUE(fs::equivalent(c.sim.model_file, test::source_dir() / "assets" / "table.xml"));
}

TEST(RodEnvConfig, RelativeConfigPathResolvesFromTheWorkingDirectory) {
  test::CwdGuard cwd(test::source_dir() / "tests");
  RodEnvConfig c = RodEnvConfig::load("../configs/rod_env.json");
  EXPECT_NEAR(c.sim.table.field.width, 0.68, kTol);
  EXPECT_TRUE(fs::exists(c.sim.model_file)) << c.sim.model_file;
  EXPECT_TRUE(fs::equivalent(c.sim.model_file, test::source_dir() / "assets" / "table.xml"));
}

TEST(RodEnvConfig, CopyElsewhereLooksForItsSimNextToItself) {
  ScratchDir dir;
  fs::path file = dir / "rod_env.json";
  fs::copy_file(config_path("rod_env.json"), file);
  std::string msg = config_error_of([&] { RodEnvConfig::load(file); });
  EXPECT_CONTAINS(msg, (dir.path() / "sim.json").string());
}

TEST(RodEnvConfig, UnknownCameraNamesFileAndKey) {
  ScratchDir dir;
  fs::path file = dir / "rod_env.json";
  json j = test::read_json(config_path("rod_env.json"));
  j["sim"] = config_path("sim.json").string();
  j["render"]["camera"] = "side";
  test::write_json(file, j);
  std::string msg = config_error_of([&] { RodEnvConfig::load(file); });
  EXPECT_CONTAINS(msg, file.string());
  EXPECT_CONTAINS(msg, key_of("render.camera"));
}

}  // namespace
}  // namespace kicker
