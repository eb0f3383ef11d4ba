// BallDetector: finds the ball in a frame of the camera under the table
// (SPEC §9). The ball is where the frame is brighter than the background
// model by more than a threshold; connected components of that mask (closed
// morphologically, so that an edge behind the ball does not cut it) are
// candidates, kept when their size and shape fit a ball (the area of the
// disc with the blob's contrast-weighted second moments, which does not grow
// with contrast as the thresholded area does; principal-axis aspect; fill of
// the moment ellipse); the position is the centroid weighted by the
// difference image (sub-pixel), and each candidate
// gets a confidence in [0, 1] = contrast × size × shape. The best candidate
// above min_confidence is the detection. No MuJoCo.
#pragma once

#include <optional>
#include <vector>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

#include "kicker/hardware/camera/background_model.h"
#include "kicker/hardware/camera/camera_config.h"

namespace kicker {

struct BallCandidate {
  cv::Point2d pixel;        // intensity-weighted centroid (px; pixel centres at integers)
  double area = 0;          // px² above the threshold
  double disc_area = 0;     // px²: 4π √det of the contrast-weighted second moments
  double aspect = 1;        // √(λmax/λmin) of the blob's second moments
  double fill = 1;          // area / (4π √(λmax λmin)): 1 for a disc
  double mean_contrast = 0; // mean difference to the background (grey levels)
  bool touches_border = false;
  bool accepted = false;    // passed the size, shape and border tests
  double confidence = 0;    // contrast × size × shape (0 when rejected)
};

struct BallDetection {
  cv::Point2d pixel;        // px
  double confidence = 0;    // [0, 1]
  double area = 0;          // px²: disc_area of the candidate
  int candidates = 0;       // accepted candidates in the frame (1 = unambiguous)
};

class BallDetector {
 public:
  explicit BallDetector(const DetectorConfig& config);

  // the background: learned from ball-free frames, or set fixed
  BackgroundModel& background() { return background_; }
  const BackgroundModel& background() const { return background_; }

  // the ball in this frame, or nullopt (no candidate above min_confidence);
  // throws std::logic_error while the background is not ready
  std::optional<BallDetection> detect(const cv::Mat& frame);
  // every component of the last detect(), accepted or not (for inspection)
  const std::vector<BallCandidate>& candidates() const { return candidates_; }
  const DetectorConfig& config() const { return config_; }

 private:
  DetectorConfig config_;
  BackgroundModel background_;
  cv::Mat diff_, mask_, labels_, stats_, centroids_;
  std::vector<BallCandidate> candidates_;
};

}  // namespace kicker
