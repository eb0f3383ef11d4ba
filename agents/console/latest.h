// Latest<T>: the newest copy of a fixed-size value, handed from the control
// loop to the console's server threads. The loop's publish() never waits:
// if a reader holds the value at that moment the copy is skipped (the next
// cycle publishes again), so a slow or hostile client only slows itself.
// T is copied whole under the lock; it must not allocate (fixed arrays).
#pragma once

#include <cstdint>
#include <mutex>
#include <type_traits>

namespace kicker {

template <class T>
class Latest {
  static_assert(std::is_trivially_copyable_v<T>, "Latest<T> copies T without allocating");

 public:
  // the loop: true if published, false if skipped (a reader held it)
  bool publish(const T& value) {
    std::unique_lock lock(mutex_, std::try_to_lock);
    if (!lock.owns_lock()) {
      ++skipped_;
      return false;
    }
    value_ = value;
    ++version_;
    return true;
  }
  // a reader: the newest value and its version (0: nothing published yet)
  std::uint64_t read(T& out) const {
    std::lock_guard lock(mutex_);
    out = value_;
    return version_;
  }
  std::uint64_t version() const {
    std::lock_guard lock(mutex_);
    return version_;
  }
  // publishes the loop skipped (read by the loop's thread only)
  std::uint64_t skipped() const { return skipped_; }

 private:
  mutable std::mutex mutex_;
  T value_{};
  std::uint64_t version_ = 0;
  std::uint64_t skipped_ = 0;
};

}  // namespace kicker
