// Real-time scheduling for the runner's loop (kicker run --realtime): the
// calling thread asks for SCHED_FIFO at a set priority, the process locks
// its memory (mlockall: no page fault in the cycle) and the thread is pinned
// to one core. Each of the three is tried on its own; what could not be
// had is reported with the reason (typically EPERM without CAP_SYS_NICE or
// a memlock limit), and the loop then runs without it.
#pragma once

#include <string>

namespace kicker {

struct RealtimeRequest {
  int priority = 80;  // SCHED_FIFO priority, 1..99
  int cpu = 1;        // the core to pin to; −1: not pinned
};

struct RealtimeResult {
  bool fifo = false, locked = false, pinned = false;
  std::string report;  // one line per part: what was got or why not
  bool all() const { return fifo && locked && pinned; }
};

// applies to the calling thread (and mlockall to the process)
RealtimeResult enter_realtime(const RealtimeRequest& request);
// back to SCHED_OTHER, memory unlocked, every core allowed (benchmarks that
// compare with and without in one run)
void leave_realtime();

}  // namespace kicker
