// ObjectDictionary: a device's CANopen object dictionary for the drive
// emulator: typed entries (1, 2 or 4 bytes) with access rights, PDO
// mappability, value ranges and defaults, and the SDO server's checks
// (abort codes of CiA 301 table 22).
#pragma once

#include <cstdint>
#include <limits>
#include <map>
#include <optional>

#include "kicker/hardware/drives/objects.h"

namespace kicker::canopen {

class ObjectDictionary {
 public:
  struct Entry {
    std::uint32_t value = 0;      // raw bits, zero-extended
    std::uint32_t initial = 0;    // value after a reset
    std::uint8_t size = 4;        // bytes
    bool writable = false;        // by SDO and RPDO
    bool mappable = false;        // into a PDO
    bool is_signed = false;
    std::int64_t min = std::numeric_limits<std::int64_t>::min();
    std::int64_t max = std::numeric_limits<std::int64_t>::max();
  };

  // adds (or replaces) an entry holding `initial`
  void add(const ObjectId& id, std::uint32_t initial, bool writable, bool mappable = false, bool is_signed = false,
           std::int64_t min = std::numeric_limits<std::int64_t>::min(),
           std::int64_t max = std::numeric_limits<std::int64_t>::max());

  bool has(std::uint16_t index, std::uint8_t sub) const;
  bool has_index(std::uint16_t index) const;  // any sub-index
  const Entry* find(std::uint16_t index, std::uint8_t sub) const;
  // the value, sign-extended for signed entries (nullopt when absent)
  std::optional<std::int64_t> get(std::uint16_t index, std::uint8_t sub) const;
  std::uint32_t raw(const ObjectId& id) const;      // 0 when absent
  std::int64_t value(const ObjectId& id) const;     // sign-extended; 0 when absent
  // sets a value from the device side (no access check)
  void set(const ObjectId& id, std::uint32_t raw);

  // an SDO read: 0 and the value, or an abort code
  std::uint32_t read(std::uint16_t index, std::uint8_t sub, std::uint32_t& value, std::uint8_t& size) const;
  // an SDO or RPDO write of `size` bytes (0: not indicated): 0, or the abort
  // code (no object, no sub-index, read only, length, value range)
  std::uint32_t write(std::uint16_t index, std::uint8_t sub, std::uint32_t value, std::uint8_t size);

  // restores the initial values of indices in [first, last]
  void reset(std::uint16_t first, std::uint16_t last);

 private:
  static std::uint32_t key(std::uint16_t index, std::uint8_t sub) { return (std::uint32_t{index} << 8) | sub; }
  std::map<std::uint32_t, Entry> entries_;
};

}  // namespace kicker::canopen
