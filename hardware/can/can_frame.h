// CanFrame: one classic CAN 2.0 data or remote frame (at most 8 data bytes),
// as sent and received by every CanTransport. BusState: the controller's
// error state (ISO 11898-1 fault confinement).
#pragma once

#include <array>
#include <cstdint>
#include <string>

namespace kicker {

struct CanFrame {
  static constexpr std::uint32_t kMaxStandardId = 0x7FF;       // 11 bits
  static constexpr std::uint32_t kMaxExtendedId = 0x1FFFFFFF;  // 29 bits

  std::uint32_t id = 0;               // 11-bit (standard) or 29-bit (extended)
  bool extended = false;              // 29-bit identifier
  bool rtr = false;                   // remote transmission request (no data)
  std::uint8_t length = 0;            // data length code, 0..8
  std::array<std::uint8_t, 8> data{};  // data[length..7] are zero
  double timestamp = 0;               // s, on the receiver's clock (0 when sending)

  // a standard data frame with the given bytes (at most 8)
  static CanFrame make(std::uint32_t id, std::initializer_list<std::uint8_t> bytes);
  // id in range, length ≤ 8, no data on a remote frame
  bool valid() const;
};

// the bits the frame occupies on the wire at worst (with the most stuff
// bits and the 3-bit interframe space): 8n + 47 + ⌊(34 + 8n − 1)/4⌋ for a
// standard frame, 8n + 67 + ⌊(54 + 8n − 1)/4⌋ for an extended one
int frame_bits_worst_case(const CanFrame& f);

// equal id, flags, length and data; the timestamp is not compared
bool same_content(const CanFrame& a, const CanFrame& b);

// "601 [8] 2B 17 10 00 64 00 00 00" (candump style; extended ids in 8 digits,
// "R" for a remote frame)
std::string to_string(const CanFrame& f);

enum class BusState {
  Active = 0,   // error counters < 96: normal
  Warning = 1,  // a counter ≥ 96: still active, errors are accumulating
  Passive = 2,  // a counter ≥ 128: sends passive error flags only
  BusOff = 3,   // transmit counter > 255: the node is off the bus
};
const char* bus_state_name(BusState s);  // "active", "warning", "passive", "bus-off"

}  // namespace kicker
