#include "kicker/agents/console/server_threads.h"

#include <pthread.h>
#include <sched.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace kicker {

std::string lower_this_thread(ConsoleConfig::Scheduling s) {
  if (s == ConsoleConfig::Scheduling::Normal) return "normal";
#ifdef SCHED_IDLE
  if (s == ConsoleConfig::Scheduling::Idle) {
    sched_param p{};
    p.sched_priority = 0;
    if (pthread_setschedparam(pthread_self(), SCHED_IDLE, &p) == 0) return "SCHED_IDLE";
  }
#endif
  // nice applies per thread on Linux (setpriority on the thread's id)
  const auto tid = static_cast<id_t>(syscall(SYS_gettid));
  if (setpriority(PRIO_PROCESS, tid, 19) == 0) return "nice 19";
  return std::string("normal (could not lower: ") + std::strerror(errno) + ")";
}

IdleTaskQueue::IdleTaskQueue(std::size_t threads, ConsoleConfig::Scheduling s) : pool_(threads), scheduling_(s) {}

void IdleTaskQueue::enqueue(std::function<void()> fn) {
  pool_.enqueue([fn = std::move(fn), s = scheduling_] {
    // a worker lowers itself once, before its first request
    thread_local bool lowered = false;
    if (!lowered) {
      lower_this_thread(s);
      lowered = true;
    }
    fn();
  });
}

}  // namespace kicker
