// Clock: where hardware code reads the time (s). The drive master, the drive
// emulator and the in-process bus take one, so tests run on a ManualClock and
// never sleep; the robot runs on SteadyClock (std::chrono::steady_clock).
#pragma once

#include <atomic>

namespace kicker {

class Clock {
 public:
  virtual ~Clock() = default;
  virtual double now() const = 0;  // s, monotonic
  // true when time passes by itself (waiting for a frame makes sense)
  virtual bool real_time() const = 0;
};

// time advances only when told to; for deterministic tests
class ManualClock final : public Clock {
 public:
  explicit ManualClock(double start = 0) : t_(start) {}
  double now() const override { return t_.load(); }
  bool real_time() const override { return false; }
  void set(double t) { t_.store(t); }
  void advance(double dt) { t_.store(t_.load() + dt); }

 private:
  std::atomic<double> t_;
};

// seconds since this clock was created, from std::chrono::steady_clock
class SteadyClock final : public Clock {
 public:
  SteadyClock();
  double now() const override;
  bool real_time() const override { return true; }

 private:
  long long origin_ns_;
};

}  // namespace kicker
