// Fuzz target: CAN frames as the kernel hands them to SocketCanTransport
// (struct can_frame: can_id with its EFF/RTR/ERR flags, len, data): a data
// or remote frame must become a valid CanFrame, an error frame a bus state.
// Input: can_id (4 bytes, little-endian as in memory), len, 3 padding
// bytes, 8 data bytes — the 16 bytes of struct can_frame.
#include <linux/can.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "kicker/hardware/can/socketcan_transport.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < sizeof(can_frame)) return 0;
  can_frame k;
  std::memcpy(&k, data, sizeof k);
  std::uint8_t d[8];
  std::memcpy(d, k.data, 8);
  if (k.can_id & CAN_ERR_FLAG) {
    for (int s = 0; s <= 3; ++s) {
      const kicker::BusState after = kicker::bus_state_after_error_frame(static_cast<kicker::BusState>(s), k.can_id, d);
      if (static_cast<int>(after) < 0 || static_cast<int>(after) > 3) std::abort();
      (void)kicker::bus_state_name(after);
    }
    return 0;
  }
  const kicker::CanFrame f = kicker::frame_from_socketcan(k.can_id, k.len, d);
  if (!f.valid()) {
    std::fprintf(stderr, "an invalid frame from the kernel's can_frame: %s\n", kicker::to_string(f).c_str());
    std::abort();
  }
  (void)kicker::frame_bits_worst_case(f);
  return 0;
}
