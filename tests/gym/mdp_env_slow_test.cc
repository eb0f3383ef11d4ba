// MdpEnv coverage (label `slow`): against Centered with random legal
// actions, which of the 149 states a bounded seeded run reaches. Half the
// serves are exploring starts (the ball at rest at a random robot rod,
// serve.at_rod_fraction), the rest the usual throw-in. Prints the coverage
// and the states never reached.
#include "kicker/env/gym/mdp_env.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <vector>

#include "kicker/env/mdp/selector.h"

namespace kicker {
namespace {

TEST(MdpEnvSlow, RandomPlayAgainstCenteredWithExploringStartsCoversMostStates) {
  MdpEnvConfig c = MdpEnvConfig::load(std::filesystem::path(KICKER_SOURCE_DIR) / "configs" / "mdp_env.json");
  c.opponent = "centered";
  c.episode_seconds = 300;
  c.serve.at_rod_fraction = 0.5;
  MdpEnv env(c);
  std::vector<int> visits(kNumMdpStates, 0);
  RandomSelector selector(1);
  for (std::uint64_t game = 0; game < 150; ++game) {
    auto [state, info] = env.reset(1000 + game);
    ++visits[static_cast<std::size_t>(state)];
    for (;;) {
      MdpStepResult r = env.step(selector.choose(MdpState{state}, info.action_mask).id);
      for (const Transition& t : r.info.transitions) ++visits[static_cast<std::size_t>(t.next.id)];
      if (r.terminated || r.truncated) break;
      state = r.observation;
      ++visits[static_cast<std::size_t>(state)];
      info = std::move(r.info);
    }
  }
  int covered = 0;
  std::string missing;
  for (int i = 0; i < kNumMdpStates; ++i) {
    if (visits[static_cast<std::size_t>(i)]) ++covered;
    else missing += std::string(" ") + std::string(state_name(MdpState{i}));
  }
  std::printf("coverage: %d of %d states in 150 games against Centered\nnot reached:%s\n", covered, kNumMdpStates,
              missing.c_str());
  EXPECT_GE(covered, 130);
  // the goals and the opponent states are always among them
  EXPECT_GT(visits[static_cast<std::size_t>(kOpponentGoal.id)], 0);
  for (MdpState s : states_of(StateSet::OpponentStart)) EXPECT_GT(visits[static_cast<std::size_t>(s.id)], 0);
}

}  // namespace
}  // namespace kicker
