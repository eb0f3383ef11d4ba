// BackgroundModel and the detector channels: the median ignores a frame
// that something crossed, the mean averages, a fixed background is ready at
// once, and the channels separate the cream ball from rods and figures.
#include "kicker/hardware/camera/background_model.h"

#include <gtest/gtest.h>

#include "camera_test_util.h"

namespace kicker {
namespace {

cv::Mat grey(int v) { return cv::Mat(20, 30, CV_8UC1, cv::Scalar(v)); }

std::uint8_t channel_of(cv::Vec3b bgr, DetectorChannel c) {
  cv::Mat px(1, 1, CV_8UC3, cv::Scalar(bgr[0], bgr[1], bgr[2]));
  return detector_channel(px, c).at<std::uint8_t>(0, 0);
}

TEST(BackgroundModel, MedianIgnoresAFrameThatSomethingCrossed) {
  BackgroundModel m(DetectorChannel::Gray, BackgroundMode::Median, 5);
  for (int v : {40, 42, 255, 41, 43}) {  // a hand passes in the third frame
    EXPECT_FALSE(m.ready());
    m.learn(grey(v));
  }
  ASSERT_TRUE(m.ready());
  EXPECT_EQ(m.image().at<std::uint8_t>(10, 10), 42);
  EXPECT_EQ(m.learned(), 5);
}

TEST(BackgroundModel, MeanAveragesItsFrames) {
  BackgroundModel m(DetectorChannel::Gray, BackgroundMode::Mean, 4);
  for (int v : {40, 50, 60, 70}) m.learn(grey(v));
  ASSERT_TRUE(m.ready());
  EXPECT_EQ(m.image().at<std::uint8_t>(3, 4), 55);
}

TEST(BackgroundModel, FixedIsReadyAtOnceAndRefusesLearning) {
  BackgroundModel m(DetectorChannel::Gray, BackgroundMode::Fixed, 0);
  EXPECT_FALSE(m.ready());
  EXPECT_THROW(m.learn(grey(1)), std::logic_error);
  m.set_fixed(grey(77));
  EXPECT_TRUE(m.ready());
  EXPECT_EQ(m.image().at<std::uint8_t>(0, 0), 77);
}

TEST(BackgroundModel, RejectsFramesOfAnotherSize) {
  BackgroundModel m(DetectorChannel::Gray, BackgroundMode::Median, 3);
  m.learn(grey(1));
  EXPECT_THROW(m.learn(cv::Mat(21, 30, CV_8UC1, cv::Scalar(1))), std::invalid_argument);
}

TEST(DetectorChannel, YellowIsHighForTheBallAndZeroForRodsFiguresAndField) {
  const auto y = DetectorChannel::Yellow;
  EXPECT_GE(channel_of({180, 221, 216}, y), 30);  // the cream ball (BGR)
  EXPECT_EQ(channel_of({181, 192, 181}, y), 0);   // a grey rod
  EXPECT_EQ(channel_of({54, 63, 192}, y), 0);     // a red figure
  EXPECT_EQ(channel_of({209, 106, 53}, y), 0);    // a blue figure
  EXPECT_EQ(channel_of({10, 20, 10}, y), 0);      // the dark field
}

TEST(DetectorChannel, MinRgbAndGray) {
  EXPECT_EQ(channel_of({10, 200, 90}, DetectorChannel::MinRgb), 10);
  EXPECT_EQ(channel_of({100, 100, 100}, DetectorChannel::Gray), 100);
  // a one-channel frame is used as it is
  EXPECT_EQ(detector_channel(grey(9), DetectorChannel::Yellow).at<std::uint8_t>(0, 0), 9);
}

}  // namespace
}  // namespace kicker
