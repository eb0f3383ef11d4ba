// InProcessBus: a CAN bus in user space for tests and emulators in the same
// process. Ports attached to it see each other's frames (never their own), in
// send order, delivered on the bus clock; a FaultPlan injects losses, delays,
// duplicates, reordering, forced error states and full transmit queues.
// Time is the bus clock's: on a ManualClock nothing waits and a frame sent at
// t with delay d is received once the clock reads t + d. Thread-safe.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "kicker/hardware/can/can_transport.h"
#include "kicker/hardware/can/fault_plan.h"

namespace kicker {

// counts of what the bus did, for tests and logs
struct BusStats {
  std::uint64_t sent = 0;         // frames accepted from senders
  std::uint64_t delivered = 0;    // frame copies put into receive queues
  std::uint64_t dropped = 0;      // Drop faults applied
  std::uint64_t delayed = 0;      // Delay faults applied
  std::uint64_t duplicated = 0;   // Duplicate faults applied
  std::uint64_t reordered = 0;    // Reorder faults applied
  std::uint64_t refused = 0;      // sends refused (bus-off, full queue, invalid)
};

class InProcessBus {
 public:
  explicit InProcessBus(const Clock& clock, FaultPlan plan = {}, std::uint64_t seed = 1);
  ~InProcessBus();
  InProcessBus(const InProcessBus&) = delete;
  InProcessBus& operator=(const InProcessBus&) = delete;

  // a new node on the bus; `name` is what fault rules match. The port must
  // not outlive the bus.
  std::unique_ptr<CanTransport> attach(const std::string& name);

  void set_fault_plan(FaultPlan plan);
  BusStats stats() const;
  const Clock& clock() const { return clock_; }

 private:
  class Port;
  struct Queued {
    CanFrame frame;
    double deliver_at;
    std::uint64_t seq;  // tie-break: send order
  };

  SendStatus send_from(Port& from, const CanFrame& frame, double deadline);
  CanEvent receive_at(Port& port, double timeout);
  BusState state_of(const Port& port, double t) const;  // under mutex_
  void deliver(const Port& from, const CanFrame& frame, double at);  // under mutex_
  bool draw(FaultRule& rule);  // under mutex_: count and probability
  void detach(Port* port);

  const Clock& clock_;
  mutable std::mutex mutex_;
  std::condition_variable arrived_;
  FaultPlan plan_;
  std::mt19937_64 rng_;
  std::vector<Port*> ports_;
  std::uint64_t seq_ = 0;
  // a frame held back by a Reorder fault, with its sender and delivery delay
  struct Held {
    const Port* from;
    CanFrame frame;
    double extra_delay;
  };
  std::optional<Held> held_;
  BusStats stats_;
};

}  // namespace kicker
