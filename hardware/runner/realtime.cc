#include "kicker/hardware/runner/realtime.h"

#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace kicker {

RealtimeResult enter_realtime(const RealtimeRequest& request) {
  RealtimeResult r;
  sched_param p{};
  p.sched_priority = request.priority;
  if (int e = pthread_setschedparam(pthread_self(), SCHED_FIFO, &p); e == 0) {
    r.fifo = true;
    r.report += "SCHED_FIFO at priority " + std::to_string(request.priority) + ": yes\n";
  } else {
    r.report += "SCHED_FIFO at priority " + std::to_string(request.priority) + ": no (" + std::strerror(e) +
                (e == EPERM ? "; needs CAP_SYS_NICE or an rtprio limit, see ulimit -r" : "") + ")\n";
  }
  if (mlockall(MCL_CURRENT | MCL_FUTURE) == 0) {
    r.locked = true;
    r.report += "memory locked (mlockall): yes\n";
  } else {
    const int e = errno;
    r.report += std::string("memory locked (mlockall): no (") + std::strerror(e) +
                (e == ENOMEM || e == EPERM ? "; needs CAP_IPC_LOCK or a memlock limit, see ulimit -l" : "") + ")\n";
  }
  if (request.cpu < 0) {
    r.pinned = true;
    r.report += "pinned to a core: not asked\n";
  } else {
    const long cores = sysconf(_SC_NPROCESSORS_ONLN);
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(static_cast<std::size_t>(request.cpu), &set);
    const int e = request.cpu < cores ? pthread_setaffinity_np(pthread_self(), sizeof set, &set) : EINVAL;
    if (e == 0) {
      r.pinned = true;
      r.report += "pinned to core " + std::to_string(request.cpu) + ": yes\n";
    } else {
      r.report += "pinned to core " + std::to_string(request.cpu) + ": no (" + std::strerror(e) +
                  (request.cpu >= cores ? "; this machine has " + std::to_string(cores) + " cores" : "") + ")\n";
    }
  }
  return r;
}

void leave_realtime() {
  sched_param p{};
  p.sched_priority = 0;
  pthread_setschedparam(pthread_self(), SCHED_OTHER, &p);
  munlockall();
  cpu_set_t set;
  CPU_ZERO(&set);
  const long cores = sysconf(_SC_NPROCESSORS_ONLN);
  for (long c = 0; c < cores && c < CPU_SETSIZE; ++c) CPU_SET(static_cast<std::size_t>(c), &set);
  pthread_setaffinity_np(pthread_self(), sizeof set, &set);
}

}  // namespace kicker
