#include "kicker/hardware/camera/ball_locator.h"

#include <stdexcept>
#include <string>
#include <utility>

namespace kicker {

BallLocator::BallLocator(const DetectorConfig& detector, Calibration calibration)
    : detector_(detector), calibration_(std::move(calibration)) {}

std::optional<BallFix> BallLocator::locate(const Frame& frame) {
  if (calibration_.width > 0 &&
      (frame.image.cols != calibration_.width || frame.image.rows != calibration_.height))
    throw std::invalid_argument("BallLocator: frame " + std::to_string(frame.image.cols) + "x" +
                                std::to_string(frame.image.rows) + " but the calibration is for " +
                                std::to_string(calibration_.width) + "x" + std::to_string(calibration_.height));
  if (!detector_.background().ready()) {
    detector_.background().learn(frame.image);
    return std::nullopt;
  }
  std::optional<BallDetection> d = detector_.detect(frame.image);
  if (!d) return std::nullopt;
  return BallFix{calibration_.to_table(d->pixel), d->pixel, d->confidence, frame.time};
}

}  // namespace kicker
