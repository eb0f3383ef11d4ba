// VideoFileSource: a short video written with OpenCV is read back frame by
// frame, with the file's timestamps, and ends.
#include "kicker/hardware/camera/video_file_source.h"

#include <gtest/gtest.h>

#include <fstream>

#include <opencv2/videoio.hpp>

#include "camera_test_util.h"

namespace kicker {
namespace {

cv::Mat frame_with_square(int k) {
  cv::Mat f = test::synthetic_table(160, 120);
  cv::rectangle(f, cv::Rect(10 + 20 * k, 40, 16, 16), cv::Scalar(255, 255, 255), cv::FILLED);
  return f;
}

TEST(VideoFileSource, ReadsBackTheFramesOfAWrittenVideo) {
  test::ScratchDir dir;
  const std::string file = (dir / "clip.avi").string();
  {
    cv::VideoWriter w(file, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 25, cv::Size(160, 120));
    ASSERT_TRUE(w.isOpened());
    for (int k = 0; k < 5; ++k) w.write(frame_with_square(k));
  }
  VideoFileSource s(file);
  EXPECT_DOUBLE_EQ(s.fps(), 25);
  int n = 0;
  while (auto f = s.next()) {
    EXPECT_EQ(f->index, n);
    EXPECT_NEAR(f->time, 0.04 * n, 1e-6);
    ASSERT_EQ(f->image.size(), cv::Size(160, 120));
    ASSERT_EQ(f->image.type(), CV_8UC3);
    // the square is where it was drawn (MJPG is lossy: compare loosely)
    cv::Scalar inside = cv::mean(f->image(cv::Rect(14 + 20 * n, 44, 8, 8)));
    EXPECT_GT(inside[0], 200) << "frame " << n;
    EXPECT_LT(cv::norm(f->image, frame_with_square(n), cv::NORM_L1) / (160.0 * 120 * 3), 4.0) << "frame " << n;
    ++n;
  }
  EXPECT_EQ(n, 5);
  EXPECT_TRUE(s.ended());
  EXPECT_FALSE(s.next());
}

TEST(VideoFileSource, RejectsAMissingOrUnreadableFile) {
  test::ScratchDir dir;
  EXPECT_THROW(VideoFileSource(dir / "absent.avi"), std::runtime_error);
  std::ofstream(dir / "junk.avi") << "not a video";
  EXPECT_THROW(VideoFileSource(dir / "junk.avi"), std::runtime_error);
}

}  // namespace
}  // namespace kicker
