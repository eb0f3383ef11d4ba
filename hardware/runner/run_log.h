// RunLog: the runner's log, one JSON object per line (the thesis's §6.3.4
// log of play): observations, decisions, transitions, goals, safety events
// and policy changes, each with the runner's time "t" (s) and a "type".
//
// The 20 ms cycle never waits for it and never allocates in it: push()
// copies a LogLine (fixed-size data) into a bounded queue allocated at
// construction; a writer thread of its own formats the lines and writes
// them. When the queue is full, push() drops the line and counts it; the
// writer then writes a line {"type":"log_dropped","lines":N} saying how
// many were lost since the last such line. flush() and the destructor wait
// until everything queued is on disk.
//
//   {"t":12.34,"type":"decision","state":"AttackerLeft0Still","action":"KickFastForward"}
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "kicker/hardware/runner/log_line.h"

namespace kicker {

class RunLog {
 public:
  // appends to `file` (created if missing), with room for `queue_capacity`
  // lines in the queue (runner.log_queue in configs/hardware.json); throws
  // std::runtime_error naming the file when it cannot be opened
  explicit RunLog(const std::filesystem::path& file, std::size_t queue_capacity = 1024);
  ~RunLog();
  RunLog(const RunLog&) = delete;
  RunLog& operator=(const RunLog&) = delete;

  // queues one line without allocating; false when the queue was full (the
  // line is dropped and counted)
  bool push(const LogLine& line);
  // one line from a JSON object's fields, "t" and "type" in front (outside
  // the cycle: this one allocates); nested values are kept as JSON text of
  // at most LogField::kMaxText − 1 bytes
  void write(double t, const char* type, const nlohmann::json& fields = nlohmann::json::object());
  // waits until every queued line is written, then flushes the file
  void flush();
  long lines() const { return pushed_.load(); }            // lines queued
  std::uint64_t dropped() const { return dropped_.load(); }  // lines lost to a full queue
  std::size_t capacity() const { return ring_.size(); }
  const std::filesystem::path& file() const { return file_; }

 private:
  void writer();
  void format(const LogLine& line);

  std::filesystem::path file_;
  std::ofstream out_;
  std::vector<LogLine> ring_;  // the queue: ring_[head_ .. head_ + size_)
  std::size_t head_ = 0, size_ = 0;
  bool writing_ = false;       // the writer holds a line it took off the queue
  bool stop_ = false;
  std::mutex mutex_;
  std::condition_variable wake_, drained_;
  std::atomic<long> pushed_{0};
  std::atomic<std::uint64_t> dropped_{0};
  std::uint64_t dropped_reported_ = 0;  // writer thread only
  std::thread thread_;
};

}  // namespace kicker
