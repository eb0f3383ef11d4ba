// How the console's server threads give way to the control loop: each one
// lowers its own scheduling (SCHED_IDLE or nice 19, Linux) before it serves,
// so on a machine with few cores the loop always wins a core, and a client
// that polls as fast as it can costs the loop nothing but the cores the loop
// does not need. IdleTaskQueue is httplib's thread pool with every worker
// lowered before its first request.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include <httplib.h>

#include "kicker/agents/console/console_config.h"

namespace kicker {

// lowers the calling thread as `s` says; returns what it got ("SCHED_IDLE",
// "nice 19", "normal", or why not) — never throws
std::string lower_this_thread(ConsoleConfig::Scheduling s);

class IdleTaskQueue final : public httplib::TaskQueue {
 public:
  IdleTaskQueue(std::size_t threads, ConsoleConfig::Scheduling s);
  void enqueue(std::function<void()> fn) override;
  void shutdown() override { pool_.shutdown(); }

 private:
  httplib::ThreadPool pool_;
  ConsoleConfig::Scheduling scheduling_;
};

}  // namespace kicker
