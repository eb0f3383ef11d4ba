#include "kicker/hardware/camera/background_model.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace kicker {

cv::Mat detector_channel(const cv::Mat& frame, DetectorChannel channel) {
  if (frame.depth() != CV_8U) throw std::invalid_argument("detector_channel: expected an 8-bit image");
  if (frame.channels() == 1) return frame;
  cv::Mat bgr = frame;
  if (frame.channels() == 4) cv::cvtColor(frame, bgr, cv::COLOR_BGRA2BGR);
  if (bgr.channels() != 3) throw std::invalid_argument("detector_channel: expected 1, 3 or 4 channels");
  cv::Mat out;
  if (channel == DetectorChannel::Gray) {
    cv::cvtColor(bgr, out, cv::COLOR_BGR2GRAY);
  } else {
    cv::Mat c[3];  // B, G, R
    cv::split(bgr, c);
    if (channel == DetectorChannel::MinRgb) {
      cv::min(c[1], c[2], out);
      cv::min(out, c[0], out);
    } else {
      // in 16 bits, then saturated to [0, 255]
      cv::Mat b, g, r, y;
      c[0].convertTo(b, CV_16S);
      c[1].convertTo(g, CV_16S);
      c[2].convertTo(r, CV_16S);
      cv::Mat rg_min = cv::min(r, g), rg_diff = cv::abs(r - g);
      y = rg_min - b - rg_diff / 2;
      y.convertTo(out, CV_8U);
    }
  }
  return out;
}

BackgroundModel::BackgroundModel(DetectorChannel channel, BackgroundMode mode, int frames)
    : channel_(channel), mode_(mode), frames_(frames) {
  if (mode != BackgroundMode::Fixed && frames < 1)
    throw std::invalid_argument("BackgroundModel: at least one learning frame is needed");
}

void BackgroundModel::set_fixed(const cv::Mat& frame) {
  background_ = detector_channel(frame, channel_).clone();
  learned_ = 1;
  stack_.clear();
  sum_.release();
}

void BackgroundModel::learn(const cv::Mat& frame) {
  if (ready()) return;
  if (mode_ == BackgroundMode::Fixed)
    throw std::logic_error("BackgroundModel: a fixed background is set, not learned");
  cv::Mat c = detector_channel(frame, channel_);
  if (learned_ > 0) {
    cv::Size size = mode_ == BackgroundMode::Median ? stack_.front().size() : sum_.size();
    if (c.size() != size)
      throw std::invalid_argument("BackgroundModel: frame size " + std::to_string(c.cols) + "x" +
                                  std::to_string(c.rows) + " differs from the first frame's");
  }
  ++learned_;
  if (mode_ == BackgroundMode::Mean) {
    if (sum_.empty()) sum_ = cv::Mat::zeros(c.size(), CV_32F);
    cv::accumulate(c, sum_);
    if (learned_ == frames_) sum_.convertTo(background_, CV_8U, 1.0 / frames_);
    return;
  }
  stack_.push_back(c.clone());
  if (learned_ < frames_) return;
  // per-pixel median of the stack
  background_.create(c.size(), CV_8U);
  std::vector<std::uint8_t> v(stack_.size());
  const std::size_t mid = v.size() / 2;
  for (int y = 0; y < c.rows; ++y) {
    std::uint8_t* out = background_.ptr<std::uint8_t>(y);
    for (int x = 0; x < c.cols; ++x) {
      for (std::size_t k = 0; k < stack_.size(); ++k) v[k] = stack_[k].ptr<std::uint8_t>(y)[x];
      std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(mid), v.end());
      out[x] = v[mid];
    }
  }
  stack_.clear();
}

}  // namespace kicker
