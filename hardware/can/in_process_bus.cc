#include "kicker/hardware/can/in_process_bus.h"

#include <algorithm>
#include <chrono>

namespace kicker {

const char* fault_kind_name(FaultKind k) {
  switch (k) {
    case FaultKind::Drop: return "drop";
    case FaultKind::Delay: return "delay";
    case FaultKind::Duplicate: return "duplicate";
    case FaultKind::Reorder: return "reorder";
    case FaultKind::ForceState: return "force-state";
    case FaultKind::TxQueueFull: return "tx-queue-full";
  }
  return "?";
}

// one attached node: its receive queue and the last bus state it reported
class InProcessBus::Port final : public CanTransport {
 public:
  Port(InProcessBus& bus, std::string name) : bus_(bus), name_(std::move(name)) { rx_.reserve(kRxReserve); }
  static constexpr std::size_t kRxReserve = 1024;  // frames; more grow the queue
  ~Port() override { bus_.detach(this); }

  SendStatus send(const CanFrame& frame, double deadline) override {
    return bus_.send_from(*this, frame, deadline);
  }
  CanEvent receive(double timeout) override { return bus_.receive_at(*this, timeout); }
  BusState bus_state() const override {
    std::lock_guard lock(bus_.mutex_);
    return bus_.state_of(*this, bus_.clock_.now());
  }
  const Clock& clock() const override { return bus_.clock_; }

  InProcessBus& bus_;
  const std::string name_;
  // the receive queue, sorted by (deliver_at, seq): rx_[rx_head_ ..) in a
  // vector reserved at attach, so that sending and receiving allocate
  // nothing (the runner's cycle is allocation-free over this bus too)
  std::vector<Queued> rx_;
  std::size_t rx_head_ = 0;
  bool rx_empty() const { return rx_head_ == rx_.size(); }
  const Queued& rx_front() const { return rx_[rx_head_]; }
  void rx_pop() {
    if (++rx_head_ == rx_.size()) rx_clear();
  }
  void rx_clear() {
    rx_.clear();
    rx_head_ = 0;
  }
  void rx_insert(const Queued& q) {
    if (rx_.size() == rx_.capacity() && rx_head_ > 0) {  // room at the front: move down
      rx_.erase(rx_.begin(), rx_.begin() + static_cast<std::ptrdiff_t>(rx_head_));
      rx_head_ = 0;
    }
    auto pos = std::upper_bound(rx_.begin() + static_cast<std::ptrdiff_t>(rx_head_), rx_.end(), q,
                                [](const Queued& a, const Queued& b) {
                                  return a.deliver_at < b.deliver_at || (a.deliver_at == b.deliver_at && a.seq < b.seq);
                                });
    rx_.insert(pos, q);
  }
  BusState reported_ = BusState::Active;
};

namespace {
bool port_matches(const FaultRule& r, const std::string& name) { return r.port.empty() || r.port == name; }
bool id_matches(const FaultRule& r, const CanFrame& f) {
  return r.id == FaultRule::kAnyId || static_cast<std::uint32_t>(r.id) == f.id;
}
}  // namespace

InProcessBus::InProcessBus(const Clock& clock, FaultPlan plan, std::uint64_t seed)
    : clock_(clock), plan_(std::move(plan)), rng_(seed) {}

InProcessBus::~InProcessBus() = default;

std::unique_ptr<CanTransport> InProcessBus::attach(const std::string& name) {
  auto port = std::make_unique<Port>(*this, name);
  std::lock_guard lock(mutex_);
  ports_.push_back(port.get());
  return port;
}

void InProcessBus::detach(Port* port) {
  std::lock_guard lock(mutex_);
  ports_.erase(std::remove(ports_.begin(), ports_.end(), port), ports_.end());
  if (held_ && held_->from == port) held_.reset();
}

void InProcessBus::set_fault_plan(FaultPlan plan) {
  std::lock_guard lock(mutex_);
  plan_ = std::move(plan);
}

BusStats InProcessBus::stats() const {
  std::lock_guard lock(mutex_);
  return stats_;
}

BusState InProcessBus::state_of(const Port& port, double t) const {
  // the worst state any active ForceState rule imposes on this port
  BusState s = BusState::Active;
  for (const FaultRule& r : plan_.rules)
    if (r.kind == FaultKind::ForceState && r.active(t) && port_matches(r, port.name_) &&
        static_cast<int>(r.state) > static_cast<int>(s))
      s = r.state;
  return s;
}

bool InProcessBus::draw(FaultRule& rule) {
  if (rule.count == 0) return false;
  if (rule.probability < 1.0) {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    if (u(rng_) >= rule.probability) return false;
  }
  if (rule.count > 0) --rule.count;
  return true;
}

void InProcessBus::deliver(const Port& from, const CanFrame& frame, double at) {
  std::uint64_t seq = seq_++;
  for (Port* p : ports_) {
    if (p == &from) continue;
    if (state_of(*p, at) == BusState::BusOff) continue;  // a bus-off node hears nothing
    Queued q{frame, at, seq};
    q.frame.timestamp = at;
    p->rx_insert(q);
    ++stats_.delivered;
  }
}

SendStatus InProcessBus::send_from(Port& from, const CanFrame& frame, double deadline) {
  if (!frame.valid()) {
    std::lock_guard lock(mutex_);
    ++stats_.refused;
    return SendStatus::Invalid;
  }
  {
    std::lock_guard lock(mutex_);
    double now = clock_.now();
    if (state_of(from, now) == BusState::BusOff) {
      ++stats_.refused;
      return SendStatus::BusOff;
    }
    // a full transmit queue drains when its window ends: the frame goes out
    // then if the deadline allows, else the send times out
    double t_send = now;
    for (const FaultRule& r : plan_.rules)
      if (r.kind == FaultKind::TxQueueFull && r.active(now) && port_matches(r, from.name_) &&
          (r.id == FaultRule::kAnyId || id_matches(r, frame)))
        t_send = std::max(t_send, r.end);
    if (t_send > now && t_send > deadline) {
      ++stats_.refused;
      return SendStatus::Timeout;
    }
    ++stats_.sent;

    // frame faults, in plan order
    bool drop = false, duplicate = false, reorder = false;
    double delay = 0;
    for (FaultRule& r : plan_.rules) {
      if (!r.active(now) || !port_matches(r, from.name_) || !id_matches(r, frame)) continue;
      switch (r.kind) {
        case FaultKind::Drop:
          if (!drop && draw(r)) drop = true;
          break;
        case FaultKind::Delay:
          if (draw(r)) delay += r.delay, ++stats_.delayed;
          break;
        case FaultKind::Duplicate:
          if (!duplicate && draw(r)) duplicate = true;
          break;
        case FaultKind::Reorder:
          if (!reorder && !held_ && draw(r)) reorder = true;
          break;
        case FaultKind::ForceState:
        case FaultKind::TxQueueFull:
          break;
      }
    }
    if (drop) {
      ++stats_.dropped;
    } else if (reorder) {
      held_ = Held{&from, frame, delay};
      ++stats_.reordered;
    } else {
      deliver(from, frame, t_send + delay);
      if (duplicate) {
        deliver(from, frame, t_send + delay);
        ++stats_.duplicated;
      }
      // a frame held by Reorder goes out right after this one
      if (held_ && held_->from != nullptr) {
        Held h = *held_;
        held_.reset();
        deliver(*h.from, h.frame, t_send + std::max(delay, h.extra_delay));
      }
    }
  }
  arrived_.notify_all();
  return SendStatus::Sent;
}

CanEvent InProcessBus::receive_at(Port& port, double timeout) {
  std::unique_lock lock(mutex_);
  using steady = std::chrono::steady_clock;
  const steady::time_point wall_deadline =
      steady::now() + std::chrono::duration_cast<steady::duration>(std::chrono::duration<double>(std::max(0.0, timeout)));
  for (;;) {
    double now = clock_.now();
    // a change of the bus state is reported before any frame
    BusState s = state_of(port, now);
    if (s != port.reported_) {
      port.reported_ = s;
      CanEvent e;
      e.kind = CanEvent::Kind::BusState;
      e.state = s;
      return e;
    }
    if (s == BusState::BusOff) port.rx_clear();
    // (1 ns of slack: a clock advanced in float steps lands just short)
    if (!port.rx_empty() && port.rx_front().deliver_at <= now + 1e-9) {
      CanEvent e;
      e.kind = CanEvent::Kind::Frame;
      e.frame = port.rx_front().frame;
      port.rx_pop();
      return e;
    }
    if (!clock_.real_time() || timeout <= 0) return {};
    // sleep until a frame arrives, the next queued one is due, or the timeout
    auto wake = wall_deadline;
    if (!port.rx_empty())
      wake = std::min(wake, std::chrono::steady_clock::now() +
                                std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                    std::chrono::duration<double>(port.rx_front().deliver_at - now)));
    arrived_.wait_until(lock, wake);
    if (std::chrono::steady_clock::now() >= wall_deadline) timeout = 0;  // one last look
  }
}

}  // namespace kicker
