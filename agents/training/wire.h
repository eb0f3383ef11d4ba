// Wire: the bytes a round's envs and an evaluation's games travel in
// between processes (agents/training/mpi/): EnvReport and PlayStats written
// to a flat buffer and read back exactly (doubles as their bits), so that a
// table learned from reports that crossed a process boundary is the table
// learned from local ones, bit for bit. Reading past the end, or a buffer
// not read to its end, throws std::runtime_error.
#pragma once

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <type_traits>
#include <vector>

#include "kicker/agents/training/play_stats.h"
#include "kicker/agents/training/round_envs.h"

namespace kicker {

class WireWriter {
 public:
  template <class T>
  void put(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    const std::size_t at = bytes_.size();
    bytes_.resize(at + sizeof(T));
    std::memcpy(bytes_.data() + at, &v, sizeof(T));
  }
  std::vector<char>& bytes() { return bytes_; }
  void clear() { bytes_.clear(); }

 private:
  std::vector<char> bytes_;
};

class WireReader {
 public:
  WireReader(const char* data, std::size_t size) : data_(data), size_(size) {}
  template <class T>
  T get() {
    static_assert(std::is_trivially_copyable_v<T>);
    if (size_ - pos_ < sizeof(T)) throw std::runtime_error("wire: message ends too early");
    T v;
    std::memcpy(&v, data_ + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  bool at_end() const { return pos_ == size_; }
  void finish() const {
    if (!at_end()) throw std::runtime_error("wire: message longer than expected");
  }

 private:
  const char* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
};

void write_report(WireWriter& w, const EnvReport& r);
// the report's masks view its own storage
void read_report(WireReader& in, EnvReport& r);

// PlayStats holds numbers only: written as its bytes
static_assert(std::is_trivially_copyable_v<PlayStats>);
inline void write_stats(WireWriter& w, const PlayStats& s) { w.put(s); }
inline PlayStats read_stats(WireReader& in) { return in.get<PlayStats>(); }

}  // namespace kicker
