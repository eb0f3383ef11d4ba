// A table pretrained against Blocked beats an untrained one against
// Blocked (issue 5): both go on learning over the same 100 seeded games,
// the way the robot would start from them. The pretrained table is
// assets/tables/blocked_combined_30h.table (kicker train --opponent blocked
// --sim-hours 30 --envs 8 --seed 1; README "Learning results").
// Not reached (issue 5 open), so disabled: on the corrected MdpEnv (stop
// 10: reset no longer leaks an earlier episode's action state) seed 4 gives
// pretrained 52:48 goals, 5.9 kicks per goal; untrained 51:49, 6.8; over
// seeds 4-7 pretrained 193:207, untrained 217:183 (README "Learning
// results"). Stop 9's 56:44 vs 49:51 was measured on the leaking env.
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

TEST(PretrainedTable, DISABLED_BeatsAnUntrainedOneAgainstBlocked) {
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
  std::printf("pretrained %lld:%lld (%.0f kicks to score 10), untrained %lld:%lld (%.0f)\n",
              static_cast<long long>(with.goals_for), static_cast<long long>(with.goals_against), with.kicks_to_score_10(),
              static_cast<long long>(without.goals_for), static_cast<long long>(without.goals_against),
              without.kicks_to_score_10());
  EXPECT_GE(share(with), share(without) + 0.03);
  ASSERT_GT(with.goals_for, 0);
  ASSERT_GT(without.goals_for, 0);
  EXPECT_LE(with.kicks_to_score_10(), 0.85 * without.kicks_to_score_10());
}

}  // namespace
}  // namespace kicker
