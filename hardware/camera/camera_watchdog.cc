#include "kicker/hardware/camera/camera_watchdog.h"

#include <stdexcept>

namespace kicker {

CameraWatchdog::CameraWatchdog(double stall_timeout) : timeout_(stall_timeout), last_(0.0) {
  if (!(stall_timeout > 0)) throw std::invalid_argument("CameraWatchdog: stall timeout must be positive");
}

CameraWatchdog::~CameraWatchdog() { stop(); }

double CameraWatchdog::now_seconds() {
  return std::chrono::duration<double>(Clock::now().time_since_epoch()).count();
}

void CameraWatchdog::feed(double now) { last_.store(now); }

double CameraWatchdog::silence(double now) const { return now - last_.load(); }

bool CameraWatchdog::check(double now) const { return silence(now) > timeout_; }

void CameraWatchdog::start(StallHandler on_stall, double check_period) {
  if (thread_.joinable()) throw std::logic_error("CameraWatchdog: already started");
  if (!(check_period > 0)) throw std::invalid_argument("CameraWatchdog: check period must be positive");
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = false;
  }
  feed_now();  // the camera has until one timeout from now for its first frame
  stalled_ = false;
  thread_ = std::thread(&CameraWatchdog::run, this, std::move(on_stall), check_period);
}

void CameraWatchdog::stop() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void CameraWatchdog::run(StallHandler on_stall, double period) {
  std::unique_lock<std::mutex> lock(mutex_);
  const auto step = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(period));
  while (!stop_) {
    wake_.wait_for(lock, step, [this] { return stop_; });
    if (stop_) break;
    double now = now_seconds();
    bool is_stalled = check(now);
    // report each stall once, when it begins; a frame ends it
    if (is_stalled && !stalled_) {
      stalled_ = true;
      ++stalls_;
      if (on_stall) {
        lock.unlock();
        on_stall(silence(now));
        lock.lock();
      }
    } else if (!is_stalled) {
      stalled_ = false;
    }
  }
}

}  // namespace kicker
