// A table pretrained against Blocked beats an untrained one against
// Blocked by the thesis's own measures (Table 7.3: simulated
// time and kicks to score 10): both go on learning over the same 100
// seeded games, the way the robot would start from them. The pretrained
// table is assets/tables/blocked_combined_30h.table (kicker train
// --opponent blocked --sim-hours 30 --envs 8 --seed 1, on the refereed
// MdpEnv; docs/learning.md).
//
// Measured at seed 4 with the table trained on the current actions:
// pretrained 81:16 goals, 1463 s and 129 kicks per 10 goals; untrained
// 70:19, 2351 s and 76 kicks. The time and the goal share hold; the kicks
// do not, and that assertion fails until pretraining teaches fewer kicks.

#include <thread>

#include <gtest/gtest.h>

#include "../../world/world_test_util.h"
#include "kicker/agents/adp/table_file.h"
#include "kicker/agents/training/evaluator.h"
#include "kicker/agents/training/trainer.h"

namespace kicker {
namespace {

PlayStats play(const MdpEnvConfig& env, const AdpAgent& start) {
  SelectorFactory make = [&](int, std::uint64_t) { return std::make_unique<AdpAgent>(start); };
  EvalOptions o;
  o.games = 100;
  o.seed = 4;
  o.shared = true;
  return evaluate(env, make, o);
}

TEST(PretrainedTable, BeatsAnUntrainedOneAgainstBlocked) {
  MdpEnvConfig env = MdpEnvConfig::load(test::config_path("mdp_env.json"));
  env.opponent = "blocked";
  TableData data = load_table(test::source_dir() / "assets/tables/blocked_combined_30h.table", DribbleForm::Combined);
  MdpModel model(DribbleForm::Combined);
  AdpAgent pretrained = data.make_agent(model, 1), untrained(model, data.config, data.rewards, 1);

  PlayStats with, without;
  std::thread a([&] { with = play(env, pretrained); });
  std::thread b([&] { without = play(env, untrained); });
  a.join();
  b.join();

  auto share = [](const PlayStats& s) {
    return static_cast<double>(s.goals_for) / static_cast<double>(std::max<std::int64_t>(1, s.goals_for + s.goals_against));
  };
  std::printf("pretrained %lld:%lld (%.0f s, %.0f kicks to score 10), untrained %lld:%lld (%.0f s, %.0f kicks)\n",
              static_cast<long long>(with.goals_for), static_cast<long long>(with.goals_against), with.seconds_to_score_10(),
              with.kicks_to_score_10(), static_cast<long long>(without.goals_for),
              static_cast<long long>(without.goals_against), without.seconds_to_score_10(), without.kicks_to_score_10());
  ASSERT_GT(with.goals_for, 0);
  ASSERT_GT(without.goals_for, 0);
  // Table 7.3's measures: less time and far fewer kicks to score 10
  EXPECT_LE(with.seconds_to_score_10(), 0.95 * without.seconds_to_score_10());
  EXPECT_LE(with.kicks_to_score_10(), 0.6 * without.kicks_to_score_10());
  // and no worse a goal share, to within the noise of 100 games
  EXPECT_GE(share(with), share(without) - 0.05);
}

}  // namespace
}  // namespace kicker
