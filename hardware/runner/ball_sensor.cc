#include "kicker/hardware/runner/ball_sensor.h"

namespace kicker {

namespace {

// one located frame into the reading
void record(BallReading& r, const std::optional<BallFix>& fix, double now) {
  r.ball = fix;
  r.last_frame = now;
  if (r.ball) r.last_ball = now;
  ++r.frames;
  r.new_frame = true;
}

}  // namespace

void PolledBallSensor::update() {
  reading_.new_frame = false;
  // every frame is located (the detector's background learns from each);
  // the newest one's result is kept
  while (std::optional<Frame> f = source_.next()) record(reading_, locator_.locate(*f), clock_.now());
}

CameraThread::CameraThread(FrameSource& source, BallLocator& locator, const Clock& clock)
    : source_(source), locator_(locator), clock_(clock), thread_([this] { loop(); }) {}

CameraThread::~CameraThread() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
}

void CameraThread::loop() {
  while (!stop_) {
    std::optional<Frame> f = source_.next();  // waits at most the source's read timeout
    if (!f) {
      if (source_.ended()) return;
      continue;
    }
    std::optional<BallFix> fix = locator_.locate(*f);  // outside the lock: the slow part
    const double now = clock_.now();
    std::lock_guard lock(mutex_);
    record(shared_, fix, now);
  }
}

void CameraThread::update() {
  std::lock_guard lock(mutex_);
  reading_ = shared_;
  shared_.new_frame = false;
}

}  // namespace kicker
