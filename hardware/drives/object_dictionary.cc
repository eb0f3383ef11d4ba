#include "kicker/hardware/drives/object_dictionary.h"

#include "kicker/hardware/drives/sdo.h"

namespace kicker::canopen {

namespace {
std::int64_t extend(const ObjectDictionary::Entry& e, std::uint32_t raw) {
  if (!e.is_signed) return raw;
  const int bits = 8 * e.size;
  if (bits >= 32) return static_cast<std::int32_t>(raw);
  const std::uint32_t sign = 1u << (bits - 1);
  return static_cast<std::int64_t>(raw & (sign - 1)) - static_cast<std::int64_t>(raw & sign);
}
std::uint32_t mask(std::uint8_t size) { return size >= 4 ? 0xFFFFFFFFu : (1u << (8 * size)) - 1u; }
}  // namespace

void ObjectDictionary::add(const ObjectId& id, std::uint32_t initial, bool writable, bool mappable, bool is_signed,
                           std::int64_t min, std::int64_t max) {
  Entry e;
  e.size = id.size;
  e.value = e.initial = initial & mask(id.size);
  e.writable = writable;
  e.mappable = mappable;
  e.is_signed = is_signed;
  e.min = min;
  e.max = max;
  entries_[key(id.index, id.subindex)] = e;
}

bool ObjectDictionary::has(std::uint16_t index, std::uint8_t sub) const { return find(index, sub) != nullptr; }

bool ObjectDictionary::has_index(std::uint16_t index) const {
  auto it = entries_.lower_bound(key(index, 0));
  return it != entries_.end() && (it->first >> 8) == index;
}

const ObjectDictionary::Entry* ObjectDictionary::find(std::uint16_t index, std::uint8_t sub) const {
  auto it = entries_.find(key(index, sub));
  return it == entries_.end() ? nullptr : &it->second;
}

std::optional<std::int64_t> ObjectDictionary::get(std::uint16_t index, std::uint8_t sub) const {
  const Entry* e = find(index, sub);
  if (!e) return std::nullopt;
  return extend(*e, e->value);
}

std::uint32_t ObjectDictionary::raw(const ObjectId& id) const {
  const Entry* e = find(id.index, id.subindex);
  return e ? e->value : 0;
}

std::int64_t ObjectDictionary::value(const ObjectId& id) const { return get(id.index, id.subindex).value_or(0); }

void ObjectDictionary::set(const ObjectId& id, std::uint32_t raw) {
  auto it = entries_.find(key(id.index, id.subindex));
  if (it != entries_.end()) it->second.value = raw & mask(it->second.size);
}

std::uint32_t ObjectDictionary::read(std::uint16_t index, std::uint8_t sub, std::uint32_t& value,
                                     std::uint8_t& size) const {
  const Entry* e = find(index, sub);
  if (!e) return has_index(index) ? kSdoAbortNoSubindex : kSdoAbortNoObject;
  value = e->value;
  size = e->size;
  return 0;
}

std::uint32_t ObjectDictionary::write(std::uint16_t index, std::uint8_t sub, std::uint32_t value, std::uint8_t size) {
  auto it = entries_.find(key(index, sub));
  if (it == entries_.end()) return has_index(index) ? kSdoAbortNoSubindex : kSdoAbortNoObject;
  Entry& e = it->second;
  if (!e.writable) return kSdoAbortReadOnly;
  if (size != 0 && size != e.size) return kSdoAbortLength;
  const std::uint32_t raw = value & mask(e.size);
  const std::int64_t v = extend(e, raw);
  if (v < e.min || v > e.max) return kSdoAbortRange;
  e.value = raw;
  return 0;
}

void ObjectDictionary::reset(std::uint16_t first, std::uint16_t last) {
  for (auto& [k, e] : entries_) {
    const std::uint16_t index = static_cast<std::uint16_t>(k >> 8);
    if (index >= first && index <= last) e.value = e.initial;
  }
}

}  // namespace kicker::canopen
