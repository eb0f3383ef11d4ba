// CameraWatchdog: reports a stalled camera. The loop feeds it every frame it
// receives; when no frame came for longer than the stall timeout the camera
// is stalled (SPEC §9: stop on a lost camera). check() is the pure rule on
// a given clock; start() adds a thread of its own that checks at a fixed
// period and calls a handler once per stall, so that a read blocked inside
// the driver is still reported.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>

namespace kicker {

class CameraWatchdog {
 public:
  using Clock = std::chrono::steady_clock;
  // called from the watchdog's thread with the time since the last frame (s)
  using StallHandler = std::function<void(double silence)>;

  explicit CameraWatchdog(double stall_timeout);
  ~CameraWatchdog();  // stops the thread
  CameraWatchdog(const CameraWatchdog&) = delete;
  CameraWatchdog& operator=(const CameraWatchdog&) = delete;

  // a frame arrived at `now` (s, any monotonic clock shared with check)
  void feed(double now);
  // true when the last frame (or construction/start, before the first frame)
  // is older than the stall timeout at `now`
  bool check(double now) const;
  double silence(double now) const;  // s since the last frame
  double stall_timeout() const { return timeout_; }

  // the thread of its own, on the steady clock (feed_now() then feeds it)
  void start(StallHandler on_stall, double check_period = 0.01);
  void stop();
  void feed_now() { feed(now_seconds()); }
  bool stalled() const { return stalled_.load(); }  // as the thread saw it last
  int stalls() const { return stalls_.load(); }     // stalls reported so far
  static double now_seconds();

 private:
  void run(StallHandler on_stall, double period);

  double timeout_;
  std::atomic<double> last_;
  std::atomic<bool> stalled_{false};
  std::atomic<int> stalls_{0};
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stop_ = false;
  std::thread thread_;
};

}  // namespace kicker
