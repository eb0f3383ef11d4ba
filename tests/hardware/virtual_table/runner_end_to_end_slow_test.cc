// End to end: the pretrained table plays ten simulated
// minutes through the virtual table — rendered frames in, CAN frames out,
// the hardware runner unchanged — against Blocked, and the same table plays
// 40 games in MdpEnv. The runner's rates must be those of MdpEnv within the
// stated tolerances (seeded; the goal tolerance is Poisson's):
//   true goals (for + against) per hour: the virtual table's referee's
//     count within 2.5 σ + 1 of MdpEnv's rate (MdpEnv confirms every goal
//     against the simulation) times its time;
//   decisions per minute and kicks per minute within 30 % and 40 %.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "runner_game.h"

namespace kicker {
namespace {

TEST(RunnerEndToEnd, PlaysAtMdpEnvsRatesThroughTheVirtualTable) {
  const double seconds = 600;
  const test::RunnerGame vt = test::play_runner_game(seconds, 2);
  const test::MdpGame mdp = test::play_mdp_games(40, 3);

  const double vt_min = vt.runner.played_seconds / 60, mdp_min = mdp.seconds / 60;
  const double mdp_goal_rate = (mdp.goals_for + mdp.goals_against) / mdp_min;  // per minute
  const double expected = mdp_goal_rate * vt_min;
  const long vt_goals = vt.table.goals_for + vt.table.goals_against;
  std::printf("[ e2e ] virtual table %.1f min: goals perceived %lld:%lld (referee, true: %d:%d), %lld decisions, %lld kicks, "
              "%d serves (%d stalled), ball seen in %.1f %% of cycles in play\n",
              vt_min, static_cast<long long>(vt.runner.goals_for), static_cast<long long>(vt.runner.goals_against),
              vt.table.goals_for, vt.table.goals_against, static_cast<long long>(vt.runner.decisions),
              static_cast<long long>(vt.runner.kicks), vt.table.serves, vt.table.stalls,
              100.0 * static_cast<double>(vt.cycles_ball_seen) / static_cast<double>(std::max(1L, vt.cycles_in_play)));
  std::printf("[ e2e ] MdpEnv %.1f min: goals %d:%d (%d more perceived, overruled), %ld decisions, %ld kicks\n",
              mdp_min, mdp.goals_for, mdp.goals_against, mdp.overruled, mdp.decisions, mdp.kicks);
  std::printf("[ e2e ] true goals per hour: virtual table %.1f, MdpEnv %.1f (expected %.1f in %.1f min)\n",
              60 * static_cast<double>(vt_goals) / vt_min, 60 * mdp_goal_rate, expected, vt_min);

  EXPECT_EQ(vt.worst, SafetyCause::None);
  EXPECT_EQ(vt.runner.player_errors, 0);
  EXPECT_LE(std::abs(static_cast<double>(vt_goals) - expected), 2.5 * std::sqrt(expected) + 1.0);
  const double decisions_ratio = (static_cast<double>(vt.runner.decisions) / vt_min) / (static_cast<double>(mdp.decisions) / mdp_min);
  const double kicks_ratio = (static_cast<double>(vt.runner.kicks) / vt_min) / (static_cast<double>(mdp.kicks) / mdp_min);
  std::printf("[ e2e ] per minute, virtual table / MdpEnv: decisions %.2f, kicks %.2f\n", decisions_ratio, kicks_ratio);
  EXPECT_NEAR(decisions_ratio, 1.0, 0.3);
  EXPECT_NEAR(kicks_ratio, 1.0, 0.4);
}

}  // namespace
}  // namespace kicker
