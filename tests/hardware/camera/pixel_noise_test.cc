// add_pixel_noise: Gaussian grey-level noise of the requested σ, saturated,
// reproducible from the generator's seed, none at σ = 0.
#include "kicker/hardware/camera/pixel_noise.h"

#include <gtest/gtest.h>

namespace kicker {
namespace {

TEST(PixelNoise, SigmaZeroLeavesTheImageAlone) {
  cv::Mat img(40, 50, CV_8UC3, cv::Scalar(100, 120, 140));
  cv::Mat before = img.clone();
  cv::RNG rng(1);
  add_pixel_noise(img, 0.0, rng);
  EXPECT_EQ(cv::norm(img, before, cv::NORM_INF), 0.0);
}

TEST(PixelNoise, HasTheRequestedSigmaAndZeroMean) {
  cv::Mat img(200, 200, CV_8UC3, cv::Scalar(128, 128, 128));
  cv::RNG rng(7);
  add_pixel_noise(img, 3.0, rng);
  cv::Scalar mean, sd;
  cv::meanStdDev(img.reshape(1), mean, sd);
  EXPECT_NEAR(mean[0], 128.0, 0.1);
  EXPECT_NEAR(sd[0], 3.0, 0.1);  // rounding adds 1/12 to the variance
}

TEST(PixelNoise, SaturatesAtBlackAndWhite) {
  cv::Mat img(50, 50, CV_8UC3, cv::Scalar(0, 255, 0));
  cv::RNG rng(3);
  add_pixel_noise(img, 20.0, rng);
  std::vector<cv::Mat> ch;
  cv::split(img, ch);
  double lo, hi;
  cv::minMaxLoc(ch[0], &lo, &hi);
  EXPECT_EQ(lo, 0.0);
  EXPECT_GT(hi, 0.0);
  cv::minMaxLoc(ch[1], &lo, &hi);
  EXPECT_EQ(hi, 255.0);
}

TEST(PixelNoise, TheSameSeedGivesTheSameNoise) {
  cv::Mat a(30, 30, CV_8UC3, cv::Scalar(90, 90, 90)), b = a.clone(), c = a.clone();
  cv::RNG r1(5), r2(5), r3(6);
  add_pixel_noise(a, 2.0, r1);
  add_pixel_noise(b, 2.0, r2);
  add_pixel_noise(c, 2.0, r3);
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0);
  EXPECT_GT(cv::norm(a, c, cv::NORM_INF), 0.0);
}

}  // namespace
}  // namespace kicker
