// Expedited SDO transfers (CiA 301 §7.2.4): reading and writing one object
// dictionary entry of at most 4 bytes in a single request/response pair.
// Requests go client → server on 600+node, responses server → client on
// 580+node; the index is little-endian, then the subindex, then the data.
#pragma once

#include <cstdint>
#include <optional>

#include "kicker/hardware/can/can_frame.h"

namespace kicker::canopen {

enum class SdoKind {
  DownloadRequest,   // client writes (ccs 1, expedited)
  DownloadResponse,  // server confirms a write (scs 3)
  UploadRequest,     // client reads (ccs 2)
  UploadResponse,    // server answers a read (scs 2, expedited)
  Abort,             // either side (cs 4)
  Unsupported,       // segmented or block transfer: answered with an abort
};

struct SdoMessage {
  SdoKind kind = SdoKind::Unsupported;
  std::uint16_t index = 0;
  std::uint8_t subindex = 0;
  std::uint32_t value = 0;      // data, little-endian, zero-extended
  std::uint8_t size = 0;        // data bytes 1..4 (0: not indicated)
  std::uint32_t abort_code = 0;
};

// abort codes (CiA 301 table 22)
inline constexpr std::uint32_t kSdoAbortTimeout = 0x05040000;
inline constexpr std::uint32_t kSdoAbortCommand = 0x05040001;
inline constexpr std::uint32_t kSdoAbortWriteOnly = 0x06010001;
inline constexpr std::uint32_t kSdoAbortReadOnly = 0x06010002;
inline constexpr std::uint32_t kSdoAbortNoObject = 0x06020000;
inline constexpr std::uint32_t kSdoAbortNotMappable = 0x06040041;
inline constexpr std::uint32_t kSdoAbortLength = 0x06070010;
inline constexpr std::uint32_t kSdoAbortNoSubindex = 0x06090011;
inline constexpr std::uint32_t kSdoAbortRange = 0x06090030;
inline constexpr std::uint32_t kSdoAbortGeneral = 0x08000000;
inline constexpr std::uint32_t kSdoAbortState = 0x08000022;
const char* sdo_abort_text(std::uint32_t code);

// size 1, 2 or 4 (3 is legal too); e.g. write 0x1017:00 = 100 (u16) to node 1:
// 601 [8] 2B 17 10 00 64 00 00 00
CanFrame sdo_download_request(std::uint8_t node, std::uint16_t index, std::uint8_t sub, std::uint32_t value,
                              std::uint8_t size);
CanFrame sdo_download_response(std::uint8_t node, std::uint16_t index, std::uint8_t sub);  // 580+n 60 ...
CanFrame sdo_upload_request(std::uint8_t node, std::uint16_t index, std::uint8_t sub);     // 600+n 40 ...
CanFrame sdo_upload_response(std::uint8_t node, std::uint16_t index, std::uint8_t sub, std::uint32_t value,
                             std::uint8_t size);                                           // 580+n 4F/4B/47/43
// an abort from the server (580+n) or, with from_server false, the client (600+n)
CanFrame sdo_abort(std::uint8_t node, std::uint16_t index, std::uint8_t sub, std::uint32_t code, bool from_server);

// a frame on 600+node (what a server receives) or 580+node (what a client
// receives); nullopt when the frame is no SDO of that direction
std::optional<SdoMessage> decode_sdo_request(const CanFrame& f, std::uint8_t node);
std::optional<SdoMessage> decode_sdo_response(const CanFrame& f, std::uint8_t node);

}  // namespace kicker::canopen
