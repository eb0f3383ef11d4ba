// Fuzz target: CAN frames as they arrive over UDP (hardware/can/
// udp_framing.h), what a UdpTransport decodes from any datagram on its
// port. A datagram that decodes must hold a valid CanFrame (or bus state)
// and re-encode to the very same bytes: the framing accepts nothing it
// would not itself send.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <span>

#include "kicker/hardware/can/can_frame.h"
#include "kicker/hardware/can/udp_framing.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto m = kicker::decode_udp(std::span<const std::uint8_t>(data, size));
  if (!m) return 0;
  kicker::UdpDatagram again;
  if (m->type == kicker::UdpMessage::Type::Frame) {
    if (!m->frame.valid()) {
      std::fprintf(stderr, "decode_udp accepted an invalid frame: %s\n", kicker::to_string(m->frame).c_str());
      std::abort();
    }
    (void)kicker::frame_bits_worst_case(m->frame);
    again = kicker::encode_udp_frame(m->frame, m->sequence);
  } else {
    (void)kicker::bus_state_name(m->state);
    again = kicker::encode_udp_bus_state(m->state, m->sequence);
  }
  if (size != again.size() || std::memcmp(data, again.data(), size) != 0) {
    std::fprintf(stderr, "a decoded datagram does not re-encode to its bytes\n");
    std::abort();
  }
  return 0;
}
