// Trainer: the table depends on the seed and the number of envs only —
// not on threads — and a run resumed from a checkpoint is bit for bit the
// uninterrupted run.
#include "kicker/agents/training/trainer.h"

#include <gtest/gtest.h>

#include "../../world/world_test_util.h"

namespace kicker {
namespace {

MdpEnvConfig env_config() {
  MdpEnvConfig c = MdpEnvConfig::load(test::config_path("mdp_env.json"));
  c.opponent = "blocked";
  return c;
}

AdpConfig adp_config() { return AdpConfig::load(test::config_path("adp.json")); }

TrainOptions options(int threads) {
  TrainOptions o;
  o.envs = 2;
  o.threads = threads;
  o.seed = 5;
  o.round_seconds = 25;
  o.sim_hours = 1e9;  // rounds are played one by one below
  return o;
}

std::string text_after(Trainer& t, int rounds) {
  while (t.rounds() < rounds) t.play_round();
  return format_table(t.table());
}

TEST(Trainer, RecordsTransitionsAndPlaysTheRoundsTime) {
  Trainer t(env_config(), adp_config(), options(2));
  t.play_round();
  EXPECT_EQ(t.rounds(), 1);
  EXPECT_DOUBLE_EQ(t.stats().sim_seconds, 50.0);
  EXPECT_GT(t.stats().total_transitions(), 0);
  EXPECT_EQ(t.stats().total_transitions(),
            t.agent().table().module_total(Module::Opponent) + t.agent().table().module_total(Module::KickImmediately) +
                t.agent().table().module_total(Module::DribbleKick) + t.agent().table().module_total(Module::Dribble));
  EXPECT_EQ(t.agent().rejected_transitions(), 0);
}

TEST(Trainer, SameSeedAndEnvsGiveTheSameTableWhateverTheThreads) {
  Trainer one(env_config(), adp_config(), options(1));
  Trainer two(env_config(), adp_config(), options(2));
  EXPECT_EQ(text_after(one, 2), text_after(two, 2));
}

TEST(Trainer, AnotherSeedGivesAnotherTable) {
  Trainer a(env_config(), adp_config(), options(2));
  TrainOptions o = options(2);
  o.seed = 6;
  Trainer b(env_config(), adp_config(), o);
  EXPECT_NE(text_after(a, 1), text_after(b, 1));
}

TEST(Trainer, AResumedRunIsBitForBitTheUninterruptedOne) {
  test::ScratchDir dir;
  Trainer whole(env_config(), adp_config(), options(2));
  const std::string expected = text_after(whole, 3);

  Trainer first(env_config(), adp_config(), options(2));
  text_after(first, 1);
  save_table(dir.path() / "ckpt.txt", first.table());
  Trainer resumed(env_config(), adp_config(), options(2));
  resumed.resume(load_table(dir.path() / "ckpt.txt"));
  EXPECT_EQ(resumed.rounds(), 1);
  EXPECT_EQ(text_after(resumed, 3), expected);
}

TEST(Trainer, ResumingWithOtherOptionsIsRefused) {
  Trainer t(env_config(), adp_config(), options(2));
  t.play_round();
  TableData ckpt = t.table();
  TrainOptions o = options(2);
  o.envs = 3;
  Trainer other(env_config(), adp_config(), o);
  try {
    other.resume(ckpt);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("trainer.envs = 2, not 3"), std::string::npos) << e.what();
  }
}

TEST(Trainer, StopsAtTheTransitionTarget) {
  TrainOptions o = options(2);
  o.sim_hours = 0;
  o.transitions = 10;
  Trainer t(env_config(), adp_config(), o);
  t.run();
  EXPECT_GE(t.stats().total_transitions(), 10);
  EXPECT_TRUE(t.done());
}

}  // namespace
}  // namespace kicker
