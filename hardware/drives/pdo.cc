#include "kicker/hardware/drives/pdo.h"

#include "kicker/hardware/drives/canopen.h"

namespace kicker::canopen {

namespace {

void put(CanFrame& f, std::size_t at, std::uint32_t v, std::size_t bytes) {
  for (std::size_t i = 0; i < bytes; ++i) f.data[at + i] = static_cast<std::uint8_t>(v >> (8 * i));
}
std::uint32_t get(const CanFrame& f, std::size_t at, std::size_t bytes) {
  std::uint32_t v = 0;
  for (std::size_t i = 0; i < bytes; ++i) v |= std::uint32_t{f.data[at + i]} << (8 * i);
  return v;
}
CanFrame frame(std::uint32_t id, std::uint8_t length) {
  CanFrame f;
  f.id = id;
  f.length = length;
  return f;
}
bool is(const CanFrame& f, std::uint32_t id, std::uint8_t length) {
  return f.id == id && !f.extended && !f.rtr && f.length == length;
}

constexpr PdoLayout kLayouts[] = {
    {true, 1, kRpdo1Base, {od::kControlword, od::kTargetPosition, od::kMaxCurrent}, 3},
    {true, 2, kRpdo2Base, {od::kProfileVelocity, od::kProfileAcceleration, od::kProfileAcceleration}, 2},
    {false, 1, kTpdo1Base, {od::kStatusword, od::kPositionActual, od::kCurrentActual}, 3},
    {false, 2, kTpdo2Base, {od::kVelocityActual, od::kErrorCode, od::kErrorCode}, 2},
};

}  // namespace

std::uint16_t PdoLayout::communication_index() const {
  return static_cast<std::uint16_t>((receive ? od::kRpdoCommunication : od::kTpdoCommunication) + number - 1);
}
std::uint16_t PdoLayout::mapping_index() const {
  return static_cast<std::uint16_t>((receive ? od::kRpdoMapping : od::kTpdoMapping) + number - 1);
}
std::span<const PdoLayout> pdo_layouts() { return kLayouts; }

CanFrame encode(std::uint8_t node, const Rpdo1& p) {
  CanFrame f = frame(cob_id(kRpdo1Base, node), 8);
  put(f, 0, p.controlword, 2);
  put(f, 2, static_cast<std::uint32_t>(p.target_position), 4);
  put(f, 6, p.max_current, 2);
  return f;
}
CanFrame encode(std::uint8_t node, const Rpdo2& p) {
  CanFrame f = frame(cob_id(kRpdo2Base, node), 8);
  put(f, 0, p.profile_velocity, 4);
  put(f, 4, p.profile_acceleration, 4);
  return f;
}
CanFrame encode(std::uint8_t node, const Tpdo1& p) {
  CanFrame f = frame(cob_id(kTpdo1Base, node), 8);
  put(f, 0, p.statusword, 2);
  put(f, 2, static_cast<std::uint32_t>(p.position_actual), 4);
  put(f, 6, static_cast<std::uint16_t>(p.current_actual), 2);
  return f;
}
CanFrame encode(std::uint8_t node, const Tpdo2& p) {
  CanFrame f = frame(cob_id(kTpdo2Base, node), 6);
  put(f, 0, static_cast<std::uint32_t>(p.velocity_actual), 4);
  put(f, 4, p.error_code, 2);
  return f;
}

std::optional<Rpdo1> decode_rpdo1(const CanFrame& f, std::uint8_t node) {
  if (!is(f, cob_id(kRpdo1Base, node), 8)) return std::nullopt;
  return Rpdo1{static_cast<std::uint16_t>(get(f, 0, 2)), static_cast<std::int32_t>(get(f, 2, 4)),
               static_cast<std::uint16_t>(get(f, 6, 2))};
}
std::optional<Rpdo2> decode_rpdo2(const CanFrame& f, std::uint8_t node) {
  if (!is(f, cob_id(kRpdo2Base, node), 8)) return std::nullopt;
  return Rpdo2{get(f, 0, 4), get(f, 4, 4)};
}
std::optional<Tpdo1> decode_tpdo1(const CanFrame& f, std::uint8_t node) {
  if (!is(f, cob_id(kTpdo1Base, node), 8)) return std::nullopt;
  return Tpdo1{static_cast<std::uint16_t>(get(f, 0, 2)), static_cast<std::int32_t>(get(f, 2, 4)),
               static_cast<std::int16_t>(static_cast<std::uint16_t>(get(f, 6, 2)))};
}
std::optional<Tpdo2> decode_tpdo2(const CanFrame& f, std::uint8_t node) {
  if (!is(f, cob_id(kTpdo2Base, node), 6)) return std::nullopt;
  return Tpdo2{static_cast<std::int32_t>(get(f, 0, 4)), static_cast<std::uint16_t>(get(f, 4, 2))};
}

}  // namespace kicker::canopen
