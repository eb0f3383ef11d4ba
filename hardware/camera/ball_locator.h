// BallLocator: frame in, ball on the table out: the detector and the
// calibration together, what the hardware runner's camera reading is
// (Observation::ball in metres, SPEC §2). The detector's background must be
// learned (or set) before locate() finds anything.
#pragma once

#include <optional>

#include "kicker/env/world/geometry.h"
#include "kicker/hardware/camera/ball_detector.h"
#include "kicker/hardware/camera/calibration.h"
#include "kicker/hardware/camera/frame_source.h"

namespace kicker {

struct BallFix {
  Vec2 table;              // m, table frame
  cv::Point2d pixel;       // px, as detected
  double confidence = 0;   // [0, 1]
  double time = 0;         // s, the frame's timestamp
};

class BallLocator {
 public:
  // throws std::invalid_argument when the calibration was made for another
  // image size than the detector will see (checked on the first frame)
  BallLocator(const DetectorConfig& detector, Calibration calibration);

  BallDetector& detector() { return detector_; }
  const Calibration& calibration() const { return calibration_; }

  // learns the background from this frame until it is ready; then finds the
  // ball, or nullopt (none seen, or still learning)
  std::optional<BallFix> locate(const Frame& frame);

 private:
  BallDetector detector_;
  Calibration calibration_;
};

}  // namespace kicker
