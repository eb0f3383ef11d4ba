// The hardware runner plays through the virtual table, in a
// short seeded run: it calibrates the camera from rendered frames, boots
// the eight drives over CAN, sees the ball, decides and kicks, with no hard
// safety stop. The goal-rate comparison with MdpEnv is the slow test
// runner_end_to_end_slow_test.cc.
#include <gtest/gtest.h>

#include "runner_game.h"

namespace kicker {
namespace {

TEST(RunnerOnVirtualTable, PlaysTwentySecondsFromFramesAndCanFramesOnly) {
  const test::RunnerGame g = test::play_runner_game(20.0, 5);
  EXPECT_LT(g.calibration_rms, 0.002);
  EXPECT_NEAR(g.runner.played_seconds, 20.0, 0.05);
  EXPECT_LT(g.runner.boot_cycles, 100);
  EXPECT_EQ(g.worst, SafetyCause::None);
  EXPECT_EQ(g.runner.player_errors, 0);
  EXPECT_GE(g.runner.decisions, 3);
  EXPECT_GE(g.runner.transitions, 3);
  EXPECT_GE(g.table.serves, 1);
  // the camera finds the ball in nearly every frame of play
  ASSERT_GT(g.cycles_in_play, 500);
  EXPECT_GT(static_cast<double>(g.cycles_ball_seen) / static_cast<double>(g.cycles_in_play), 0.9)
      << g.cycles_ball_seen << " of " << g.cycles_in_play;
}

}  // namespace
}  // namespace kicker
