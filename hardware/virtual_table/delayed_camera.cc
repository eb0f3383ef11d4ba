#include "kicker/hardware/virtual_table/delayed_camera.h"

#include <utility>

#include "kicker/hardware/camera/pixel_noise.h"

namespace kicker {

DelayedCamera::DelayedCamera(SimTable& sim, int width, int height, int latency, double pixel_noise, int samples)
    : source_(sim, "below", width, height, samples), latency_(latency), pixel_noise_(pixel_noise) {}

void DelayedCamera::reset(std::uint64_t seed) {
  held_.clear();
  ready_.reset();
  rng_ = cv::RNG(seed);
}

void DelayedCamera::capture() {
  Frame f = *source_.next();  // stamped with the sim time
  add_pixel_noise(f.image, pixel_noise_, rng_);
  ++rendered_;
  held_.push_back(std::move(f));
  while (static_cast<int>(held_.size()) > latency_) {
    ready_ = std::move(held_.front());  // a newer frame replaces one never taken
    held_.pop_front();
  }
}

void DelayedCamera::skip() {
  held_.clear();
  ready_.reset();
}

std::optional<Frame> DelayedCamera::next() {
  if (!ready_) return std::nullopt;
  Frame f = std::move(*ready_);
  ready_.reset();
  f.index = delivered_++;
  return f;
}

}  // namespace kicker
