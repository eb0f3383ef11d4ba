#include "kicker/hardware/can/can_transport.h"

namespace kicker {

const char* send_status_name(SendStatus s) {
  switch (s) {
    case SendStatus::Sent: return "sent";
    case SendStatus::Timeout: return "timeout";
    case SendStatus::BusOff: return "bus-off";
    case SendStatus::Invalid: return "invalid frame";
    case SendStatus::Error: return "error";
  }
  return "?";
}

}  // namespace kicker
