// V4L2Source: the real camera, a Video4Linux2 device read through OpenCV
// (cv::VideoCapture, CAP_V4L2) with low-latency settings: a driver buffer of
// one frame (CAP_PROP_BUFFERSIZE 1), the configured size and rate, and the
// driver's buffer timestamp (CAP_PROP_POS_MSEC, the kernel's monotonic
// clock) where it gives one, else the steady clock at the end of the read.
// OpenCV's V4L2 backend waits for a frame in whole seconds
// (OPENCV_VIDEOIO_V4L_SELECT_TIMEOUT, set to the read timeout rounded up
// unless the environment already sets it); the watchdog of our own reports
// a stalled camera after the stall timeout, from its own thread, even while
// a read is blocked in the driver.
#pragma once

#include <string>

#include <opencv2/videoio.hpp>

#include "kicker/hardware/camera/camera_config.h"
#include "kicker/hardware/camera/camera_watchdog.h"
#include "kicker/hardware/camera/frame_source.h"

namespace kicker {

class V4L2Source final : public FrameSource {
 public:
  // opens config.device ("/dev/video0" or an index "0"); throws
  // std::runtime_error naming the device when it cannot be opened.
  // on_stall (optional) is called from the watchdog thread once per stall.
  explicit V4L2Source(const FrameSourceConfig& config, CameraWatchdog::StallHandler on_stall = {});
  ~V4L2Source() override;

  std::optional<Frame> next() override;  // nullopt: no frame within the timeout
  bool ended() const override { return false; }

  bool stalled() const { return watchdog_.stalled(); }
  const CameraWatchdog& watchdog() const { return watchdog_; }
  // what the driver accepted
  int width() const;
  int height() const;
  double fps() const;

 private:
  FrameSourceConfig config_;
  cv::VideoCapture capture_;
  CameraWatchdog watchdog_;
  std::int64_t index_ = 0;
  bool driver_timestamps_ = true;
};

}  // namespace kicker
