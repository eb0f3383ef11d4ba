// Dynamic (SPEC §7, thesis §5.2): "if KickFastForward is an optimal policy
// at the state MiddleAttacker, and StarKick repeats it for four times, the
// fifth time would be hardly to success". The robot repeats one angled shot
// from one place; Dynamic blocks it once it has seen it a few times, Blocked
// (no memory) never learns it; a new player has forgotten it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "opponent_test_util.h"

namespace kicker {
namespace {
using namespace test;

// from the robot attacker's left (y = +0.08) across to the far corner: the
// rods standing on the ball's line (Blocked's guard) miss it
const ShotSpec kAngled{0.08, {0.6, -0.06}, 3.5, 1.0, 1.5};

// blocked (true) / scored (false) for each of `repeats` shots in a row
std::vector<bool> repeat_shot(SimTable& sim, const ShotSpec& shot, int repeats, std::uint64_t seed) {
  std::vector<bool> blocked;
  for (int i = 0; i < repeats; ++i)
    blocked.push_back(robot_shot(sim, seed + static_cast<std::uint64_t>(i), shot) != GoalEvent::RobotScored);
  return blocked;
}

int count(const std::vector<bool>& v, std::size_t from, std::size_t to) {
  int n = 0;
  for (std::size_t i = from; i < to; ++i) n += v[i];
  return n;
}

TEST(DynamicOpponent, BlocksARepeatedShotAfterAFewRepeats) {
  SimTable sim(sim_config());
  std::shared_ptr<ScriptedOpponent> o = make_scripted_opponent("dynamic", config_dir(), 99);
  auto& d = dynamic_cast<DynamicOpponent&>(*o);
  sim.set_opponent(o);
  const int repeats = 10, window = 4;
  int first = 0, last = 0, trials = 0;
  // the nominal player and two strangers with drawn skills
  for (int player : {-1, 0, 1}) {
    o->set_player(player);
    const std::vector<bool> b = repeat_shot(sim, kAngled, repeats, 500 + 100 * static_cast<std::uint64_t>(player + 1));
    first += count(b, 0, window);
    last += count(b, repeats - window, repeats);
    trials += window;
    std::printf("dynamic player %d (delay %d cycles, error %.1f mm): blocked", player,
                o->skills().reaction_delay_cycles, 1e3 * o->skills().position_error);
    for (bool x : b) std::printf(" %d", x ? 1 : 0);
    std::printf("; %d shots seen, %d anticipated\n", d.shots_seen(), d.anticipations());
    EXPECT_GE(d.anticipations(), repeats - 2 * window);
  }
  const double rate_first = double(first) / trials, rate_last = double(last) / trials;
  std::printf("dynamic: block rate over the first %d repeats %.2f, over the last %d %.2f\n", window, rate_first,
              window, rate_last);
  EXPECT_GE(rate_last, rate_first + 0.5);
  EXPECT_GE(rate_last, 0.75);
}

TEST(DynamicOpponent, BlockedDoesNotLearnTheSameShot) {
  SimTable sim(sim_config());
  sim.set_opponent(std::shared_ptr<OpponentPolicy>(make_opponent("blocked", config_dir())));
  const std::vector<bool> b = repeat_shot(sim, kAngled, 10, 500);
  std::printf("blocked: blocked %d of the first 4, %d of the last 4\n", count(b, 0, 4), count(b, 6, 10));
  EXPECT_LE(count(b, 6, 10), count(b, 0, 4) + 1);
  EXPECT_LE(count(b, 6, 10), 2);
}

TEST(DynamicOpponent, AnticipatesOnlyFromTheStateItLearntAndForgetsWithANewPlayer) {
  SimTable sim(sim_config());
  std::shared_ptr<ScriptedOpponent> o = make_scripted_opponent("dynamic", config_dir(), 99);
  auto& d = dynamic_cast<DynamicOpponent&>(*o);
  sim.set_opponent(o);
  repeat_shot(sim, kAngled, 6, 700);
  const int state = ShotMemory::state(RodRole::Attacker, Region::Left0);  // the robot's view: y = +0.08
  const int learnt = d.anticipations();
  EXPECT_GE(learnt, 1);
  EXPECT_TRUE(d.memory().habit(state, o->profile().memory->repeats));
  // the mirror image: the robot's attacker at y = −0.08, another state
  const ShotSpec mirrored{-0.08, {0.6, 0.06}, 3.5, 1.0, 1.5};
  const GoalEvent g = robot_shot(sim, 800, mirrored);
  sim.reset(801);  // let the player see the end of it
  EXPECT_EQ(d.anticipations(), learnt);  // nothing anticipated from there
  EXPECT_EQ(g, GoalEvent::RobotScored);
  EXPECT_EQ(d.memory().count(ShotMemory::state(RodRole::Attacker, Region::Right0)), 1);
  // a new player knows nothing
  o->set_player(4);
  EXPECT_EQ(d.shots_seen(), 0);
  EXPECT_FALSE(d.memory().habit(state, o->profile().memory->repeats));
  EXPECT_EQ(robot_shot(sim, 900, kAngled), GoalEvent::RobotScored);
}

TEST(ShotMemory, AHabitIsTheSameDirectionRepeatedInARow) {
  ShotMemory m;
  const int s = ShotMemory::state(RodRole::Midfield, Region::Middle);
  for (int i = 0; i < 3; ++i) m.record(s, 0.3, 1);
  EXPECT_FALSE(m.habit(s, 4));
  m.record(s, 0.5, 1);
  ASSERT_TRUE(m.habit(s, 4));
  EXPECT_DOUBLE_EQ(*m.habit(s, 4), (0.3 * 3 + 0.5) / 4);
  m.record(s, 0.0, 0);  // the robot changed its mind
  EXPECT_FALSE(m.habit(s, 4));
  EXPECT_FALSE(m.habit(ShotMemory::state(RodRole::Midfield, Region::Left0), 1));
  m.clear();
  EXPECT_EQ(m.total(), 0);
}

}  // namespace
}  // namespace kicker
