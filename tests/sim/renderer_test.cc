// Off-screen rendering through OSMesa: both cameras, and the ball is where
// the under-table camera should see it.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "kicker/env/sim/renderer.h"
#include "kicker/env/sim/sim_table.h"
#include "kicker/env/sim/video_writer.h"
#include "sim_fixture.h"

namespace kicker {
namespace {

long diff(const Image& a, const Image& b) {
  long d = 0;
  for (std::size_t i = 0; i < a.rgb.size(); ++i) d += std::abs(int(a.rgb[i]) - int(b.rgb[i]));
  return d;
}

TEST(Renderer, BelowCameraSeesTheWholeFieldAndTheBall) {
  SimTable sim(test::quiet_sim_config());
  const TableConfig& t = sim.table();
  Renderer r(sim.model(), t.cameras.below_width, t.cameras.below_height);
  sim.place_ball({0.0, 0.0, t.ball.radius});
  Image centre = r.render(sim.data(), "below");
  EXPECT_EQ(centre.width, 384);
  EXPECT_EQ(centre.height, 288);
  ASSERT_EQ(centre.rgb.size(), 384u * 288u * 3u);
  // the ball, moved to a corner of the field, changes the picture
  sim.place_ball({0.55, 0.3, t.ball.radius});
  Image corner = r.render(sim.data(), "below");
  EXPECT_GT(diff(centre, corner), 1000);
  // rendering is repeatable
  EXPECT_EQ(diff(corner, r.render(sim.data(), "below")), 0);
}

TEST(Renderer, WritesPngAndVideo) {
  SimTable sim(test::quiet_sim_config());
  Renderer r(sim.model(), 320, 180);
  auto dir = std::filesystem::temp_directory_path() / ("kicker_render_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  Image img = r.render(sim.data(), "top");
  write_png(img, dir / "t.png");
  EXPECT_GT(std::filesystem::file_size(dir / "t.png"), 1000u);
  for (const char* name : {"v.mp4", "v.avi"}) {
    VideoWriter v(dir / name, 25, 320, 180);
    for (int k = 0; k < 10; ++k) {
      sim.write(RodCommands{});
      v.write(r.render(sim.data(), "top"));
    }
    v.close();
    EXPECT_EQ(v.frames(), 10);
    EXPECT_GT(std::filesystem::file_size(dir / name), 1000u) << name;
  }
  std::filesystem::remove_all(dir);
}

TEST(Renderer, RejectsAnUnknownCameraAndAnOversizedImage) {
  SimTable sim(test::quiet_sim_config());
  Renderer r(sim.model(), 64, 64);
  EXPECT_THROW(r.render(sim.data(), "ceiling"), std::invalid_argument);
  EXPECT_THROW(Renderer(sim.model(), 100000, 10), std::invalid_argument);
}

}  // namespace
}  // namespace kicker
