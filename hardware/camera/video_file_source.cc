#include "kicker/hardware/camera/video_file_source.h"

#include <stdexcept>

namespace kicker {

VideoFileSource::VideoFileSource(const std::filesystem::path& file, double fps) {
  if (!std::filesystem::is_regular_file(file)) throw std::runtime_error(file.string() + ": no such video file");
  // FFmpeg, the back end that reads what VideoWriter and cameras' recorders
  // write; CAP_ANY would try GStreamer next on a file FFmpeg refuses, and
  // load its process-wide plugin registry for nothing
  if (!capture_.open(file.string(), cv::CAP_FFMPEG) || !capture_.isOpened())
    throw std::runtime_error(file.string() + ": OpenCV cannot open this video");
  fps_ = fps > 0 ? fps : capture_.get(cv::CAP_PROP_FPS);
  if (!(fps_ > 0)) fps_ = 50;  // a file that states no rate: the camera's 50 Hz
}

std::optional<Frame> VideoFileSource::next() {
  if (ended_) return std::nullopt;
  cv::Mat img;
  if (!capture_.read(img) || img.empty()) {
    ended_ = true;
    return std::nullopt;
  }
  // after a read, the position is the presentation time of that frame
  double pos_ms = capture_.get(cv::CAP_PROP_POS_MSEC);
  Frame f;
  f.image = to_bgr(img);
  f.index = index_;
  f.time = pos_ms > 0 || index_ == 0 ? pos_ms / 1000.0 : static_cast<double>(index_) / fps_;
  ++index_;
  return f;
}

}  // namespace kicker
