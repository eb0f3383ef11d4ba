// ControlQueue: control requests from the console's server threads to the
// control loop, and the loop's answers back. The loop takes requests with
// try_pop() at a cycle boundary and never waits for the lock; a server thread
// waits (bounded) for the answer to its own request. Bounded: a full queue
// refuses a request, so no client can pile up work for the loop.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <map>
#include <mutex>
#include <optional>
#include <string>

#include "kicker/agents/console/console_request.h"

namespace kicker {

struct ConsoleAnswer {
  int status = 200;  // HTTP status: 200 done, 409 not possible now, 500 failed
  std::string body;  // JSON
};

class ControlQueue {
 public:
  explicit ControlQueue(int capacity = 8);

  // a server thread: queues `r` and returns its id; nullopt when the queue
  // is full or closed
  std::optional<std::uint64_t> push(ConsoleRequest r);
  // a server thread: the answer to `id`, or nullopt after `timeout` s
  std::optional<ConsoleAnswer> wait(std::uint64_t id, double timeout);

  // the loop: the oldest request, or nullopt (none, or a server thread holds the lock)
  std::optional<ConsoleRequest> try_pop();
  // the loop: answers request `id` (dropped if its client gave up)
  void answer(std::uint64_t id, ConsoleAnswer a);

  // the run is over: waiting clients are told so, no new request is queued
  void close();

 private:
  std::mutex mutex_;
  std::condition_variable answered_;
  std::deque<ConsoleRequest> pending_;
  std::map<std::uint64_t, std::optional<ConsoleAnswer>> waiting_;
  std::size_t capacity_;
  std::uint64_t next_id_ = 1;
  bool closed_ = false;
};

}  // namespace kicker
