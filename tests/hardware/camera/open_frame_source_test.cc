// open_frame_source: the source camera.json names; the simulator's frames
// are not this library's.
#include "kicker/hardware/camera/open_frame_source.h"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include "camera_test_util.h"

namespace kicker {
namespace {

TEST(OpenFrameSource, OpensTheKindTheConfigNames) {
  test::ScratchDir dir;
  cv::imwrite((dir / "0.png").string(), test::synthetic_table(32, 24));
  FrameSourceConfig c;
  c.kind = SourceKind::Images;
  c.path = dir.path();
  c.fps = 10;
  auto s = open_frame_source(c);
  auto f = s->next();
  ASSERT_TRUE(f);
  EXPECT_EQ(f->image.cols, 32);
  EXPECT_TRUE(s->ended());

  c.kind = SourceKind::Video;
  c.path = dir / "absent.mp4";
  EXPECT_THROW(open_frame_source(c), std::runtime_error);
  c.kind = SourceKind::Sim;
  EXPECT_THROW(open_frame_source(c), std::invalid_argument);
}

}  // namespace
}  // namespace kicker
