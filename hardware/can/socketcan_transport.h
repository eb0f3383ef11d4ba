// SocketCanTransport: a Linux SocketCAN raw socket (PF_CAN, SOCK_RAW,
// CAN_RAW) on one interface ("can0"), with receive filters and the kernel's
// error frames mapped to BusState. Where the kernel has no CAN support
// (socket() fails with EAFNOSUPPORT) unavailable_reason() says so and the
// constructor throws CanUnavailable with that message.
#pragma once

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "kicker/hardware/can/can_transport.h"

namespace kicker {

class CanUnavailable : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// a frame passes when (frame id & mask) == (id & mask), as in struct can_filter
struct CanFilter {
  std::uint32_t id = 0;
  std::uint32_t mask = 0;  // 0: everything
  bool extended = false;   // match 29-bit ids (else 11-bit ones)
};

// the bus state after one kernel error frame (can_id with CAN_ERR_FLAG, the
// data bytes of linux/can/error.h); `current` when the frame says nothing
// about the controller state
BusState bus_state_after_error_frame(BusState current, std::uint32_t can_id, const std::uint8_t (&data)[8]);
// a data or remote frame as the kernel hands it over (struct can_frame's
// can_id with its EFF/RTR flags, len, data): always a valid CanFrame (the id
// masked to its format, the length clipped to 8, no data on a remote frame)
CanFrame frame_from_socketcan(std::uint32_t can_id, std::uint8_t len, const std::uint8_t (&data)[8]);

class SocketCanTransport final : public CanTransport {
 public:
  // nullopt when PF_CAN raw sockets can be opened on this machine, else why not
  static std::optional<std::string> unavailable_reason();

  // opens, applies filters (none: every frame), subscribes to error frames and
  // binds to `interface`; throws CanUnavailable (no CAN in the kernel, no such
  // interface) naming the interface and the cause
  SocketCanTransport(const std::string& interface, const std::vector<CanFilter>& filters, const Clock& clock);
  ~SocketCanTransport() override;
  SocketCanTransport(const SocketCanTransport&) = delete;
  SocketCanTransport& operator=(const SocketCanTransport&) = delete;

  SendStatus send(const CanFrame& frame, double deadline) override;
  CanEvent receive(double timeout) override;
  BusState bus_state() const override { return state_; }
  const Clock& clock() const override { return clock_; }

 private:
  const Clock& clock_;
  int fd_ = -1;
  BusState state_ = BusState::Active;
};

}  // namespace kicker
