// BackgroundModel: the empty table as the camera sees it, one 8-bit channel,
// so that the ball is what differs from it. Learned from frames without the
// ball: the per-pixel median of the first N frames (robust to a passing
// hand), or their running mean; or fixed, set from one image.
#pragma once

#include <vector>

#include <opencv2/core/mat.hpp>

#include "kicker/hardware/camera/camera_config.h"

namespace kicker {

// the detector's channel of a BGR (or 1-channel) 8-bit frame: grey; min_rgb,
// the per-pixel minimum of B, G, R (high for white, low for coloured
// objects); or yellow, min(R, G) − B − |R − G| / 2 saturated at 0 (high for
// a cream or yellow ball; 0 for grey rods, the dark field, red and blue
// figures)
cv::Mat detector_channel(const cv::Mat& frame, DetectorChannel channel);

class BackgroundModel {
 public:
  BackgroundModel(DetectorChannel channel, BackgroundMode mode, int frames);

  // one learning frame (ignored once ready); all frames must share a size
  void learn(const cv::Mat& frame);
  // the background is this image (any mode); ready at once
  void set_fixed(const cv::Mat& frame);
  bool ready() const { return !background_.empty(); }
  const cv::Mat& image() const { return background_; }  // CV_8UC1; empty until ready
  int learned() const { return learned_; }
  DetectorChannel channel() const { return channel_; }

 private:
  DetectorChannel channel_;
  BackgroundMode mode_;
  int frames_;
  int learned_ = 0;
  std::vector<cv::Mat> stack_;  // median: the learning frames
  cv::Mat sum_;                 // mean: CV_32F running sum
  cv::Mat background_;
};

}  // namespace kicker
