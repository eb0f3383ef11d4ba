// V4L2Source: this machine has no camera, so only the failure is tested: a
// device that does not exist is reported by name, promptly.
#include "kicker/hardware/camera/v4l2_source.h"

#include <gtest/gtest.h>

namespace kicker {
namespace {

TEST(V4L2Source, AMissingDeviceThrowsNamingIt) {
  FrameSourceConfig c;
  c.kind = SourceKind::Device;
  c.device = "/dev/video_kicker_absent";
  try {
    V4L2Source s(c);
    FAIL() << "opened a device that does not exist";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/dev/video_kicker_absent"), std::string::npos) << e.what();
  }
}

TEST(V4L2Source, AMissingDeviceIndexThrows) {
  FrameSourceConfig c;
  c.device = "57";
  EXPECT_THROW(V4L2Source s(c), std::runtime_error);
}

}  // namespace
}  // namespace kicker
