// AdpAgent as the Player's Selector: it learns from observed transitions,
// plays its policy within the mask, explores with ε, and in the Dynamic
// model limits its curiosity to the Blocked model's best kicks.
#include "kicker/agents/adp/adp_agent.h"

#include <set>

#include <gtest/gtest.h>

#include "adp_test_util.h"

namespace kicker {
namespace {

using test::A;
using test::S;

Transition T(const MdpModel& m, std::string_view s, std::string_view a, std::string_view n) {
  return Transition{*module_of(S(s)), S(s), A(m, a), S(n), 1.0, 0, false};
}

TEST(AdpAgent, AnUntrainedAgentKicksAtOnceAndDribbles) {
  MdpModel model(DribbleForm::Combined);
  AdpAgent agent(model, AdpConfig{}, Rewards{}, 1);
  // every option is optimistic; ties go to the lowest action id
  EXPECT_EQ(agent.choose(S("RollingAttackerMiddle"), model.mask(S("RollingAttackerMiddle"))),
            to_action(BasicAction::KickFastForward));
  MdpAction d = agent.choose(S("DefenderMiddleNegativeLock"), model.mask(S("DefenderMiddleNegativeLock")));
  EXPECT_EQ(model.action_info(d).kind, ActionKind::Dribble);
}

TEST(AdpAgent, ObservedFailuresChangeTheChoice) {
  MdpModel model(DribbleForm::Combined);
  AdpAgent agent(model, AdpConfig{}, Rewards{}, 1);
  for (int i = 0; i < 5; ++i) agent.observe(T(model, "StillAttackerMiddle", "KickFastForward", "OpponentDefender"));
  MdpAction a = agent.choose(S("StillAttackerMiddle"), model.mask(S("StillAttackerMiddle")));
  EXPECT_NE(a, to_action(BasicAction::KickFastForward));
  EXPECT_EQ(agent.table().count(S("StillAttackerMiddle"), to_action(BasicAction::KickFastForward),
                                S("OpponentDefender")),
            5);
}

TEST(AdpAgent, ImpossibleTransitionsAreCountedAsRejectedNotLearned) {
  MdpModel model(DribbleForm::Combined);
  AdpAgent agent(model, AdpConfig{}, Rewards{}, 1);
  agent.observe(T(model, "OpponentAttacker", "SoftBlock", "StillAttackerMiddle"));
  EXPECT_EQ(agent.rejected_transitions(), 1);
  EXPECT_EQ(agent.table().module_total(Module::Opponent), 0);
}

TEST(AdpAgent, ChoosesOnlyWhatTheMaskAllows) {
  MdpModel model(DribbleForm::Single);
  AdpAgent agent(model, AdpConfig{}, Rewards{}, 1);
  MdpState s = S("MidfieldLeft0PositiveLock");
  for (MdpAction only : model.actions(s)) {
    std::vector<std::uint64_t> bits(static_cast<std::size_t>((model.num_actions() + 63) / 64), 0);
    bits[static_cast<std::size_t>(only.id / 64)] |= std::uint64_t{1} << (only.id % 64);
    EXPECT_EQ(agent.choose(s, ActionMask(bits, model.num_actions())), only);
  }
}

TEST(AdpAgent, EpsilonOneExploresEveryApplicableAction) {
  MdpModel model(DribbleForm::Combined);
  AdpConfig config;
  config.epsilon = 1.0;
  AdpAgent agent(model, config, Rewards{}, 7);
  MdpState s = S("StillDefenderLeft1");
  std::set<int> seen;
  for (int i = 0; i < 200; ++i) {
    MdpAction a = agent.choose(s, model.mask(s));
    ASSERT_TRUE(model.mask(s).test(a));
    seen.insert(a.id);
  }
  EXPECT_EQ(seen.size(), model.actions(s).size());
}

TEST(AdpAgent, SameSeedSameChoices) {
  MdpModel model(DribbleForm::Combined);
  AdpConfig config;
  config.epsilon = 0.5;
  AdpAgent a(model, config, Rewards{}, 11), b(model, config, Rewards{}, 11);
  for (MdpState s : model.module_start_states(Module::DribbleKick))
    for (int i = 0; i < 5; ++i) EXPECT_EQ(a.choose(s, model.mask(s)), b.choose(s, model.mask(s)));
}

TEST(AdpAgent, BoundedPlanningReachesTheOfflineSolution) {
  MdpModel model(DribbleForm::Single);
  AdpAgent offline(model, AdpConfig{}, Rewards{}, 1), dyna(model, AdpConfig{}, Rewards{}, 1);
  for (AdpAgent* a : {&offline, &dyna})
    for (int i = 0; i < 12; ++i) {
      a->observe(T(model, "RollingMidfieldMiddle", "KickFastForward", i % 3 ? "OpponentDefender" : "OpponentGoal"));
      a->observe(T(model, "OpponentMidfield", "SoftBlock", "OpponentAttacker"));
    }
  SolveStats st = offline.iterate_offline();
  EXPECT_TRUE(st.converged);
  int calls = 1;
  while (!dyna.plan(PlanBudget::of_sweeps(2))) ++calls;
  EXPECT_GT(calls, 1);
  EXPECT_TRUE(dyna.converged());
  for (MdpState s : all_states()) {
    EXPECT_EQ(dyna.policy(s), offline.policy(s)) << state_name(s);
    EXPECT_NEAR(dyna.utility(s), offline.utility(s), 1e-7);
  }
}

TEST(AdpAgent, DynamicCuriosityTriesOnlyTheBlockedModelsBestFourKicks) {
  MdpModel model(DribbleForm::Combined);
  AdpConfig config;
  config.weighting = Weighting::Dynamic;
  AdpAgent agent(model, config, Rewards{}, 1);
  // the Blocked model: at StillAttackerMiddle the kicks score 9, 8, 7, 6, 2, 1 of 10
  const char* kicks[] = {"KickSlowRight", "KickFastLeft", "KickSlowForward", "KickFastForward", "KickSlowLeft",
                         "KickFastRight"};
  int scores[] = {9, 8, 7, 6, 2, 1};
  for (int k = 0; k < 6; ++k)
    for (int i = 0; i < 10; ++i)
      agent.observe(T(model, "StillAttackerMiddle", kicks[k], i < scores[k] ? "OpponentGoal" : "OpponentDefender"));
  agent.new_player();
  agent.iterate_offline();
  MdpState s = S("StillAttackerMiddle");
  for (int k = 0; k < 6; ++k)
    EXPECT_EQ(agent.allowed(*model.row(s, A(model, kicks[k]))), k < 4) << kicks[k];
  EXPECT_EQ(model.action_name(*agent.policy(s)), "KickSlowRight");

  // the stranger saves KickSlowRight three times: the 15/10/5% shares move
  // the policy to the next kick, never to the excluded ones
  std::set<std::string> chosen;
  for (int round = 0; round < 12; ++round) {
    MdpAction a = agent.choose(s, model.mask(s));
    chosen.insert(std::string(model.action_name(a)));
    agent.observe(Transition{Module::DribbleKick, s, a, S("OpponentDefender"), 1.0, 1, false});
  }
  EXPECT_GT(chosen.size(), 1u);
  EXPECT_EQ(chosen.count("KickSlowLeft"), 0u);
  EXPECT_EQ(chosen.count("KickFastRight"), 0u);
}

}  // namespace
}  // namespace kicker

namespace kicker {
namespace {

TEST(AdpAgent, RestrictedActionsAreNeverChosen) {
  MdpModel model(DribbleForm::Single);
  AdpConfig config;
  config.epsilon = 0.5;
  AdpAgent agent(model, config, Rewards{}, 3);
  // the small game's rules: KickImmediately → DoNothing, DribbleKick → KickFastForward only
  agent.restrict_actions([](MdpState s, MdpAction a) {
    Module m = *module_of(s);
    if (m == Module::KickImmediately) return a == to_action(BasicAction::DoNothing);
    if (m == Module::DribbleKick) return a == to_action(BasicAction::KickFastForward);
    return true;
  });
  for (int i = 0; i < 50; ++i) {
    EXPECT_EQ(agent.choose(S("RollingAttackerMiddle"), model.mask(S("RollingAttackerMiddle"))),
              to_action(BasicAction::DoNothing));
    EXPECT_EQ(agent.choose(S("StillAttackerLeft0"), model.mask(S("StillAttackerLeft0"))),
              to_action(BasicAction::KickFastForward));
  }
  // a rule that leaves a state nothing keeps all of its actions
  agent.restrict_actions([](MdpState, MdpAction) { return false; });
  EXPECT_TRUE(agent.allowed(*model.row(S("RollingAttackerMiddle"), to_action(BasicAction::KickFastForward))));
}

}  // namespace
}  // namespace kicker
