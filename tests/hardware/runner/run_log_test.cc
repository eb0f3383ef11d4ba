// RunLog: one JSON object per line, time and type first, appended.
#include "kicker/hardware/runner/run_log.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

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

TEST(RunLog, LinesOfTheLoopKeepTheirFieldsAndTypes) {
  const std::filesystem::path p = temp_log("kicker_run_log_line.jsonl");
  {
    RunLog log(p);
    const double rods[4] = {0.01, -0.5, 0.02, 0.25};
    const double ball[2] = {0.1, -0.2};
    log.push(LogLine(2.0, "obs").numbers("ball", ball).numbers("rods", rods, 2).null("none").boolean("b", true)
                 .integer("n", 7).number("x", 0.125).text("mode", "Dribble"));
  }
  std::ifstream in(p);
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  EXPECT_EQ(line,
            "{\"t\":2.0,\"type\":\"obs\",\"ball\":[0.1,-0.2],\"rods\":[[0.01,-0.5],[0.02,0.25]],\"none\":null,"
            "\"b\":true,\"n\":7,\"x\":0.125,\"mode\":\"Dribble\"}");
}

TEST(RunLog, AFullQueueDropsAndCountsLinesAndTheLogSaysHowMany) {
  // the log's file is a pipe that nobody reads yet: the writer thread
  // blocks once the pipe is full, the queue (16 lines) fills, and every
  // further line is dropped without push() waiting
  const std::filesystem::path p = temp_log("kicker_run_log_fifo");
  ASSERT_EQ(::mkfifo(p.c_str(), 0600), 0);
  const int reader = ::open(p.c_str(), O_RDONLY | O_NONBLOCK);
  ASSERT_GE(reader, 0);
  std::string text;
  long pushed = 0, refused = 0;
  std::thread drain;
  {
    RunLog log(p, 16);
    for (int i = 0; i < 5000; ++i) {
      LogLine l(i * 0.02, "obs");
      l.text("mode", "a line of about a hundred bytes, so that the pipe fills after some hundreds of them");
      (log.push(l) ? pushed : refused) += 1;
    }
    EXPECT_GT(refused, 0);
    EXPECT_EQ(log.lines(), pushed);
    EXPECT_EQ(static_cast<long>(log.dropped()), refused);
    // now read, until the log closes the pipe: the writer drains the queue
    // and reports the loss
    drain = std::thread([&] {
      ::fcntl(reader, F_SETFL, 0);
      char buf[4096];
      for (ssize_t n; (n = ::read(reader, buf, sizeof buf)) > 0;) text.append(buf, static_cast<std::size_t>(n));
    });
    log.flush();
    EXPECT_TRUE(log.push(LogLine(200, "stopped")));
    ++pushed;
  }
  drain.join();
  ::close(reader);
  std::filesystem::remove(p);
  long lines = 0, reported = 0;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    nlohmann::json j = nlohmann::json::parse(line);
    if (j["type"] == "log_dropped") reported += j["lines"].get<long>();
    else ++lines;
  }
  EXPECT_EQ(lines, pushed);      // every line queued was written
  EXPECT_EQ(reported, refused);  // and the log says how many were not
}

}  // namespace
}  // namespace kicker
