// FaultPlan: the faults an InProcessBus injects, for tests of everything that
// talks CAN. Each rule is active in a window of bus time and matches frames by
// identifier and sending port; frame faults may be limited in count and drawn
// with a probability from the bus's seeded generator (deterministic).
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "kicker/hardware/can/can_frame.h"

namespace kicker {

enum class FaultKind {
  Drop,         // the frame is lost (the sender still sees SendStatus::Sent)
  Delay,        // delivered `delay` seconds late
  Duplicate,    // delivered twice
  Reorder,      // held back and delivered just after the next frame on the bus
  ForceState,   // the port(s) report `state`; BusOff also stops their traffic
  TxQueueFull,  // the sender's transmit queue is full until the window ends
};
const char* fault_kind_name(FaultKind k);

struct FaultRule {
  static constexpr double kForever = std::numeric_limits<double>::infinity();
  static constexpr std::int64_t kAnyId = -1;

  FaultKind kind = FaultKind::Drop;
  double start = 0;                // s, bus time the rule starts
  double end = kForever;           // s, bus time it ends (exclusive)
  std::int64_t id = kAnyId;        // frame identifier to match, or any
  std::string port;                // sending port (frame faults, TxQueueFull) or
                                   // affected port (ForceState); empty = every port
  int count = -1;                  // frame faults: at most this many frames; −1 = no limit
  double probability = 1.0;        // frame faults: chance per matching frame
  double delay = 0;                // Delay: s added to the delivery time
  BusState state = BusState::BusOff;  // ForceState: the state reported

  bool active(double t) const { return t >= start && t < end; }
};

struct FaultPlan {
  std::vector<FaultRule> rules;
  FaultPlan& add(const FaultRule& r) {
    rules.push_back(r);
    return *this;
  }
};

}  // namespace kicker
