#include "kicker/hardware/runner/ball_sensor.h"

namespace kicker {

namespace {

// one frame into the reading
void take(BallReading& r, BallLocator& locator, const Frame& frame, double now) {
  r.ball = locator.locate(frame);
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
  while (std::optional<Frame> f = source_.next()) take(reading_, locator_, *f, clock_.now());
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
    std::optional<BallFix> fix = locator_.locate(*f);
    const double now = clock_.now();
    std::lock_guard lock(mutex_);
    shared_.ball = fix;
    shared_.last_frame = now;
    if (fix) shared_.last_ball = now;
    ++shared_.frames;
    shared_.new_frame = true;
  }
}

void CameraThread::update() {
  std::lock_guard lock(mutex_);
  reading_ = shared_;
  shared_.new_frame = false;
}

}  // namespace kicker
