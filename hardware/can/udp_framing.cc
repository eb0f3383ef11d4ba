#include "kicker/hardware/can/udp_framing.h"

namespace kicker {

namespace {

constexpr std::uint8_t kMagic[4] = {'K', 'C', 'A', 'N'};

void put32(UdpDatagram& d, std::size_t at, std::uint32_t v) {
  d[at] = static_cast<std::uint8_t>(v >> 24);
  d[at + 1] = static_cast<std::uint8_t>(v >> 16);
  d[at + 2] = static_cast<std::uint8_t>(v >> 8);
  d[at + 3] = static_cast<std::uint8_t>(v);
}

std::uint32_t get32(std::span<const std::uint8_t> d, std::size_t at) {
  return (std::uint32_t{d[at]} << 24) | (std::uint32_t{d[at + 1]} << 16) | (std::uint32_t{d[at + 2]} << 8) |
         std::uint32_t{d[at + 3]};
}

UdpDatagram header(UdpMessage::Type type, std::uint32_t sequence) {
  UdpDatagram d{};
  for (std::size_t i = 0; i < 4; ++i) d[i] = kMagic[i];
  d[4] = kUdpFramingVersion;
  d[5] = static_cast<std::uint8_t>(type);
  put32(d, 12, sequence);
  return d;
}

}  // namespace

UdpDatagram encode_udp_frame(const CanFrame& frame, std::uint32_t sequence) {
  UdpDatagram d = header(UdpMessage::Type::Frame, sequence);
  d[6] = static_cast<std::uint8_t>((frame.extended ? 1 : 0) | (frame.rtr ? 2 : 0));
  d[7] = frame.length;
  put32(d, 8, frame.id);
  for (std::size_t i = 0; i < frame.length && i < 8; ++i) d[16 + i] = frame.data[i];
  return d;
}

UdpDatagram encode_udp_bus_state(BusState state, std::uint32_t sequence) {
  UdpDatagram d = header(UdpMessage::Type::BusState, sequence);
  d[6] = static_cast<std::uint8_t>(state);
  return d;
}

std::optional<UdpMessage> decode_udp(std::span<const std::uint8_t> d) {
  if (d.size() != kUdpDatagramSize) return std::nullopt;
  for (std::size_t i = 0; i < 4; ++i)
    if (d[i] != kMagic[i]) return std::nullopt;
  if (d[4] != kUdpFramingVersion) return std::nullopt;
  UdpMessage m;
  m.sequence = get32(d, 12);
  if (d[5] == 0) {
    m.type = UdpMessage::Type::Frame;
    if (d[6] & ~0x03u) return std::nullopt;
    m.frame.extended = (d[6] & 1) != 0;
    m.frame.rtr = (d[6] & 2) != 0;
    if (d[7] > 8) return std::nullopt;
    m.frame.length = d[7];
    m.frame.id = get32(d, 8);
    for (std::size_t i = 0; i < 8; ++i) {
      if (i < m.frame.length && !m.frame.rtr) {
        m.frame.data[i] = d[16 + i];
      } else if (d[16 + i] != 0) {
        return std::nullopt;
      }
    }
    if (!m.frame.valid()) return std::nullopt;
    return m;
  }
  if (d[5] == 1) {
    m.type = UdpMessage::Type::BusState;
    if (d[6] > 3 || d[7] != 0 || get32(d, 8) != 0) return std::nullopt;
    for (std::size_t i = 16; i < 24; ++i)
      if (d[i] != 0) return std::nullopt;
    m.state = static_cast<BusState>(d[6]);
    return m;
  }
  return std::nullopt;
}

}  // namespace kicker
