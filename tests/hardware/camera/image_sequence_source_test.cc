// ImageSequenceSource: frames written to a temporary folder with OpenCV are
// read back in order, pixel for pixel, with index / fps timestamps, from a
// folder or a printf pattern.
#include "kicker/hardware/camera/image_sequence_source.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include <opencv2/imgcodecs.hpp>

#include "camera_test_util.h"

namespace kicker {
namespace {

cv::Mat numbered_frame(int k) {
  cv::Mat f = test::synthetic_table(64, 48);
  cv::rectangle(f, cv::Rect(k * 5, 10, 4, 4), cv::Scalar(255, 255, 255), cv::FILLED);
  return f;
}

bool same(const cv::Mat& a, const cv::Mat& b) { return a.size() == b.size() && cv::norm(a, b, cv::NORM_INF) == 0; }

TEST(ImageSequenceSource, ReadsAFolderOfPngsInNameOrder) {
  test::ScratchDir dir;
  for (int k : {2, 0, 1}) cv::imwrite((dir / ("f" + std::to_string(k) + ".png")).string(), numbered_frame(k));
  std::ofstream(dir / "notes.txt") << "not an image";
  ImageSequenceSource s(dir.path(), 50);
  ASSERT_EQ(s.files().size(), 3u);
  for (int k = 0; k < 3; ++k) {
    ASSERT_FALSE(s.ended());
    auto f = s.next();
    ASSERT_TRUE(f);
    EXPECT_EQ(f->index, k);
    EXPECT_DOUBLE_EQ(f->time, 0.02 * k);
    EXPECT_EQ(f->image.type(), CV_8UC3);
    EXPECT_TRUE(same(f->image, numbered_frame(k))) << "frame " << k;
  }
  EXPECT_TRUE(s.ended());
  EXPECT_FALSE(s.next());
}

TEST(ImageSequenceSource, ReadsAPrintfPatternFromOneUpToTheFirstGap) {
  test::ScratchDir dir;
  for (int k : {1, 2, 3, 5}) {
    char name[32];
    std::snprintf(name, sizeof name, "%04d.png", k);
    cv::imwrite((dir / name).string(), numbered_frame(k));
  }
  ImageSequenceSource s(dir / "%04d.png", 25);
  ASSERT_EQ(s.files().size(), 3u);  // 5 is after the gap
  s.next();
  auto f = s.next();
  ASSERT_TRUE(f);
  EXPECT_TRUE(same(f->image, numbered_frame(2)));
  EXPECT_DOUBLE_EQ(f->time, 0.04);
}

TEST(ImageSequenceSource, RejectsAnEmptyFolderAndABadPattern) {
  test::ScratchDir dir;
  EXPECT_THROW(ImageSequenceSource(dir.path(), 50), std::runtime_error);
  EXPECT_THROW(ImageSequenceSource(dir / "%04d.png", 50), std::runtime_error);
  EXPECT_THROW(ImageSequenceSource(dir / "%s.png", 50), std::runtime_error);
  EXPECT_THROW(ImageSequenceSource(dir / "one.png", 50), std::runtime_error);
}

TEST(ImageSequenceSource, ThrowsOnAFileThatIsNotAnImage) {
  test::ScratchDir dir;
  std::ofstream(dir / "0.png") << "garbage";
  ImageSequenceSource s(dir.path(), 50);
  EXPECT_THROW(s.next(), std::runtime_error);
}

}  // namespace
}  // namespace kicker
