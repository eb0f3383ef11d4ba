// Wire: an env's reports and a game's stats cross a process boundary as
// exact bytes — what is read back is what was written, field by field.
#include "kicker/agents/training/wire.h"

#include <gtest/gtest.h>

#include "../../world/world_test_util.h"
#include "kicker/env/mdp/selector.h"

namespace kicker {
namespace {

MdpEnvConfig env_config() {
  MdpEnvConfig c = MdpEnvConfig::load(test::config_path("mdp_env.json"));
  c.opponent = "blocked";
  c.episode_seconds = 20;
  return c;
}

void expect_same_info(const MdpInfo& a, const MdpInfo& b) {
  ASSERT_EQ(a.action_mask.size(), b.action_mask.size());
  ASSERT_EQ(a.action_mask.words().size(), b.action_mask.words().size());
  for (std::size_t i = 0; i < a.action_mask.words().size(); ++i)
    EXPECT_EQ(a.action_mask.words()[i], b.action_mask.words()[i]);
  ASSERT_EQ(a.transitions.size(), b.transitions.size());
  for (std::size_t i = 0; i < a.transitions.size(); ++i) {
    const Transition &x = a.transitions[i], &y = b.transitions[i];
    EXPECT_EQ(x.module, y.module);
    EXPECT_EQ(x.state, y.state);
    EXPECT_EQ(x.action, y.action);
    EXPECT_EQ(x.next, y.next);
    EXPECT_EQ(x.duration, y.duration);
    EXPECT_EQ(x.kicks, y.kicks);
    EXPECT_EQ(x.credited, y.credited);
  }
  EXPECT_EQ(a.module, b.module);
  EXPECT_EQ(a.sim_seconds, b.sim_seconds);
  EXPECT_EQ(a.kicks, b.kicks);
  EXPECT_EQ(a.goals_for, b.goals_for);
  EXPECT_EQ(a.goals_against, b.goals_against);
  EXPECT_EQ(a.goals_overruled, b.goals_overruled);
  EXPECT_EQ(a.dead_seconds, b.dead_seconds);
  EXPECT_EQ(a.possession_lost, b.possession_lost);
  EXPECT_EQ(a.possession_won, b.possession_won);
  EXPECT_EQ(a.longest_possession, b.longest_possession);
}

TEST(Wire, AnEnvsReportsReadBackAsWritten) {
  MdpEnvConfig env = env_config();
  RoundSpec spec{1, 60, 0};
  RoundEnv e(env, spec, 0);
  EnvReport r;
  e.begin(0, 7, r);
  RandomSelector random(3);
  int served = 0, steps = 0, transitions = 0;
  int state = r.state;
  ActionMask mask = r.info.action_mask;
  for (; steps < 400; ++steps) {
    e.step(random.choose(MdpState{state}, mask).id, r);
    WireWriter w;
    write_report(w, r);
    EnvReport back;
    WireReader in(w.bytes().data(), w.bytes().size());
    read_report(in, back);
    EXPECT_TRUE(in.at_end());
    ASSERT_EQ(back.over, r.over);
    if (r.over) break;
    EXPECT_EQ(back.served, r.served);
    EXPECT_EQ(back.step.observation, r.step.observation);
    EXPECT_EQ(back.step.reward, r.step.reward);
    EXPECT_EQ(back.step.terminated, r.step.terminated);
    EXPECT_EQ(back.step.truncated, r.step.truncated);
    expect_same_info(back.step.info, r.step.info);
    transitions += static_cast<int>(r.step.info.transitions.size());
    if (r.served) {
      ++served;
      EXPECT_EQ(back.state, r.state);
      expect_same_info(back.info, r.info);
    }
    state = r.served ? r.state : r.step.observation;
    mask = r.served ? r.info.action_mask : r.step.info.action_mask;
  }
  // the game went through episodes and transitions, and the round's time ended it
  EXPECT_GT(served, 0);
  EXPECT_GT(transitions, 0);
  EXPECT_TRUE(r.over);
}

TEST(Wire, AShortOrLongMessageIsAnError) {
  WireWriter w;
  w.put(std::int32_t{5});
  WireReader in(w.bytes().data(), w.bytes().size());
  EXPECT_THROW(in.get<double>(), std::runtime_error);
  WireReader partly(w.bytes().data(), w.bytes().size());
  partly.get<std::int16_t>();
  EXPECT_THROW(partly.finish(), std::runtime_error);
}

TEST(Wire, PlayStatsReadBackAsWritten) {
  PlayStats s;
  s.games = 3;
  s.goals_for = 2;
  s.sim_seconds = 123.456789012345;
  s.transitions[1] = 17;
  s.visits[42] = 9;
  s.longest_possession = 1.0 / 3.0;
  WireWriter w;
  write_stats(w, s);
  WireReader in(w.bytes().data(), w.bytes().size());
  const PlayStats back = read_stats(in);
  in.finish();
  EXPECT_EQ(back.to_json(), s.to_json());
  EXPECT_EQ(back.sim_seconds, s.sim_seconds);
  EXPECT_EQ(back.longest_possession, s.longest_possession);
}

}  // namespace
}  // namespace kicker
