// load_config_section: one section of a shared config file, with errors
// naming the file and full key, unknown keys checked in that section only.
#include "kicker/hardware/can/config_section.h"

#include <gtest/gtest.h>

#include "can_test_util.h"

namespace kicker {
namespace {

TEST(ConfigSection, KeepsOnlyTheSectionAndItsFullKeys) {
  test::TempFile f(R"({"a": {"x": 1.5}, "b": {"y": 2}})");
  JsonConfig doc = load_config_section(f.path(), "a");
  EXPECT_DOUBLE_EQ(doc.root().at("a").number("x", 0, 2), 1.5);
  EXPECT_NO_THROW(doc.finish());  // "b" is not this section's business
  EXPECT_FALSE(doc.root().has("b"));
}

TEST(ConfigSection, UnreadKeyInTheSectionFailsFinish) {
  test::TempFile f(R"({"a": {"x": 1.5, "z": 0}})");
  JsonConfig doc = load_config_section(f.path(), "a");
  doc.root().at("a").number("x", 0, 2);
  std::string msg = test::config_error_of([&] { doc.finish(); });
  EXPECT_NE(msg.find("a.z"), std::string::npos) << msg;
  EXPECT_NE(msg.find(f.path().string()), std::string::npos) << msg;
}

TEST(ConfigSection, MissingFileAndMalformedJsonAreConfigErrors) {
  std::string msg = test::config_error_of([] { load_config_section("/nonexistent/hardware.json", "a"); });
  EXPECT_NE(msg.find("cannot open"), std::string::npos) << msg;
  test::TempFile bad("{\"a\": ");
  msg = test::config_error_of([&] { load_config_section(bad.path(), "a"); });
  EXPECT_NE(msg.find("malformed"), std::string::npos) << msg;
}

}  // namespace
}  // namespace kicker
