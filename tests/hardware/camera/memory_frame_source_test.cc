// MemoryFrameSource: frames come out in order, as BGR, with index / fps
// timestamps, and the source ends after the last.
#include "kicker/hardware/camera/memory_frame_source.h"

#include <gtest/gtest.h>

namespace kicker {
namespace {

TEST(MemoryFrameSource, DeliversItsFramesInOrderThenEnds) {
  std::vector<cv::Mat> frames{cv::Mat(4, 4, CV_8UC1, cv::Scalar(1)), cv::Mat(4, 4, CV_8UC3, cv::Scalar(2, 2, 2))};
  MemoryFrameSource s(frames, 25);
  auto a = s.next();
  ASSERT_TRUE(a);
  EXPECT_EQ(a->image.type(), CV_8UC3);
  EXPECT_EQ(a->image.at<cv::Vec3b>(0, 0), cv::Vec3b(1, 1, 1));
  EXPECT_DOUBLE_EQ(a->time, 0);
  auto b = s.next();
  ASSERT_TRUE(b);
  EXPECT_EQ(b->index, 1);
  EXPECT_DOUBLE_EQ(b->time, 0.04);
  EXPECT_TRUE(s.ended());
  EXPECT_FALSE(s.next());
}

}  // namespace
}  // namespace kicker
