// ConfigOverlay: an overlay file changes the configs every loader reads
// (JsonConfig::load), never the files themselves; it may only replace values
// a config has, with the same type, and every mistake names the overlay file
// and the key.
#include "kicker/env/world/config_overlay.h"

#include <gtest/gtest.h>

#include "kicker/env/world/json_config.h"
#include "kicker/env/world/table_config.h"
#include "world_test_util.h"

namespace kicker {
namespace {

using test::config_error_of;
using test::ScratchDir;
namespace fs = std::filesystem;

TEST(ConfigOverlay, ChangesTheValueEveryLoaderReadsAndNotTheFile) {
  ScratchDir dir;
  const fs::path overlay = dir / "fit.json";
  test::write_text(overlay, R"({"table.json": {"rods": {"defender": {"slide_speed": 0.75}},
                                "contacts": {"ball_field": {"friction": [0.2, 0.005, 0.0004]}}},
                               "_fit": {"note": "ignored"}})");
  const TableConfig before = TableConfig::load(test::config_path("table.json"));
  {
    ScopedOverlays scope({ConfigOverlay::load(overlay)});
    const TableConfig t = TableConfig::load(test::config_path("table.json"));
    EXPECT_DOUBLE_EQ(t.rods[static_cast<int>(RodRole::Defender)].slide_speed, 0.75);
    EXPECT_DOUBLE_EQ(t.contacts.ball_field.friction[2], 0.0004);
    // the rest is the default
    EXPECT_DOUBLE_EQ(t.rods[static_cast<int>(RodRole::Attacker)].slide_speed,
                     before.rods[static_cast<int>(RodRole::Attacker)].slide_speed);
  }
  // out of scope: the defaults again; the file on disk never changed
  const TableConfig after = TableConfig::load(test::config_path("table.json"));
  EXPECT_DOUBLE_EQ(after.rods[static_cast<int>(RodRole::Defender)].slide_speed,
                   before.rods[static_cast<int>(RodRole::Defender)].slide_speed);
}

TEST(ConfigOverlay, MatchesOnlyTheNamedFile) {
  ScratchDir dir;
  test::write_text(dir / "a.json", R"({"x": 1.0})");
  fs::create_directory(dir / "sub");
  test::write_text(dir / "sub" / "a.json", R"({"x": 1.0})");
  ScopedOverlays scope({ConfigOverlay::parse(R"({"sub/a.json": {"x": 2.0}})", dir / "o.json")});
  EXPECT_DOUBLE_EQ(JsonConfig::load(dir / "a.json").root().number("x", 0, 9), 1.0);
  EXPECT_DOUBLE_EQ(JsonConfig::load(dir / "sub" / "a.json").root().number("x", 0, 9), 2.0);
}

TEST(ConfigOverlay, LaterOverlaysWin) {
  ScratchDir dir;
  test::write_text(dir / "a.json", R"({"x": 1.0, "y": 1.0})");
  ScopedOverlays scope({ConfigOverlay::parse(R"({"a.json": {"x": 2.0, "y": 2.0}})", dir / "o1.json"),
                        ConfigOverlay::parse(R"({"a.json": {"y": 3.0}})", dir / "o2.json")});
  JsonConfig doc = JsonConfig::load(dir / "a.json");
  EXPECT_DOUBLE_EQ(doc.root().number("x", 0, 9), 2.0);
  EXPECT_DOUBLE_EQ(doc.root().number("y", 0, 9), 3.0);
}

TEST(ConfigOverlay, AMisspeltKeyNamesTheOverlayAndTheKey) {
  ScratchDir dir;
  test::write_text(dir / "a.json", R"({"camera": {"noise": 0.003}})");
  ScopedOverlays scope({ConfigOverlay::parse(R"({"a.json": {"camera": {"nosie": 0.004}}})", dir / "o.json")});
  std::string msg = config_error_of([&] { JsonConfig::load(dir / "a.json"); });
  EXPECT_CONTAINS(msg, (dir / "o.json").string());
  EXPECT_CONTAINS(msg, "a.json.camera.nosie");
  EXPECT_CONTAINS(msg, "no such key");
}

TEST(ConfigOverlay, AValueOfAnotherTypeOrLengthIsRejected) {
  ScratchDir dir;
  test::write_text(dir / "a.json", R"({"n": 2, "v": [1.0, 2.0], "s": "x"})");
  auto error_with = [&](const std::string& change) {
    ScopedOverlays scope({ConfigOverlay::parse(R"({"a.json": )" + change + "}", dir / "o.json")});
    return config_error_of([&] { JsonConfig::load(dir / "a.json"); });
  };
  EXPECT_CONTAINS(error_with(R"({"n": 2.5})"), "a.json.n");  // an integer stays an integer
  EXPECT_CONTAINS(error_with(R"({"v": [1.0]})"), "array of 2");
  EXPECT_CONTAINS(error_with(R"({"v": [1.0, "b"]})"), "element 1");
  EXPECT_CONTAINS(error_with(R"({"s": 3})"), "a.json.s");
  EXPECT_CONTAINS(error_with(R"({"n": null})"), "a.json.n");
}

TEST(ConfigOverlay, MalformedOverlaysAreRejectedWhenRead) {
  ScratchDir dir;
  EXPECT_CONTAINS(config_error_of([&] { ConfigOverlay::load(dir / "absent.json"); }), "cannot open overlay");
  EXPECT_CONTAINS(config_error_of([&] { ConfigOverlay::parse("{\"a.json\": {", dir / "o.json"); }), "line 1");
  EXPECT_CONTAINS(config_error_of([&] { ConfigOverlay::parse(R"({"table": {}})", dir / "o.json"); }),
                  "key 'table'");
  EXPECT_CONTAINS(config_error_of([&] { ConfigOverlay::parse(R"({"../a.json": {}})", dir / "o.json"); }),
                  "key '../a.json'");
  EXPECT_CONTAINS(config_error_of([&] { ConfigOverlay::parse(R"({"a.json": 3})", dir / "o.json"); }),
                  "expected an object");
}

TEST(ConfigOverlay, EveryConfigReadIsRememberedAsRead) {
  ScratchDir dir;
  test::write_text(dir / "a.json", R"({"x": 1.0})");
  ScopedOverlays scope({ConfigOverlay::parse(R"({"a.json": {"x": 4.0}})", dir / "o.json")});
  JsonConfig::load(dir / "a.json");
  auto loaded = loaded_configs();
  ASSERT_TRUE(loaded.count((dir / "a.json").lexically_normal().string()));
  EXPECT_DOUBLE_EQ(loaded[(dir / "a.json").lexically_normal().string()]["x"].get<double>(), 4.0);
}

}  // namespace
}  // namespace kicker
