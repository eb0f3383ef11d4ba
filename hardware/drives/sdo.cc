#include "kicker/hardware/drives/sdo.h"

#include "kicker/hardware/drives/canopen.h"

namespace kicker::canopen {

namespace {

CanFrame sdo(std::uint32_t id, std::uint8_t cs, std::uint16_t index, std::uint8_t sub, std::uint32_t value) {
  return CanFrame::make(id, {cs, static_cast<std::uint8_t>(index & 0xFF), static_cast<std::uint8_t>(index >> 8), sub,
                             static_cast<std::uint8_t>(value), static_cast<std::uint8_t>(value >> 8),
                             static_cast<std::uint8_t>(value >> 16), static_cast<std::uint8_t>(value >> 24)});
}

std::uint32_t masked(std::uint32_t value, std::uint8_t size) {
  return size >= 4 ? value : value & ((1u << (8 * size)) - 1u);
}

// expedited, size indicated: e = 1, s = 1, n = 4 − size unused bytes
std::uint8_t expedited(std::uint8_t scs_or_ccs, std::uint8_t size) {
  return static_cast<std::uint8_t>((scs_or_ccs << 5) | ((4 - size) << 2) | 0x03);
}

std::optional<SdoMessage> decode(const CanFrame& f, bool request) {
  if (f.extended || f.rtr || f.length != 8) return std::nullopt;
  SdoMessage m;
  m.index = static_cast<std::uint16_t>(f.data[1] | (f.data[2] << 8));
  m.subindex = f.data[3];
  const std::uint32_t data = std::uint32_t{f.data[4]} | (std::uint32_t{f.data[5]} << 8) |
                             (std::uint32_t{f.data[6]} << 16) | (std::uint32_t{f.data[7]} << 24);
  const std::uint8_t cs = f.data[0] >> 5;
  const bool e = f.data[0] & 0x02, s = f.data[0] & 0x01;
  const std::uint8_t n = (f.data[0] >> 2) & 0x03;
  if (cs == 4) {
    m.kind = SdoKind::Abort;
    m.abort_code = data;
    return m;
  }
  if (request) {
    if (cs == 1 && e) {
      m.kind = SdoKind::DownloadRequest;
      m.size = s ? static_cast<std::uint8_t>(4 - n) : 0;
      m.value = masked(data, s ? m.size : 4);
    } else if (cs == 2) {
      m.kind = SdoKind::UploadRequest;
    } else {
      m.kind = SdoKind::Unsupported;
    }
  } else {
    if (cs == 3) {
      m.kind = SdoKind::DownloadResponse;
    } else if (cs == 2 && e) {
      m.kind = SdoKind::UploadResponse;
      m.size = s ? static_cast<std::uint8_t>(4 - n) : 0;
      m.value = masked(data, s ? m.size : 4);
    } else {
      m.kind = SdoKind::Unsupported;
    }
  }
  return m;
}

}  // namespace

const char* sdo_abort_text(std::uint32_t code) {
  switch (code) {
    case kSdoAbortTimeout: return "SDO protocol timed out";
    case kSdoAbortCommand: return "command specifier not valid or unknown";
    case kSdoAbortWriteOnly: return "attempt to read a write only object";
    case kSdoAbortReadOnly: return "attempt to write a read only object";
    case kSdoAbortNoObject: return "object does not exist in the object dictionary";
    case kSdoAbortNotMappable: return "object cannot be mapped to the PDO";
    case kSdoAbortLength: return "data type does not match, length of service parameter does not match";
    case kSdoAbortNoSubindex: return "sub-index does not exist";
    case kSdoAbortRange: return "value range of parameter exceeded";
    case kSdoAbortGeneral: return "general error";
    case kSdoAbortState: return "data cannot be transferred because of the present device state";
    default: return "unknown abort code";
  }
}

CanFrame sdo_download_request(std::uint8_t node, std::uint16_t index, std::uint8_t sub, std::uint32_t value,
                              std::uint8_t size) {
  if (size < 1 || size > 4) size = 4;
  return sdo(cob_id(kSdoRxBase, node), expedited(1, size), index, sub, masked(value, size));
}

CanFrame sdo_download_response(std::uint8_t node, std::uint16_t index, std::uint8_t sub) {
  return sdo(cob_id(kSdoTxBase, node), 0x60, index, sub, 0);
}

CanFrame sdo_upload_request(std::uint8_t node, std::uint16_t index, std::uint8_t sub) {
  return sdo(cob_id(kSdoRxBase, node), 0x40, index, sub, 0);
}

CanFrame sdo_upload_response(std::uint8_t node, std::uint16_t index, std::uint8_t sub, std::uint32_t value,
                             std::uint8_t size) {
  if (size < 1 || size > 4) size = 4;
  return sdo(cob_id(kSdoTxBase, node), expedited(2, size), index, sub, masked(value, size));
}

CanFrame sdo_abort(std::uint8_t node, std::uint16_t index, std::uint8_t sub, std::uint32_t code, bool from_server) {
  return sdo(cob_id(from_server ? kSdoTxBase : kSdoRxBase, node), 0x80, index, sub, code);
}

std::optional<SdoMessage> decode_sdo_request(const CanFrame& f, std::uint8_t node) {
  if (f.id != cob_id(kSdoRxBase, node)) return std::nullopt;
  return decode(f, true);
}

std::optional<SdoMessage> decode_sdo_response(const CanFrame& f, std::uint8_t node) {
  if (f.id != cob_id(kSdoTxBase, node)) return std::nullopt;
  return decode(f, false);
}

}  // namespace kicker::canopen
