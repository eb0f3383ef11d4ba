// The framing of CAN traffic over UDP between Kicker processes (the drive
// master and a drive emulator). One datagram carries one message of exactly
// kUdpDatagramSize bytes; multi-byte fields are big-endian:
//
//   offset size  field
//   0      4     magic "KCAN" (0x4B 0x43 0x41 0x4E)
//   4      1     version, 1
//   5      1     type: 0 = CAN frame, 1 = bus state
//   6      1     frame: flags (bit 0 extended id, bit 1 remote frame);
//                bus state: 0 active, 1 warning, 2 passive, 3 bus-off
//   7      1     frame: data length 0..8; bus state: 0
//   8      4     frame: identifier (11 or 29 bits); bus state: 0
//   12     4     sequence number of the sender, +1 per datagram (loss shows as a gap)
//   16     8     frame: data bytes, zero beyond the length; bus state: zeros
//
// Anything else (wrong size, magic, version, type, a length above 8, an id
// too wide for its format, flags or padding bits set) is rejected.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>

#include "kicker/hardware/can/can_frame.h"

namespace kicker {

inline constexpr std::size_t kUdpDatagramSize = 24;
inline constexpr std::uint8_t kUdpFramingVersion = 1;
using UdpDatagram = std::array<std::uint8_t, kUdpDatagramSize>;

struct UdpMessage {
  enum class Type : std::uint8_t { Frame = 0, BusState = 1 };
  Type type = Type::Frame;
  std::uint32_t sequence = 0;
  CanFrame frame{};                   // Type::Frame (timestamp 0)
  BusState state = BusState::Active;  // Type::BusState
};

UdpDatagram encode_udp_frame(const CanFrame& frame, std::uint32_t sequence);
UdpDatagram encode_udp_bus_state(BusState state, std::uint32_t sequence);
std::optional<UdpMessage> decode_udp(std::span<const std::uint8_t> datagram);

}  // namespace kicker
