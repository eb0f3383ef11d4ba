#include "kicker/agents/console/control_queue.h"

#include <chrono>

namespace kicker {

ControlQueue::ControlQueue(int capacity) : capacity_(static_cast<std::size_t>(capacity < 1 ? 1 : capacity)) {}

std::optional<std::uint64_t> ControlQueue::push(ConsoleRequest r) {
  std::lock_guard lock(mutex_);
  if (closed_ || pending_.size() >= capacity_) return std::nullopt;
  r.id = next_id_++;
  pending_.push_back(r);
  waiting_[r.id] = std::nullopt;
  return r.id;
}

std::optional<ConsoleAnswer> ControlQueue::wait(std::uint64_t id, double timeout) {
  std::unique_lock lock(mutex_);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout);
  auto it = waiting_.find(id);
  if (it == waiting_.end()) return std::nullopt;
  answered_.wait_until(lock, deadline, [&] { return it->second.has_value() || closed_; });
  std::optional<ConsoleAnswer> a = std::move(it->second);
  if (!a && closed_) a = ConsoleAnswer{503, R"({"error":"the run has ended"})"};
  waiting_.erase(it);
  if (!a) {
    // the client gives up: a request the loop has not taken is withdrawn
    for (auto p = pending_.begin(); p != pending_.end(); ++p)
      if (p->id == id) {
        pending_.erase(p);
        break;
      }
  }
  return a;
}

std::optional<ConsoleRequest> ControlQueue::try_pop() {
  std::unique_lock lock(mutex_, std::try_to_lock);
  if (!lock.owns_lock() || pending_.empty()) return std::nullopt;
  ConsoleRequest r = pending_.front();
  pending_.pop_front();
  return r;
}

void ControlQueue::answer(std::uint64_t id, ConsoleAnswer a) {
  {
    std::lock_guard lock(mutex_);
    auto it = waiting_.find(id);
    if (it == waiting_.end()) return;
    it->second = std::move(a);
  }
  answered_.notify_all();
}

void ControlQueue::close() {
  {
    std::lock_guard lock(mutex_);
    closed_ = true;
    pending_.clear();
  }
  answered_.notify_all();
}

}  // namespace kicker
