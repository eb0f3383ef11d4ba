// BallSensor: the camera as the runner's loop reads it, without waiting:
// update() takes what the camera delivered since the last cycle, and the
// newest frame's ball fix and arrival time (on the runner's clock) are then
// read. Two ways to feed it:
//   PolledBallSensor  pulls frames from a source that never blocks (the
//                     virtual table's rendered frames, recorded frames);
//   CameraThread      a thread of its own reads a live camera (V4L2 next()
//                     waits up to the read timeout) and locates the ball,
//                     so that a slow or stalled camera never holds the loop.
#pragma once

#include <atomic>
#include <cstdint>
#include <mutex>
#include <optional>
#include <thread>

#include "kicker/hardware/camera/ball_locator.h"
#include "kicker/hardware/camera/frame_source.h"
#include "kicker/hardware/can/clock.h"

namespace kicker {

// the newest frame's result
struct BallReading {
  std::optional<BallFix> ball;        // nullopt: no ball in the newest frame
  std::optional<double> last_frame;   // s (runner clock), when the newest frame arrived
  std::optional<double> last_ball;    // s, when the newest frame showing the ball arrived
  std::int64_t frames = 0;            // frames taken since start
  bool new_frame = false;             // a frame arrived since the previous update()
};

class BallSensor {
 public:
  virtual ~BallSensor() = default;
  // takes what arrived since the previous call; never blocks for a frame
  virtual void update() = 0;
  virtual const BallReading& reading() const = 0;
};

class PolledBallSensor final : public BallSensor {
 public:
  PolledBallSensor(FrameSource& source, BallLocator& locator, const Clock& clock)
      : source_(source), locator_(locator), clock_(clock) {}
  void update() override;
  const BallReading& reading() const override { return reading_; }

 private:
  FrameSource& source_;
  BallLocator& locator_;
  const Clock& clock_;
  BallReading reading_;
};

class CameraThread final : public BallSensor {
 public:
  CameraThread(FrameSource& source, BallLocator& locator, const Clock& clock);
  ~CameraThread() override;  // stops the thread
  CameraThread(const CameraThread&) = delete;
  CameraThread& operator=(const CameraThread&) = delete;

  void update() override;
  const BallReading& reading() const override { return reading_; }

 private:
  void loop();

  FrameSource& source_;
  BallLocator& locator_;
  const Clock& clock_;
  std::mutex mutex_;
  BallReading shared_;   // written by the thread, under mutex_
  BallReading reading_;  // the loop's copy
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace kicker
