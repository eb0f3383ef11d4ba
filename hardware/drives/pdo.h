// The fixed PDO mapping between the master and every drive. All PDOs are
// synchronous (transmission type 1): RPDOs are applied and TPDOs sent at
// each SYNC, i.e. once per 20 ms control cycle.
//
//   RPDO1 200+n  controlword 0x6040 (u16), target position 0x607A (i32), max current 0x6073 (u16)
//   RPDO2 300+n  profile velocity 0x6081 (u32), profile acceleration 0x6083 (u32)   [profile position]
//   TPDO1 180+n  statusword 0x6041 (u16), position actual 0x6064 (i32), current actual 0x6078 (i16)
//   TPDO2 280+n  velocity actual 0x606C (i32), error code 0x603F (u16)
//
// Data are little-endian, packed in mapping order.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>

#include "kicker/hardware/can/can_frame.h"
#include "kicker/hardware/drives/objects.h"

namespace kicker::canopen {

struct Rpdo1 {
  std::uint16_t controlword = 0;
  std::int32_t target_position = 0;
  std::uint16_t max_current = 0;  // ‰ of rated current
};
struct Rpdo2 {
  std::uint32_t profile_velocity = 0;
  std::uint32_t profile_acceleration = 0;
};
struct Tpdo1 {
  std::uint16_t statusword = 0;
  std::int32_t position_actual = 0;
  std::int16_t current_actual = 0;  // ‰ of rated current
};
struct Tpdo2 {
  std::int32_t velocity_actual = 0;
  std::uint16_t error_code = 0;
};

CanFrame encode(std::uint8_t node, const Rpdo1& p);
CanFrame encode(std::uint8_t node, const Rpdo2& p);
CanFrame encode(std::uint8_t node, const Tpdo1& p);
CanFrame encode(std::uint8_t node, const Tpdo2& p);
// nullopt unless the frame has that PDO's COB-ID for `node` and its length
std::optional<Rpdo1> decode_rpdo1(const CanFrame& f, std::uint8_t node);
std::optional<Rpdo2> decode_rpdo2(const CanFrame& f, std::uint8_t node);
std::optional<Tpdo1> decode_tpdo1(const CanFrame& f, std::uint8_t node);
std::optional<Tpdo2> decode_tpdo2(const CanFrame& f, std::uint8_t node);

// one PDO of the fixed mapping: where it is configured and what it carries
struct PdoLayout {
  bool receive;                        // RPDO (master → drive)
  int number;                          // 1 or 2
  std::uint32_t cob_base;              // COB-ID = cob_base + node
  std::array<ObjectId, 3> objects;     // mapped objects in order
  int count;                           // how many of `objects` are used
  std::uint16_t communication_index() const;  // 0x1400/0x1800 + number − 1
  std::uint16_t mapping_index() const;        // 0x1600/0x1A00 + number − 1
};
std::span<const PdoLayout> pdo_layouts();  // RPDO1, RPDO2, TPDO1, TPDO2
// a mapping entry as written to 0x16xx/0x1Axx: index << 16 | sub << 8 | bits
inline std::uint32_t mapping_entry(const ObjectId& o) {
  return (std::uint32_t{o.index} << 16) | (std::uint32_t{o.subindex} << 8) | std::uint32_t(o.size * 8);
}
inline constexpr std::uint8_t kSynchronousEverySync = 1;  // transmission type

}  // namespace kicker::canopen
