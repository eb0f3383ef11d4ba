// CanTransport: one node's access to a CAN bus. Sending takes an absolute
// deadline on the transport's clock (the frame is queued or refused by then);
// receiving waits at most a timeout and yields a frame, a change of the bus
// state, or nothing. Implementations: SocketCanTransport (Linux), the
// in-process bus (InProcessBus::attach) and UdpTransport (another process).
#pragma once

#include "kicker/hardware/can/can_frame.h"
#include "kicker/hardware/can/clock.h"

namespace kicker {

enum class SendStatus {
  Sent = 0,     // queued for transmission (delivery is not confirmed)
  Timeout = 1,  // the transmit queue stayed full until the deadline
  BusOff = 2,   // the controller is bus-off: nothing can be sent
  Invalid = 3,  // the frame is malformed (CanFrame::valid() is false)
  Error = 4,    // the operating system refused it
};
const char* send_status_name(SendStatus s);

struct CanEvent {
  enum class Kind { None = 0, Frame = 1, BusState = 2 };
  Kind kind = Kind::None;
  CanFrame frame{};                 // Kind::Frame: the frame, timestamp set
  BusState state = BusState::Active;  // Kind::BusState: the new bus state
};

class CanTransport {
 public:
  virtual ~CanTransport() = default;
  // queues one frame; waits for transmit-queue space until `deadline`
  // (s, on clock()); a deadline in the past means "do not wait"
  virtual SendStatus send(const CanFrame& frame, double deadline) = 0;
  // the next received frame or bus-state change; waits up to `timeout`
  // seconds (only where time passes by itself: see Clock::real_time)
  virtual CanEvent receive(double timeout) = 0;
  // the controller's present error state
  virtual BusState bus_state() const = 0;
  // the clock that deadlines and timestamps refer to
  virtual const Clock& clock() const = 0;
};

}  // namespace kicker
