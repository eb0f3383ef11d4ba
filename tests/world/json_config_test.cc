// JsonConfig: the validating reader every loader is built on. Each error is a
// ConfigError whose message names the file and the dotted key at fault (or
// the line, for malformed JSON).
#include "kicker/env/world/json_config.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>

#include "world_test_util.h"

namespace kicker {
namespace {

using test::config_error_of;
using test::key_of;
using test::ScratchDir;
namespace fs = std::filesystem;

// ---- files and syntax ------------------------------------------------------

TEST(JsonConfig, MissingFileNamesFile) {
  ScratchDir dir;
  fs::path file = dir / "absent.json";
  std::string msg = config_error_of([&] { JsonConfig::load(file); });
  EXPECT_CONTAINS(msg, file.string());
  EXPECT_CONTAINS(msg, "cannot open");
}

TEST(JsonConfig, LoadReadsAnExistingFile) {
  ScratchDir dir;
  fs::path file = dir / "ok.json";
  test::write_text(file, R"({"a": 0.5})");
  JsonConfig doc = JsonConfig::load(file);
  EXPECT_EQ(doc.file(), file);
  EXPECT_DOUBLE_EQ(doc.root().number("a", 0.0, 1.0), 0.5);
  EXPECT_NO_THROW(doc.finish());
}

TEST(JsonConfig, MalformedJsonNamesFileAndLine) {
  std::string msg = config_error_of([] { JsonConfig::parse("{\n  \"a\": 1,\n  \"b\": ,\n}\n", "x.json"); });
  EXPECT_CONTAINS(msg, "x.json");
  EXPECT_CONTAINS(msg, "line 3");
  EXPECT_CONTAINS(msg, "malformed JSON");
}

TEST(JsonConfig, TrailingCommaIsReportedAtTheClosingBraceLine) {
  std::string msg = config_error_of([] { JsonConfig::parse("{\n  \"a\": 1,\n\n}", "x.json"); });
  EXPECT_CONTAINS(msg, "x.json");
  EXPECT_CONTAINS(msg, "line 4");
}

TEST(JsonConfig, TruncatedDocumentIsMalformed) {
  std::string msg = config_error_of([] { JsonConfig::parse("{\"a\": 1", "x.json"); });
  EXPECT_CONTAINS(msg, "x.json");
  EXPECT_CONTAINS(msg, "line 1");
  EXPECT_CONTAINS(msg, "malformed JSON");
}

TEST(JsonConfig, EmptyTextIsMalformed) {
  std::string msg = config_error_of([] { JsonConfig::parse("", "x.json"); });
  EXPECT_CONTAINS(msg, "x.json");
  EXPECT_CONTAINS(msg, "line 1");
}

TEST(JsonConfig, MalformedFileNamesItsPathAndLine) {
  ScratchDir dir;
  fs::path file = dir / "broken.json";
  test::write_text(file, "{\n  \"a\": 1,\n  \"b\": 2,\n  \"c\": [1, 2,, 3]\n}\n");
  std::string msg = config_error_of([&] { JsonConfig::load(file); });
  EXPECT_CONTAINS(msg, file.string());
  EXPECT_CONTAINS(msg, "line 4");
}

TEST(JsonConfig, TopLevelMustBeAnObject) {
  std::string msg = config_error_of([] { JsonConfig::parse("[1, 2, 3]", "x.json"); });
  EXPECT_CONTAINS(msg, "x.json");
  EXPECT_CONTAINS(msg, "object");
}

// nlohmann::json reports a number too large for a double as out_of_range
// (not parse_error), which JsonConfig::parse does not catch: the exception
// escapes as nlohmann::json::out_of_range instead of a ConfigError.
// Disabled until env/world/json_config.cc handles it (see report).
TEST(JsonConfig, NumberTooLargeForADoubleIsAConfigError) {
  std::string msg = config_error_of([] { JsonConfig::parse("{\n  \"a\": 1e400\n}", "x.json"); });
  EXPECT_CONTAINS(msg, "x.json");
  EXPECT_CONTAINS(msg, "line 2");
}

// ---- missing keys ----------------------------------------------------------

TEST(JsonConfig, MissingKeyNamesFileAndKey) {
  JsonConfig doc = JsonConfig::parse(R"({"a": 1})", "x.json");
  std::string msg = config_error_of([&] { doc.root().number("radius", 0.0, 1.0); });
  EXPECT_CONTAINS(msg, "x.json");
  EXPECT_CONTAINS(msg, key_of("radius"));
  EXPECT_CONTAINS(msg, "missing");
}

TEST(JsonConfig, MissingNestedKeyIsNamedWithDots) {
  JsonConfig doc = JsonConfig::parse(R"({"a": {"c": 1}})", "x.json");
  std::string msg = config_error_of([&] { doc.root().at("a").number("b", 0.0, 1.0); });
  EXPECT_CONTAINS(msg, "x.json");
  EXPECT_CONTAINS(msg, key_of("a.b"));
  EXPECT_CONTAINS(msg, "missing");
}

TEST(JsonConfig, MissingDeeplyNestedKeyIsNamedWithEveryLevel) {
  JsonConfig doc = JsonConfig::parse(R"({"rods": {"midfield": {"x": 0.1}}})", "x.json");
  std::string msg =
      config_error_of([&] { doc.root().at("rods").at("midfield").number("travel", 0.0, 1.0); });
  EXPECT_CONTAINS(msg, "x.json");
  EXPECT_CONTAINS(msg, key_of("rods.midfield.travel"));
}

TEST(JsonConfig, MissingObjectNamesFileAndKey) {
  JsonConfig doc = JsonConfig::parse(R"({"a": {}})", "x.json");
  std::string msg = config_error_of([&] { doc.root().at("a").at("b"); });
  EXPECT_CONTAINS(msg, "x.json");
  EXPECT_CONTAINS(msg, key_of("a.b"));
  EXPECT_CONTAINS(msg, "missing");
}

TEST(JsonConfig, HasReportsPresenceWithoutThrowing) {
  JsonConfig doc = JsonConfig::parse(R"({"a": {"b": 1}, "n": 2})", "x.json");
  EXPECT_TRUE(doc.root().has("a"));
  EXPECT_FALSE(doc.root().has("b"));
  EXPECT_TRUE(doc.root().at("a").has("b"));
}

// ---- wrong types -----------------------------------------------------------

TEST(JsonConfig, StringWhereNumberBelongsNamesFileKeyAndType) {
  JsonConfig doc = JsonConfig::parse(R"({"a": {"b": "0.5"}})", "x.json");
  std::string msg = config_error_of([&] { doc.root().at("a").number("b", 0.0, 1.0); });
  EXPECT_CONTAINS(msg, "x.json");
  EXPECT_CONTAINS(msg, key_of("a.b"));
  EXPECT_CONTAINS(msg, "expected a number");
  EXPECT_CONTAINS(msg, "string");
}

TEST(JsonConfig, PositiveRejectsANonNumber) {
  JsonConfig doc = JsonConfig::parse(R"({"a": null})", "x.json");
  std::string msg = config_error_of([&] { doc.root().positive("a"); });
  EXPECT_CONTAINS(msg, "x.json");
  EXPECT_CONTAINS(msg, key_of("a"));
  EXPECT_CONTAINS(msg, "expected a number");
}

TEST(JsonConfig, FractionWhereIntegerBelongsNamesFileAndKey) {
  JsonConfig doc = JsonConfig::parse(R"({"a": {"n": 2.5}})", "x.json");
  std::string msg = config_error_of([&] { doc.root().at("a").integer("n", 0, 10); });
  EXPECT_CONTAINS(msg, "x.json");
  EXPECT_CONTAINS(msg, key_of("a.n"));
  EXPECT_CONTAINS(msg, "expected an integer");
}

TEST(JsonConfig, NegativeWhereUnsignedBelongsNamesFileAndKey) {
  JsonConfig doc = JsonConfig::parse(R"({"seed": -1})", "x.json");
  std::string msg = config_error_of([&] { doc.root().uint64("seed"); });
  EXPECT_CONTAINS(msg, "x.json");
  EXPECT_CONTAINS(msg, key_of("seed"));
  EXPECT_CONTAINS(msg, "non-negative integer");
}

TEST(JsonConfig, Uint64ReadsTheFullRange) {
  JsonConfig doc = JsonConfig::parse(R"({"seed": 18446744073709551615})", "x.json");
  EXPECT_EQ(doc.root().uint64("seed"), UINT64_MAX);
}

TEST(JsonConfig, NumberWhereBooleanBelongsNamesFileAndKey) {
  JsonConfig doc = JsonConfig::parse(R"({"flag": 1})", "x.json");
  std::string msg = config_error_of([&] { doc.root().boolean("flag"); });
  EXPECT_CONTAINS(msg, "x.json");
  EXPECT_CONTAINS(msg, key_of("flag"));
  EXPECT_CONTAINS(msg, "true or false");
}

TEST(JsonConfig, NumberWhereStringBelongsNamesFileAndKey) {
  JsonConfig doc = JsonConfig::parse(R"({"r": {"camera": 3}})", "x.json");
  std::string msg = config_error_of([&] { doc.root().at("r").string("camera"); });
  EXPECT_CONTAINS(msg, "x.json");
  EXPECT_CONTAINS(msg, key_of("r.camera"));
  EXPECT_CONTAINS(msg, "expected a string");
}

TEST(JsonConfig, ScalarWhereObjectBelongsNamesFileAndKey) {
  JsonConfig doc = JsonConfig::parse(R"({"a": {"b": 7}})", "x.json");
  std::string msg = config_error_of([&] { doc.root().at("a").at("b"); });
  EXPECT_CONTAINS(msg, "x.json");
  EXPECT_CONTAINS(msg, key_of("a.b"));
  EXPECT_CONTAINS(msg, "expected an object");
}

TEST(JsonConfig, ArrayOfWrongLengthNamesFileAndKey) {
  JsonConfig doc = JsonConfig::parse(R"({"a": {"v": [1, 2]}})", "x.json");
  std::string msg = config_error_of([&] { doc.root().at("a").numbers<3>("v", 0.0, 10.0); });
  EXPECT_CONTAINS(msg, "x.json");
  EXPECT_CONTAINS(msg, key_of("a.v"));
  EXPECT_CONTAINS(msg, "array of 3");
}

TEST(JsonConfig, ScalarWhereArrayBelongsNamesFileAndKey) {
  JsonConfig doc = JsonConfig::parse(R"({"v": 1})", "x.json");
  std::string msg = config_error_of([&] { doc.root().numbers<2>("v", 0.0, 10.0); });
  EXPECT_CONTAINS(msg, "x.json");
  EXPECT_CONTAINS(msg, key_of("v"));
}

TEST(JsonConfig, NonNumericArrayElementNamesFileKeyAndIndex) {
  JsonConfig doc = JsonConfig::parse(R"({"a": {"v": [1, "two", 3]}})", "x.json");
  std::string msg = config_error_of([&] { doc.root().at("a").numbers<3>("v", 0.0, 10.0); });
  EXPECT_CONTAINS(msg, "x.json");
  EXPECT_CONTAINS(msg, key_of("a.v"));
  EXPECT_CONTAINS(msg, "element 1");
}

// ---- ranges ----------------------------------------------------------------

TEST(JsonConfig, NumberAboveRangeNamesFileKeyAndValue) {
  JsonConfig doc = JsonConfig::parse(R"({"a": {"b": 2.5}})", "x.json");
  std::string msg = config_error_of([&] { doc.root().at("a").number("b", 0.0, 1.0); });
  EXPECT_CONTAINS(msg, "x.json");
  EXPECT_CONTAINS(msg, key_of("a.b"));
  EXPECT_CONTAINS(msg, "out of range");
  EXPECT_CONTAINS(msg, "2.5");
}

TEST(JsonConfig, NumberBelowRangeNamesFileAndKey) {
  JsonConfig doc = JsonConfig::parse(R"({"b": -0.1})", "x.json");
  std::string msg = config_error_of([&] { doc.root().number("b", 0.0, 1.0); });
  EXPECT_CONTAINS(msg, "x.json");
  EXPECT_CONTAINS(msg, key_of("b"));
  EXPECT_CONTAINS(msg, "out of range");
}

TEST(JsonConfig, NumberRangeIncludesItsBounds) {
  JsonConfig doc = JsonConfig::parse(R"({"lo": 0.25, "hi": 0.75, "int": 3})", "x.json");
  EXPECT_DOUBLE_EQ(doc.root().number("lo", 0.25, 0.75), 0.25);
  EXPECT_DOUBLE_EQ(doc.root().number("hi", 0.25, 0.75), 0.75);
  EXPECT_EQ(doc.root().integer("int", 3, 3), 3);
}

TEST(JsonConfig, IntegerOutOfRangeNamesFileAndKey) {
  JsonConfig doc = JsonConfig::parse(R"({"rod": {"figures": 12}})", "x.json");
  std::string msg = config_error_of([&] { doc.root().at("rod").integer("figures", 1, 11); });
  EXPECT_CONTAINS(msg, "x.json");
  EXPECT_CONTAINS(msg, key_of("rod.figures"));
  EXPECT_CONTAINS(msg, "out of range");
}

TEST(JsonConfig, IntegerBeyondIntRangeIsRejected) {
  JsonConfig doc = JsonConfig::parse(R"({"n": 4294967296})", "x.json");
  std::string msg = config_error_of([&] { doc.root().integer("n", -10, 10); });
  EXPECT_CONTAINS(msg, "x.json");
  EXPECT_CONTAINS(msg, key_of("n"));
  EXPECT_CONTAINS(msg, "out of range");
}

// integer() converts with get<long long>(), so an unsigned value above
// INT64_MAX wraps to a negative number: 2^64 − 1 reads as −1 and is accepted
// by any range that holds −1. Disabled until env/world/json_config.cc is
// fixed (see report).
TEST(JsonConfig, IntegerAboveInt64RangeIsRejected) {
  JsonConfig doc = JsonConfig::parse(R"({"n": 18446744073709551615})", "x.json");
  std::string msg = config_error_of([&] { doc.root().integer("n", -10, 10); });
  EXPECT_CONTAINS(msg, "x.json");
  EXPECT_CONTAINS(msg, key_of("n"));
  EXPECT_CONTAINS(msg, "out of range");
}

TEST(JsonConfig, PositiveRejectsZeroAndNegativeValues) {
  JsonConfig doc = JsonConfig::parse(R"({"s": {"zero": 0, "neg": -3.0, "ok": 1e-9}})", "x.json");
  JsonConfig::Node s = doc.root().at("s");
  std::string zero = config_error_of([&] { s.positive("zero"); });
  EXPECT_CONTAINS(zero, "x.json");
  EXPECT_CONTAINS(zero, key_of("s.zero"));
  EXPECT_CONTAINS(zero, "positive");
  std::string neg = config_error_of([&] { s.positive("neg"); });
  EXPECT_CONTAINS(neg, "x.json");
  EXPECT_CONTAINS(neg, key_of("s.neg"));
  EXPECT_DOUBLE_EQ(s.positive("ok"), 1e-9);
}

TEST(JsonConfig, ArrayElementOutOfRangeNamesFileKeyAndIndex) {
  JsonConfig doc = JsonConfig::parse(R"({"c": {"rgba": [0.1, 0.2, 1.5, 1.0]}})", "x.json");
  std::string msg = config_error_of([&] { doc.root().at("c").numbers<4>("rgba", 0.0, 1.0); });
  EXPECT_CONTAINS(msg, "x.json");
  EXPECT_CONTAINS(msg, key_of("c.rgba"));
  EXPECT_CONTAINS(msg, "element 2");
  EXPECT_CONTAINS(msg, "out of range");
}

TEST(JsonConfig, NumbersReadsEveryElement) {
  JsonConfig doc = JsonConfig::parse(R"({"v": [0.5, 0.01, 3]})", "x.json");
  std::array<double, 3> v = doc.root().numbers<3>("v", 0.0, 10.0);
  EXPECT_DOUBLE_EQ(v[0], 0.5);
  EXPECT_DOUBLE_EQ(v[1], 0.01);
  EXPECT_DOUBLE_EQ(v[2], 3.0);
}

// ---- fail() ------------------------------------------------------------------

TEST(JsonConfig, FailNamesFileAndChildKey) {
  JsonConfig doc = JsonConfig::parse(R"({"a": {"b": 1}})", "x.json");
  JsonConfig::Node a = doc.root().at("a");
  EXPECT_EQ(a.key(), "a");
  std::string msg = config_error_of([&] { a.fail("b", "too big for the table"); });
  EXPECT_CONTAINS(msg, "x.json");
  EXPECT_CONTAINS(msg, key_of("a.b"));
  EXPECT_CONTAINS(msg, "too big for the table");
}

TEST(JsonConfig, FailWithoutANameNamesTheNodeItself) {
  JsonConfig doc = JsonConfig::parse(R"({"a": {"b": {}}})", "x.json");
  JsonConfig::Node b = doc.root().at("a").at("b");
  std::string msg = config_error_of([&] { b.fail("", "inconsistent"); });
  EXPECT_CONTAINS(msg, "x.json");
  EXPECT_CONTAINS(msg, key_of("a.b"));
  EXPECT_CONTAINS(msg, "inconsistent");
}

// ---- finish(): unknown keys -------------------------------------------------

TEST(JsonConfig, FinishAcceptsADocumentWhoseKeysWereAllRead) {
  JsonConfig doc = JsonConfig::parse(R"({"a": 1, "o": {"b": true, "v": [1, 2]}})", "x.json");
  doc.root().number("a", 0.0, 2.0);
  JsonConfig::Node o = doc.root().at("o");
  o.boolean("b");
  o.numbers<2>("v", 0.0, 5.0);
  EXPECT_NO_THROW(doc.finish());
}

TEST(JsonConfig, MisspeltKeyIsReportedByFinish) {
  JsonConfig doc = JsonConfig::parse(R"({"radius": 1, "raduis": 2})", "x.json");
  doc.root().number("radius", 0.0, 5.0);
  std::string msg = config_error_of([&] { doc.finish(); });
  EXPECT_CONTAINS(msg, "x.json");
  EXPECT_CONTAINS(msg, key_of("raduis"));
  EXPECT_CONTAINS(msg, "unknown key");
}

TEST(JsonConfig, MisspeltNestedKeyIsReportedWithDots) {
  JsonConfig doc = JsonConfig::parse(R"({"ball": {"radius": 0.01, "mas": 0.03}})", "x.json");
  doc.root().at("ball").number("radius", 0.0, 1.0);
  std::string msg = config_error_of([&] { doc.finish(); });
  EXPECT_CONTAINS(msg, "x.json");
  EXPECT_CONTAINS(msg, key_of("ball.mas"));
}

TEST(JsonConfig, UnreadObjectIsReportedAtItsOwnKey) {
  JsonConfig doc = JsonConfig::parse(R"({"a": 1, "extra": {"b": 1, "c": 2}})", "x.json");
  doc.root().number("a", 0.0, 2.0);
  std::string msg = config_error_of([&] { doc.finish(); });
  EXPECT_CONTAINS(msg, "x.json");
  EXPECT_CONTAINS(msg, key_of("extra"));
}

TEST(JsonConfig, HasDoesNotCountAsReading) {
  JsonConfig doc = JsonConfig::parse(R"({"a": 1})", "x.json");
  EXPECT_TRUE(doc.root().has("a"));
  std::string msg = config_error_of([&] { doc.finish(); });
  EXPECT_CONTAINS(msg, "x.json");
  EXPECT_CONTAINS(msg, key_of("a"));
}

TEST(JsonConfig, FinishIgnoresKeysStartingWithUnderscore) {
  JsonConfig doc = JsonConfig::parse(
      R"({"_comment": "top", "a": 1, "o": {"_comment": "nested", "_x": {"y": 1}, "b": 2}})",
      "x.json");
  doc.root().number("a", 0.0, 2.0);
  doc.root().at("o").number("b", 0.0, 2.0);
  EXPECT_NO_THROW(doc.finish());
}

TEST(JsonConfig, FinishOfALoadedFileNamesThePath) {
  ScratchDir dir;
  fs::path file = dir / "typo.json";
  test::write_text(file, R"({"sim": {"control_period": 0.02, "contol_period": 0.02}})");
  JsonConfig doc = JsonConfig::load(file);
  doc.root().at("sim").number("control_period", 0.0, 1.0);
  std::string msg = config_error_of([&] { doc.finish(); });
  EXPECT_CONTAINS(msg, file.string());
  EXPECT_CONTAINS(msg, key_of("sim.contol_period"));
}

// ---- file_path(): relative to the config file ------------------------------

TEST(JsonConfig, FilePathResolvesRelativeToTheConfigDirectory) {
  JsonConfig doc = JsonConfig::parse(R"({"table": "table.json", "o": {"model": "sub/m.xml"}})",
                                     "/data/configs/sim.json");
  EXPECT_EQ(doc.root().file_path("table"), fs::path("/data/configs/table.json"));
  EXPECT_EQ(doc.root().at("o").file_path("model"), fs::path("/data/configs/sub/m.xml"));
}

TEST(JsonConfig, FilePathIsLexicallyNormalised) {
  JsonConfig doc = JsonConfig::parse(R"({"model": "../assets/./table.xml"})", "/data/configs/sim.json");
  EXPECT_EQ(doc.root().file_path("model"), fs::path("/data/assets/table.xml"));
}

TEST(JsonConfig, AbsoluteFilePathIsKept) {
  JsonConfig doc = JsonConfig::parse(R"({"model": "/opt/kicker/table.xml"})", "/data/configs/sim.json");
  EXPECT_EQ(doc.root().file_path("model"), fs::path("/opt/kicker/table.xml"));
}

TEST(JsonConfig, FilePathOfAConfigWithoutDirectoryStaysRelative) {
  JsonConfig doc = JsonConfig::parse(R"({"table": "table.json"})", "sim.json");
  EXPECT_EQ(doc.root().file_path("table"), fs::path("table.json"));
}

TEST(JsonConfig, FilePathOfALoadedFileResolvesNextToIt) {
  ScratchDir dir;
  fs::create_directory(dir / "cfg");
  fs::path file = dir / "cfg" / "main.json";
  test::write_text(file, R"({"data": "data.bin", "up": "../other/x.json"})");
  JsonConfig doc = JsonConfig::load(file);
  EXPECT_EQ(doc.root().file_path("data"), (dir.path() / "cfg" / "data.bin").lexically_normal());
  EXPECT_EQ(doc.root().file_path("up"), (dir.path() / "other" / "x.json").lexically_normal());
}

TEST(JsonConfig, EmptyFilePathNamesFileAndKey) {
  JsonConfig doc = JsonConfig::parse(R"({"o": {"model": ""}})", "x.json");
  std::string msg = config_error_of([&] { doc.root().at("o").file_path("model"); });
  EXPECT_CONTAINS(msg, "x.json");
  EXPECT_CONTAINS(msg, key_of("o.model"));
  EXPECT_CONTAINS(msg, "empty path");
}

TEST(JsonConfig, NonStringFilePathNamesFileAndKey) {
  JsonConfig doc = JsonConfig::parse(R"({"model": 42})", "x.json");
  std::string msg = config_error_of([&] { doc.root().file_path("model"); });
  EXPECT_CONTAINS(msg, "x.json");
  EXPECT_CONTAINS(msg, key_of("model"));
  EXPECT_CONTAINS(msg, "expected a string");
}

}  // namespace
}  // namespace kicker
