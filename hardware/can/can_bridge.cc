#include "kicker/hardware/can/can_bridge.h"

#include "kicker/hardware/can/udp_transport.h"

namespace kicker {

int CanBridge::forward(CanTransport& from, CanTransport& to) {
  int n = 0;
  for (CanEvent e = from.receive(0); e.kind != CanEvent::Kind::None; e = from.receive(0)) {
    if (e.kind == CanEvent::Kind::BusState) {
      // only a UDP link can tell its peer about the bus
      if (auto* udp = dynamic_cast<UdpTransport*>(&to)) udp->send_bus_state(e.state, to.clock().now());
      continue;
    }
    CanFrame f = e.frame;
    f.timestamp = 0;
    if (to.send(f, to.clock().now()) == SendStatus::Sent) {
      ++forwarded_;
      ++n;
    } else {
      ++failed_;
    }
  }
  return n;
}

int CanBridge::pump() { return forward(a_, b_) + forward(b_, a_); }

}  // namespace kicker
