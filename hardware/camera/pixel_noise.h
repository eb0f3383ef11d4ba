// add_pixel_noise: Gaussian noise on a rendered BGR frame, σ grey levels per
// channel, drawn from `rng` (saturated to 0..255), so that simulated frames
// carry the sensor noise of a real camera.
#pragma once

#include <opencv2/core.hpp>

namespace kicker {

void add_pixel_noise(cv::Mat& image, double sigma, cv::RNG& rng);

}  // namespace kicker
