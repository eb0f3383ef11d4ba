#include "kicker/hardware/camera/pixel_noise.h"

namespace kicker {

void add_pixel_noise(cv::Mat& image, double sigma, cv::RNG& rng) {
  if (sigma <= 0) return;
  cv::Mat noise(image.size(), CV_16SC3);
  rng.fill(noise, cv::RNG::NORMAL, 0, sigma);
  cv::Mat out;
  image.convertTo(out, CV_16SC3);
  out += noise;
  out.convertTo(image, CV_8UC3);
}

}  // namespace kicker
