// JsonOnce<T>: the JSON of the newest value in a Latest<T>, made once per
// published version however many clients ask for it. The first server
// thread to ask after a publish serializes; the others share its text. The
// control loop never touches it (it only publishes into the Latest).
#pragma once

#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <utility>

#include "kicker/agents/console/latest.h"

namespace kicker {

template <class T>
class JsonOnce {
 public:
  struct Text {
    std::shared_ptr<const std::string> json;  // null: nothing published yet
    std::uint64_t version = 0;
  };

  // `make(const T&) -> std::string` is called only for a version not yet serialized
  template <class Make>
  Text get(const Latest<T>& latest, Make&& make) {
    std::lock_guard lock(mutex_);
    const std::uint64_t v = latest.version();
    if (v == 0) return {};
    if (v != text_.version || !text_.json) {
      if (!value_) value_ = std::make_unique<T>();
      const std::uint64_t got = latest.read(*value_);
      text_ = {std::make_shared<const std::string>(make(*value_)), got};
      ++made_;
    }
    return text_;
  }
  // serializations made (tests: once per version)
  std::uint64_t made() const {
    std::lock_guard lock(mutex_);
    return made_;
  }

 private:
  mutable std::mutex mutex_;
  std::unique_ptr<T> value_;  // the copy read, kept (T may be large)
  Text text_;
  std::uint64_t made_ = 0;
};

}  // namespace kicker
