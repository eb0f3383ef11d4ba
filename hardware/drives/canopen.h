// CANopen CiA 301 communication objects used by the drive master: the
// predefined connection set (COB-IDs from function code + node id), NMT
// commands, heartbeat / boot-up, SYNC and EMCY, as byte-exact CAN frames.
#pragma once

#include <array>
#include <cstdint>
#include <optional>

#include "kicker/hardware/can/can_frame.h"

namespace kicker::canopen {

// predefined connection set (CiA 301 §7.3.5): COB-ID = function code + node id
inline constexpr std::uint32_t kNmtId = 0x000;
inline constexpr std::uint32_t kSyncId = 0x080;
inline constexpr std::uint32_t kEmcyBase = 0x080;
inline constexpr std::uint32_t kTpdo1Base = 0x180;  // drive → master
inline constexpr std::uint32_t kRpdo1Base = 0x200;  // master → drive
inline constexpr std::uint32_t kTpdo2Base = 0x280;
inline constexpr std::uint32_t kRpdo2Base = 0x300;
inline constexpr std::uint32_t kSdoTxBase = 0x580;  // server (drive) → client
inline constexpr std::uint32_t kSdoRxBase = 0x600;  // client → server (drive)
inline constexpr std::uint32_t kHeartbeatBase = 0x700;
inline constexpr std::uint8_t kMaxNodeId = 127;

inline std::uint32_t cob_id(std::uint32_t base, std::uint8_t node) { return base + node; }
inline std::uint8_t node_of(std::uint32_t cob) { return static_cast<std::uint8_t>(cob & 0x7F); }
inline std::uint32_t function_of(std::uint32_t cob) { return cob & 0x780; }

enum class NmtCommand : std::uint8_t {
  Start = 0x01,                // → Operational
  Stop = 0x02,                 // → Stopped
  EnterPreOperational = 0x80,  // → Pre-operational
  ResetNode = 0x81,            // application reset, then boot-up
  ResetCommunication = 0x82,   // communication objects reset, then boot-up
};
// the state a node reports in its heartbeat (boot-up = 0x00)
enum class NmtState : std::uint8_t { BootUp = 0x00, Stopped = 0x04, Operational = 0x05, PreOperational = 0x7F };
const char* nmt_state_name(NmtState s);

struct NmtMessage {
  NmtCommand command;
  std::uint8_t node;  // 0 = every node
};
CanFrame nmt_frame(NmtCommand command, std::uint8_t node);  // 000 [2] cs node
std::optional<NmtMessage> decode_nmt(const CanFrame& f);

// 700+node [1] state; the boot-up message is a heartbeat with state 0x00
CanFrame heartbeat_frame(std::uint8_t node, NmtState state);
struct Heartbeat {
  std::uint8_t node;
  NmtState state;
};
std::optional<Heartbeat> decode_heartbeat(const CanFrame& f);

CanFrame sync_frame();  // 080 [0]
bool is_sync(const CanFrame& f);

// emergency object (CiA 301 §7.2.7): error code, error register (0x1001),
// five manufacturer-specific bytes; code 0x0000 = error reset / no error
struct Emcy {
  std::uint16_t error_code = 0;
  std::uint8_t error_register = 0;
  std::array<std::uint8_t, 5> manufacturer{};
};
CanFrame emcy_frame(std::uint8_t node, const Emcy& e);  // 080+node [8] code(LE) reg m0..m4
// the sender and the EMCY of a frame on 081..0FF with 8 bytes
std::optional<std::pair<std::uint8_t, Emcy>> decode_emcy(const CanFrame& f);
// the error class of a code (CiA 301 table 21), e.g. "current", "voltage",
// "temperature", "communication"
const char* emcy_class_name(std::uint16_t error_code);
// error register bits (0x1001) that go with a code: bit 0 generic always, plus
// current (bit 1), voltage (2), temperature (3) or communication (4)
std::uint8_t error_register_for(std::uint16_t error_code);

// common error codes (CiA 301 / CiA 402)
inline constexpr std::uint16_t kEmcyNoError = 0x0000;
inline constexpr std::uint16_t kEmcyGeneric = 0x1000;
inline constexpr std::uint16_t kEmcyOverCurrent = 0x2310;    // continuous over-current
inline constexpr std::uint16_t kEmcyOverVoltage = 0x3210;    // DC link over-voltage
inline constexpr std::uint16_t kEmcyOverTemperature = 0x4210;
inline constexpr std::uint16_t kEmcyHeartbeat = 0x8130;      // life guard / heartbeat error
inline constexpr std::uint16_t kEmcyFollowingError = 0x8611;

}  // namespace kicker::canopen
