#include "kicker/hardware/camera/v4l2_source.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace kicker {

namespace {

bool is_index(const std::string& s) {
  return !s.empty() && s.find_first_not_of("0123456789") == std::string::npos;
}

}  // namespace

V4L2Source::V4L2Source(const FrameSourceConfig& config, CameraWatchdog::StallHandler on_stall)
    : config_(config), watchdog_(config.stall_timeout) {
  // OpenCV reads this once, on its first V4L2 wait: whole seconds, ≥ 1
  const int select_timeout = std::max(1, static_cast<int>(std::ceil(config.read_timeout)));
  ::setenv("OPENCV_VIDEOIO_V4L_SELECT_TIMEOUT", std::to_string(select_timeout).c_str(), 0);
  bool opened = is_index(config.device) ? capture_.open(std::stoi(config.device), cv::CAP_V4L2)
                                        : capture_.open(config.device, cv::CAP_V4L2);
  if (!opened || !capture_.isOpened())
    throw std::runtime_error("camera " + config.device + ": cannot open the V4L2 device");
  capture_.set(cv::CAP_PROP_BUFFERSIZE, 1);
  capture_.set(cv::CAP_PROP_FRAME_WIDTH, config.width);
  capture_.set(cv::CAP_PROP_FRAME_HEIGHT, config.height);
  capture_.set(cv::CAP_PROP_FPS, config.fps);
  watchdog_.start(std::move(on_stall));
}

V4L2Source::~V4L2Source() { watchdog_.stop(); }

int V4L2Source::width() const { return static_cast<int>(capture_.get(cv::CAP_PROP_FRAME_WIDTH)); }
int V4L2Source::height() const { return static_cast<int>(capture_.get(cv::CAP_PROP_FRAME_HEIGHT)); }
double V4L2Source::fps() const { return capture_.get(cv::CAP_PROP_FPS); }

std::optional<Frame> V4L2Source::next() {
  cv::Mat img;
  if (!capture_.read(img) || img.empty()) return std::nullopt;  // timed out (or a driver error)
  const double now = CameraWatchdog::now_seconds();
  watchdog_.feed(now);
  Frame f;
  f.image = to_bgr(img);
  f.index = index_++;
  // the driver's timestamp of the buffer, when it sets one
  double ms = driver_timestamps_ ? capture_.get(cv::CAP_PROP_POS_MSEC) : 0.0;
  if (ms > 0) {
    f.time = ms / 1000.0;
  } else {
    driver_timestamps_ = false;
    f.time = now;
  }
  return f;
}

}  // namespace kicker
