#include "kicker/hardware/can/can_frame.h"

#include <cstdio>

namespace kicker {

CanFrame CanFrame::make(std::uint32_t id, std::initializer_list<std::uint8_t> bytes) {
  CanFrame f;
  f.id = id;
  std::size_t n = 0;
  for (std::uint8_t b : bytes) {
    if (n == f.data.size()) break;
    f.data[n++] = b;
  }
  f.length = static_cast<std::uint8_t>(n);
  return f;
}

bool CanFrame::valid() const {
  if (id > (extended ? kMaxExtendedId : kMaxStandardId)) return false;
  if (length > 8) return false;
  if (rtr) {
    for (std::uint8_t b : data)
      if (b != 0) return false;
  }
  return true;
}

int frame_bits_worst_case(const CanFrame& f) {
  const int data = f.rtr ? 0 : 8 * f.length;
  return f.extended ? data + 67 + (54 + data - 1) / 4 : data + 47 + (34 + data - 1) / 4;
}

bool same_content(const CanFrame& a, const CanFrame& b) {
  if (a.id != b.id || a.extended != b.extended || a.rtr != b.rtr || a.length != b.length) return false;
  for (std::size_t i = 0; i < a.length && i < a.data.size(); ++i)
    if (a.data[i] != b.data[i]) return false;
  return true;
}

std::string to_string(const CanFrame& f) {
  char buf[64];
  int n = f.extended ? std::snprintf(buf, sizeof buf, "%08X [%u]", f.id, unsigned{f.length})
                     : std::snprintf(buf, sizeof buf, "%03X [%u]", f.id, unsigned{f.length});
  std::string s(buf, static_cast<std::size_t>(n));
  if (f.rtr) return s + " R";
  for (std::size_t i = 0; i < f.length && i < f.data.size(); ++i) {
    std::snprintf(buf, sizeof buf, " %02X", unsigned{f.data[i]});
    s += buf;
  }
  return s;
}

const char* bus_state_name(BusState s) {
  switch (s) {
    case BusState::Active: return "active";
    case BusState::Warning: return "warning";
    case BusState::Passive: return "passive";
    case BusState::BusOff: return "bus-off";
  }
  return "?";
}

}  // namespace kicker
