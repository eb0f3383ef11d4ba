#include "kicker/hardware/drives/canopen.h"

namespace kicker::canopen {

const char* nmt_state_name(NmtState s) {
  switch (s) {
    case NmtState::BootUp: return "boot-up";
    case NmtState::Stopped: return "stopped";
    case NmtState::Operational: return "operational";
    case NmtState::PreOperational: return "pre-operational";
  }
  return "?";
}

CanFrame nmt_frame(NmtCommand command, std::uint8_t node) {
  return CanFrame::make(kNmtId, {static_cast<std::uint8_t>(command), node});
}

std::optional<NmtMessage> decode_nmt(const CanFrame& f) {
  if (f.id != kNmtId || f.extended || f.rtr || f.length != 2 || f.data[1] > kMaxNodeId) return std::nullopt;
  switch (f.data[0]) {
    case 0x01: case 0x02: case 0x80: case 0x81: case 0x82:
      return NmtMessage{static_cast<NmtCommand>(f.data[0]), f.data[1]};
    default:
      return std::nullopt;
  }
}

CanFrame heartbeat_frame(std::uint8_t node, NmtState state) {
  return CanFrame::make(cob_id(kHeartbeatBase, node), {static_cast<std::uint8_t>(state)});
}

std::optional<Heartbeat> decode_heartbeat(const CanFrame& f) {
  if (f.extended || f.rtr || function_of(f.id) != kHeartbeatBase || node_of(f.id) == 0 || f.length != 1)
    return std::nullopt;
  // bit 7 is the toggle bit of node guarding; heartbeats send it as 0
  switch (f.data[0] & 0x7F) {
    case 0x00: case 0x04: case 0x05: case 0x7F:
      return Heartbeat{node_of(f.id), static_cast<NmtState>(f.data[0] & 0x7F)};
    default:
      return std::nullopt;
  }
}

CanFrame sync_frame() { return CanFrame::make(kSyncId, {}); }
bool is_sync(const CanFrame& f) { return f.id == kSyncId && !f.extended && !f.rtr && f.length <= 1; }

CanFrame emcy_frame(std::uint8_t node, const Emcy& e) {
  return CanFrame::make(cob_id(kEmcyBase, node),
                        {static_cast<std::uint8_t>(e.error_code & 0xFF), static_cast<std::uint8_t>(e.error_code >> 8),
                         e.error_register, e.manufacturer[0], e.manufacturer[1], e.manufacturer[2],
                         e.manufacturer[3], e.manufacturer[4]});
}

std::optional<std::pair<std::uint8_t, Emcy>> decode_emcy(const CanFrame& f) {
  if (f.extended || f.rtr || function_of(f.id) != kEmcyBase || node_of(f.id) == 0 || f.length != 8)
    return std::nullopt;
  Emcy e;
  e.error_code = static_cast<std::uint16_t>(f.data[0] | (f.data[1] << 8));
  e.error_register = f.data[2];
  for (std::size_t i = 0; i < 5; ++i) e.manufacturer[i] = f.data[3 + i];
  return std::make_pair(node_of(f.id), e);
}

const char* emcy_class_name(std::uint16_t code) {
  if (code == 0) return "no error";
  switch (code >> 12) {
    case 0x1: return "generic";
    case 0x2: return "current";
    case 0x3: return "voltage";
    case 0x4: return "temperature";
    case 0x5: return "device hardware";
    case 0x6: return "device software";
    case 0x7: return "additional modules";
    case 0x8: return (code >> 8) == 0x86 ? "control" : "communication";  // 0x86xx: position control (CiA 402)
    case 0x9: return "external";
    case 0xF: return (code >> 8) == 0xFF ? "device specific" : "additional functions";
    default: return "unknown";
  }
}

std::uint8_t error_register_for(std::uint16_t code) {
  if (code == 0) return 0;
  std::uint8_t r = 0x01;
  switch (code >> 12) {
    case 0x2: r |= 0x02; break;
    case 0x3: r |= 0x04; break;
    case 0x4: r |= 0x08; break;
    case 0x8:
      if ((code >> 8) == 0x81 || (code >> 8) == 0x82) r |= 0x10;
      break;
    default: break;
  }
  return r;
}

}  // namespace kicker::canopen
