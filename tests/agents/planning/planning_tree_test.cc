// PlanningTree: the planning tree chooses by playouts on its own copy of
// the simulated table, from what the robot knows only, and learns its
// reaction probabilities by counting.
#include "kicker/agents/planning/planning_tree.h"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "kicker/agents/planning/planner_setup.h"
#include "kicker/env/gym/ball_placement.h"

namespace kicker {
namespace {

const std::string kConfigs = std::string(KICKER_SOURCE_DIR) + "/configs/";

MdpEnvConfig env_config(const std::string& opponent) {
  MdpEnvConfig c = MdpEnvConfig::load(kConfigs + "mdp_env.json");
  c.opponent = opponent;
  return c;
}

PlannerConfig planner_config(const std::string& reactions, int depth) {
  PlannerConfig p = PlannerConfig::load(kConfigs + "planner.json");
  p.reactions.clear();
  for (std::size_t i = 0; i <= reactions.size();) {
    std::size_t j = std::min(reactions.find(',', i), reactions.size());
    p.reactions.push_back(reactions.substr(i, j - i));
    i = j + 1;
  }
  p.depth = depth;
  p.deadline = 0;
  return p;
}

// an env at the first decision after the ball was placed for `target`
struct Placed {
  MdpEnv env;
  int state = 0;
  MdpInfo info;
  Placed(const MdpEnvConfig& c, const std::string& target, std::uint64_t seed) : env(c) {
    std::mt19937_64 rng(seed);
    std::optional<BallPlacement> p = place_ball_for(*state_from_name(target), env.sim().table(), BallPlacementConfig{}, rng);
    if (!p) throw std::runtime_error("no placement for " + target);
    std::tie(state, info) = env.reset(seed, *p);
  }
};

double value_of(const PlanningTree& tree, MdpAction a) {
  for (const PlanningTree::ActionValue& v : tree.last_values())
    if (v.action == a) return v.value;
  return std::numeric_limits<double>::quiet_NaN();
}

TEST(PlanningTree, KicksAtAnOpenGoalRatherThanWaiting) {
  // the opponent's figures up (Clear), the ball rolling slowly at the
  // robot's attacker: a kick scores, waiting does not
  const MdpEnvConfig c = env_config("clear");
  Placed g(c, "RollingAttackerMiddle", 3);
  ASSERT_EQ(g.info.module, Module::KickImmediately) << state_name(MdpState{g.state});
  const MdpModel& model = g.env.model();
  PlannerSetup setup = planner_setup(planner_config("clear", 1), c, ::testing::TempDir());
  PlanningTree tree(setup.model, model, setup.config);
  tree.perceive(decision_context(g.env.player().world()));
  const MdpAction kick = to_action(BasicAction::KickFastForward), wait = to_action(BasicAction::DoNothing);
  ASSERT_TRUE(g.info.action_mask.test(wait));
  EXPECT_EQ(tree.choose(MdpState{g.state}, g.info.action_mask), kick);
  EXPECT_EQ(tree.stats().planned, 1);
  EXPECT_GT(value_of(tree, kick), 0.9);  // the playout scored
  EXPECT_LT(value_of(tree, wait), value_of(tree, kick) - 0.3);
}

TEST(PlanningTree, PlaysEachPairAsOftenAsItsSamplesAndValuesItByTheirMean) {
  // one decision with one playout a pair, then with three: three times the
  // playouts, and each action's value a mean of goals (±1) and leaves, so
  // within [-1, 1]
  const MdpEnvConfig c = env_config("blocked");
  Placed g(c, "RollingAttackerMiddle", 3);
  const MdpModel& model = g.env.model();
  PlannerSetup one = planner_setup(planner_config("blocked,clear", 1), c, ::testing::TempDir());
  PlannerSetup three = one;
  three.config.samples_per_layer = {3, 1, 1, 1};
  PlanningTree a(one.model, model, one.config), b(three.model, model, three.config);
  const DecisionContext context = decision_context(g.env.player().world());
  a.perceive(context);
  b.perceive(context);
  a.choose(MdpState{g.state}, g.info.action_mask);
  b.choose(MdpState{g.state}, g.info.action_mask);
  ASSERT_EQ(a.stats().planned, 1);
  ASSERT_EQ(b.stats().planned, 1);
  EXPECT_EQ(b.stats().last_playouts, 3 * a.stats().last_playouts);
  ASSERT_EQ(a.last_values().size(), b.last_values().size());
  for (const PlanningTree::ActionValue& v : b.last_values()) {
    EXPECT_GE(v.value, -1.0);
    EXPECT_LE(v.value, 1.0);
  }
}

TEST(PlanningTree, PlansFromTheRobotsKnowledgeNeverTheTrueTable) {
  // two tables alike but for the opponent's rods (turned up on one,
  // hanging on the other), which the robot cannot see: the robot's
  // knowledge is the same, and so is every value the planner finds
  const MdpEnvConfig up = env_config("clear"), down = env_config("centered");
  Placed a(up, "StillAttackerMiddle", 5), b(down, "StillAttackerMiddle", 5);
  ASSERT_NE(a.env.sim().rods(Team::Opponent)[3].angle, b.env.sim().rods(Team::Opponent)[3].angle);
  ASSERT_EQ(a.state, b.state);
  const DecisionContext ca = decision_context(a.env.player().world()), cb = decision_context(b.env.player().world());
  EXPECT_EQ(ca.ball.x, cb.ball.x);
  EXPECT_EQ(ca.ball.y, cb.ball.y);
  EXPECT_EQ(ca.rods[3].slide, cb.rods[3].slide);

  PlannerSetup setup = planner_setup(planner_config("hold,clear", 1), up, ::testing::TempDir());
  PlanningTree ta(setup.model, a.env.model(), setup.config), tb(setup.model, b.env.model(), setup.config);
  ta.perceive(ca);
  tb.perceive(cb);
  EXPECT_EQ(ta.choose(MdpState{a.state}, a.info.action_mask), tb.choose(MdpState{b.state}, b.info.action_mask));
  ASSERT_EQ(ta.last_values().size(), tb.last_values().size());
  ASSERT_GT(ta.last_values().size(), 1u);
  for (std::size_t i = 0; i < ta.last_values().size(); ++i) EXPECT_EQ(ta.last_values()[i].value, tb.last_values()[i].value);

  // without the robot's knowledge it plans nothing: the decision tree decides
  PlanningTree blind(setup.model, a.env.model(), setup.config);
  EXPECT_EQ(blind.choose(MdpState{a.state}, a.info.action_mask), to_action(BasicAction::KickFastForward));
  EXPECT_EQ(blind.stats().planned, 0);
}

TEST(PlanningTree, DecidesAcrossCyclesAsItDoesAtOnce) {
  // the runner's way: asked every cycle until it answers, from the
  // context it was given when it started
  const MdpEnvConfig c = env_config("centered");
  Placed g(c, "StillAttackerMiddle", 5);
  PlannerSetup setup = planner_setup(planner_config("hold,clear", 1), c, ::testing::TempDir());
  PlanningTree now(setup.model, g.env.model(), setup.config), across(setup.model, g.env.model(), setup.config);
  const DecisionContext context = decision_context(g.env.player().world());
  now.perceive(context);
  const MdpAction a = now.choose(MdpState{g.state}, g.info.action_mask);
  std::optional<MdpAction> b;
  int cycles = 0;
  for (; !b && cycles < 100000; ++cycles) {
    across.perceive(context);
    b = across.poll(MdpState{g.state}, g.info.action_mask);
    if (!b) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  ASSERT_TRUE(b.has_value());
  EXPECT_EQ(*b, a);
  EXPECT_GT(cycles, 1);  // it did not block the first cycle
  EXPECT_EQ(across.stats().planned, 1);
}

TEST(PlanningTree, CountsTheReactionThatExplainsWhatHappened) {
  // the real opponent has its figures up (Clear); the hypotheses are hold
  // (rods still and centred) and clear. After each decision the count goes
  // to the hypotheses that predicted how the action really ended, and only
  // when they are not all of them (a kick both score with, or one still
  // running when every playout stopped, tells them apart no better)
  const MdpEnvConfig c = env_config("clear");
  PlannerSetup setup = planner_setup(planner_config("hold,clear", 1), c, ::testing::TempDir());
  int counted = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    Placed g(c, "StillAttackerMiddle", seed);
    PlanningTree tree(setup.model, g.env.model(), setup.config);
    tree.perceive(decision_context(g.env.player().world()));
    const MdpAction a = tree.choose(MdpState{g.state}, g.info.action_mask);
    const int s = ReactionCounts::situation(MdpState{g.state});
    const double before = tree.counts().total(s);
    MdpStepResult r = g.env.step(a.id);  // the real table's answer
    for (const Transition& t : r.info.transitions) tree.observe(t);
    ASSERT_FALSE(r.info.transitions.empty());
    const double added = tree.counts().total(s) - before;
    EXPECT_TRUE(added == 0 || added == 1) << "seed " << seed << ": " << added;
    if (added == 0) continue;
    ++counted;
    // one hypothesis alone explained it: here, with figures up, clear
    EXPECT_DOUBLE_EQ(tree.counts().probability(s, 1), 2.0 / 3) << "seed " << seed;
  }
  EXPECT_GT(counted, 0);
}

// one game of MdpEnv with the planner deciding (perceive, choose, observe)
struct GameRecord {
  std::vector<int> actions;
  int goals_for = 0, goals_against = 0;
  double seconds = 0;
  std::int64_t planned = 0, playouts = 0;
};
GameRecord play(const MdpEnvConfig& c, const PlannerSetup& setup, std::uint64_t seed) {
  MdpEnv env(c);
  PlanningTree tree(setup.model, env.model(), setup.config);
  GameRecord g;
  auto [state, info] = env.reset(seed);
  for (;;) {
    tree.perceive(decision_context(env.player().world()));
    const MdpAction a = tree.choose(MdpState{state}, info.action_mask);
    g.actions.push_back(a.id);
    MdpStepResult r = env.step(a.id);
    for (const Transition& t : r.info.transitions) tree.observe(t);
    state = r.observation;
    info = std::move(r.info);
    if (r.terminated || r.truncated) break;
  }
  g.goals_for = info.goals_for;
  g.goals_against = info.goals_against;
  g.seconds = info.sim_seconds;
  g.planned = tree.stats().planned;
  g.playouts = tree.stats().playouts;
  return g;
}

TEST(PlanningTree, PlaysASeededGameTheSameTwice) {
  MdpEnvConfig c = env_config("blocked");
  c.episode_seconds = 20;
  PlannerSetup setup = planner_setup(planner_config("hold,tracker", 2), c, ::testing::TempDir());
  setup.config.actions_per_layer = {3, 2, 1, 1};
  setup.config.reactions_per_layer = {2, 1, 1, 1};
  const GameRecord a = play(c, setup, 11), b = play(c, setup, 11);
  EXPECT_GT(a.planned, 0);
  EXPECT_GT(a.playouts, a.planned);  // more than one playout per planned decision
  EXPECT_EQ(a.actions, b.actions);
  EXPECT_EQ(a.goals_for, b.goals_for);
  EXPECT_EQ(a.goals_against, b.goals_against);
  EXPECT_DOUBLE_EQ(a.seconds, b.seconds);
}

}  // namespace
}  // namespace kicker
