// CanBridge: joins two CAN transports, as a gateway does: every frame
// received on one side is sent on the other, and a bus state announced on
// one side is passed on where the other side can announce it (UdpTransport).
// A drive emulator in another process is an InProcessBus of
// FakeCia402Drives bridged to a UdpTransport facing the master.
#pragma once

#include <cstdint>

#include "kicker/hardware/can/can_transport.h"

namespace kicker {

class UdpTransport;

class CanBridge {
 public:
  CanBridge(CanTransport& a, CanTransport& b) : a_(a), b_(b) {}
  // forwards everything pending on both sides (never waits); returns the
  // number of frames forwarded
  int pump();
  std::uint64_t forwarded() const { return forwarded_; }
  std::uint64_t failed() const { return failed_; }  // sends the other side refused

 private:
  int forward(CanTransport& from, CanTransport& to);

  CanTransport& a_;
  CanTransport& b_;
  std::uint64_t forwarded_ = 0, failed_ = 0;
};

}  // namespace kicker
