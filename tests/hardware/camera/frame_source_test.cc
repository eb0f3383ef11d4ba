// to_bgr: every frame source delivers 8-bit BGR whatever the camera gives.
#include "kicker/hardware/camera/frame_source.h"

#include <gtest/gtest.h>

namespace kicker {
namespace {

TEST(ToBgr, ConvertsGreyAndBgraAndKeepsBgr) {
  cv::Mat g(4, 5, CV_8UC1, cv::Scalar(90));
  cv::Mat a = to_bgr(g);
  ASSERT_EQ(a.type(), CV_8UC3);
  EXPECT_EQ(a.at<cv::Vec3b>(1, 1), cv::Vec3b(90, 90, 90));
  cv::Mat bgra(4, 5, CV_8UC4, cv::Scalar(1, 2, 3, 4));
  EXPECT_EQ(to_bgr(bgra).at<cv::Vec3b>(0, 0), cv::Vec3b(1, 2, 3));
  cv::Mat bgr(4, 5, CV_8UC3, cv::Scalar(7, 8, 9));
  EXPECT_EQ(to_bgr(bgr).data, bgr.data);  // no copy
  EXPECT_THROW(to_bgr(cv::Mat(4, 5, CV_16UC1)), std::invalid_argument);
  EXPECT_THROW(to_bgr(cv::Mat(4, 5, CV_8UC2)), std::invalid_argument);
}

}  // namespace
}  // namespace kicker
