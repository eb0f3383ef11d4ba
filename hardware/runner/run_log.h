// RunLog: the runner's log, one JSON object per line (the thesis's §6.3.4
// log of play): observations, decisions, transitions, goals, safety events
// and policy changes, each with the runner's time "t" (s) and a "type".
// Lines are buffered and flushed every `flush_every` lines and on close, so
// that logging never holds the 20 ms cycle for a disk write.
//
//   {"t":12.34,"type":"decision","state":"AttackerLeft0Still","action":"KickFastForward"}
#pragma once

#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

namespace kicker {

class RunLog {
 public:
  // appends to `file` (created if missing); throws std::runtime_error
  // naming the file when it cannot be opened
  explicit RunLog(const std::filesystem::path& file, int flush_every = 50);
  ~RunLog();
  RunLog(const RunLog&) = delete;
  RunLog& operator=(const RunLog&) = delete;

  // one line: `fields` with "t" and "type" in front
  void write(double t, const char* type, const nlohmann::json& fields = nlohmann::json::object());
  void flush();
  long lines() const { return lines_; }
  const std::filesystem::path& file() const { return file_; }

 private:
  std::filesystem::path file_;
  std::ofstream out_;
  int flush_every_;
  long lines_ = 0;
};

}  // namespace kicker
