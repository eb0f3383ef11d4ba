// ConsoleConfig: the operator console's numbers, configs/console.json
// (docs/console.md): where it listens, how often the page is fed, and the
// limits that keep a slow or hostile client from costing more than itself.
#pragma once

#include <filesystem>
#include <string>

namespace kicker {

struct ConsoleConfig {
  std::string address = "127.0.0.1";  // listen address unless --console names one
  double stream_rate = 50;             // snapshots per second to each page (Hz)
  int policy_every = 25;               // cycles between two copies of the policy
  int max_streams = 6;                 // pages streaming at once
  int threads = 10;                    // server worker threads
  double answer_timeout = 10;          // s a control request waits for the loop
  int max_body = 4096;                 // bytes of a control request's body
  int token_bytes = 16;                // random bytes of the control token
  // how the server's threads are scheduled beside the control loop (Linux):
  // Idle (SCHED_IDLE: they run only on a core the loop and everything else
  // leave idle), Nice (nice 19, the lowest normal priority), or Normal
  enum class Scheduling { Idle, Nice, Normal } server_scheduling = Scheduling::Idle;

  // throws ConfigError naming the file and key
  static ConsoleConfig load(const std::filesystem::path& file);
};

// where --console [ADDR:]PORT listens
struct ConsoleAddress {
  std::string host;
  int port = 0;  // 0: any free port (printed at start-up)
};
// "8080", "0.0.0.0:8080", "127.0.0.1:0"; throws std::invalid_argument naming
// what is wrong
ConsoleAddress parse_console_address(const std::string& text, const std::string& default_host);

}  // namespace kicker
