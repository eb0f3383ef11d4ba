// PlayoutWorker: the playouts of one node and reaction share their watch
// and settle cycles (played once, then replayed without the simulator), and
// a replayed playout ends exactly where a fresh one does, also when the
// reaction first settles the opponent's rods at the root; settling them
// changes the playouts.
#include "kicker/agents/planning/playout.h"

#include <gtest/gtest.h>

#include "kicker/agents/planning/planner_setup.h"
#include "kicker/env/gym/ball_placement.h"
#include "kicker/env/gym/mdp_env.h"

namespace kicker {
namespace {

const std::string kConfigs = std::string(KICKER_SOURCE_DIR) + "/configs/";

void expect_same(const PlayoutResult& a, const PlayoutResult& b) {
  EXPECT_EQ(a.played, b.played);
  EXPECT_EQ(a.outcome, b.outcome);
  EXPECT_EQ(a.end_state.has_value(), b.end_state.has_value());
  if (a.end_state && b.end_state) {
    EXPECT_EQ(a.end_state->id, b.end_state->id);
  }
  EXPECT_EQ(a.seconds, b.seconds);
  EXPECT_EQ(a.ball_x, b.ball_x);
  EXPECT_EQ(a.controller, b.controller);
}

struct Played {
  std::vector<PlayoutResult> results;  // per reaction, per legal action
};

// every reaction and legal action from a root of RollingAttackerMiddle vs
// Blocked, each played by a worker that replays its settles and by one that
// forgets before every playout: both must end alike
Played play_every_pair(int opponent_settle_cycles) {
  Played out;
  MdpEnvConfig c = MdpEnvConfig::load(kConfigs + "mdp_env.json");
  c.opponent = "blocked";
  MdpEnv env(c);
  std::mt19937_64 rng(5);
  std::optional<BallPlacement> p =
      place_ball_for(*state_from_name("RollingAttackerMiddle"), env.sim().table(), BallPlacementConfig{}, rng);
  EXPECT_TRUE(p);
  if (!p) return out;
  auto [state, info] = env.reset(5, *p);
  PlannerConfig pc = PlannerConfig::load(kConfigs + "planner.json");
  pc.opponent_settle_cycles = opponent_settle_cycles;
  PlannerSetup setup = planner_setup(pc, c, ::testing::TempDir());
  const MdpModel& model = env.model();
  std::vector<MdpAction> actions;
  for (MdpAction a : model.actions(MdpState{state}))
    if (info.action_mask.test(a)) actions.push_back(a);
  EXPECT_GE(actions.size(), 2u);
  const DecisionContext context = decision_context(env.player().world());

  PlayoutWorker shared(setup.model, model, setup.config), fresh(setup.model, model, setup.config);
  std::optional<PlanningNode> root = shared.root(context, MdpState{state});
  EXPECT_TRUE(root);
  if (!root) return out;
  int played = 0;
  for (int h = 0; h < shared.reactions(); ++h) {
    const std::uint64_t seed = 100 + static_cast<std::uint64_t>(h);
    for (MdpAction a : actions) {
      // `shared` settles once per reaction and replays it for the next
      // actions; `fresh` forgets before every playout
      const std::int64_t before = shared.cycles();
      const PlayoutResult r = shared.play(*root, a, h, seed, static_cast<std::uint64_t>(h));
      const std::int64_t simulated = shared.cycles() - before;
      fresh.forget();
      const std::int64_t fresh_before = fresh.cycles();
      const PlayoutResult f = fresh.play(*root, a, h, seed, static_cast<std::uint64_t>(h));
      const std::int64_t fresh_simulated = fresh.cycles() - fresh_before;
      expect_same(r, f);
      out.results.push_back(r);
      played += r.played;
      // the replay simulated the watch and settle cycles once only
      if (a != actions.front()) {
        EXPECT_LT(simulated, fresh_simulated);
      } else {
        EXPECT_EQ(simulated, fresh_simulated);
      }
    }
  }
  EXPECT_GT(played, 0);
  return out;
}

TEST(PlayoutWorker, AReplayedSettleEndsWhereAFreshOneDoes) { play_every_pair(0); }

TEST(PlayoutWorker, AReplayedSettleEndsWhereAFreshOneDoesAlsoWhenTheOpponentSettlesFirst) {
  const Played centred = play_every_pair(0), settled = play_every_pair(20);
  ASSERT_EQ(centred.results.size(), settled.results.size());
  // the opponent's rods where the hypotheses would have them: other playouts
  int differ = 0;
  for (std::size_t i = 0; i < centred.results.size(); ++i)
    differ += centred.results[i].ball_x != settled.results[i].ball_x ||
              centred.results[i].outcome != settled.results[i].outcome;
  EXPECT_GT(differ, 0);
}

}  // namespace
}  // namespace kicker
