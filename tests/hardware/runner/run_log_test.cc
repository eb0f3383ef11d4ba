// RunLog: one JSON object per line, time and type first, appended.
#include "kicker/hardware/runner/run_log.h"

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

namespace kicker {
namespace {

std::filesystem::path temp_log(const char* name) {
  std::filesystem::path p = std::filesystem::temp_directory_path() / name;
  std::filesystem::remove(p);
  return p;
}

TEST(RunLog, WritesOneJsonObjectPerLineWithTimeAndTypeFirst) {
  const std::filesystem::path p = temp_log("kicker_run_log_test.jsonl");
  {
    RunLog log(p, 1000);
    log.write(1.5, "decision", {{"state", "AttackerLeft0Still"}, {"action", "KickFastForward"}});
    log.write(1.52, "goal", {{"for", "robot"}});
    EXPECT_EQ(log.lines(), 2);
  }  // flushed on close
  std::ifstream in(p);
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  EXPECT_EQ(line.rfind("{\"t\":1.5,\"type\":\"decision\"", 0), 0u) << line;
  nlohmann::json j = nlohmann::json::parse(line);
  EXPECT_EQ(j["action"], "KickFastForward");
  ASSERT_TRUE(std::getline(in, line));
  EXPECT_EQ(nlohmann::json::parse(line)["for"], "robot");
  EXPECT_FALSE(std::getline(in, line));
}

TEST(RunLog, AppendsToAnExistingLog) {
  const std::filesystem::path p = temp_log("kicker_run_log_append.jsonl");
  { RunLog(p).write(0, "start"); }
  { RunLog(p).write(1, "start"); }
  std::ifstream in(p);
  int lines = 0;
  for (std::string l; std::getline(in, l);) ++lines;
  EXPECT_EQ(lines, 2);
}

TEST(RunLog, NamesTheFileItCannotOpen) {
  try {
    RunLog log("/nonexistent-dir/run.jsonl");
    FAIL() << "opened";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-dir/run.jsonl"), std::string::npos);
  }
}

}  // namespace
}  // namespace kicker
