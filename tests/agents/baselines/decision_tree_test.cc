// DecisionTreeSelector: KiRo's reactive rules (thesis Fig. 2.7).
#include "kicker/agents/baselines/decision_tree.h"

#include <gtest/gtest.h>

namespace kicker {
namespace {

MdpState S(std::string_view n) { return *state_from_name(n); }

TEST(DecisionTree, KicksForwardAsSoonAsTheBallIsKickable) {
  MdpModel model(DribbleForm::Combined);
  DecisionTreeSelector tree(model);
  for (Module m : {Module::KickImmediately, Module::DribbleKick})
    for (MdpState s : model.module_start_states(m))
      EXPECT_EQ(tree.choose(s, model.mask(s)), to_action(BasicAction::KickFastForward)) << state_name(s);
}

TEST(DecisionTree, DribblesToTheBallsOwnRegionFirst) {
  MdpModel model(DribbleForm::Combined);
  DecisionTreeSelector tree(model);
  MdpAction a = tree.choose(S("AttackerLeft1NegativeLock"), model.mask(S("AttackerLeft1NegativeLock")));
  EXPECT_EQ(model.action_name(a), "Dribble(StillAttackerLeft1)");
}

TEST(DecisionTree, PlaysAnApplicableActionInEveryStateOfEveryForm) {
  for (DribbleForm f : {DribbleForm::Combined, DribbleForm::Single, DribbleForm::TargetList}) {
    MdpModel model(f);
    DecisionTreeSelector tree(model);
    for (MdpState s : all_states()) {
      if (is_terminal(s)) continue;
      MdpAction a = tree.choose(s, model.mask(s));
      EXPECT_TRUE(model.mask(s).test(a)) << state_name(s);
    }
    // Single: the chosen dribble's target is in the ball's region
    if (f == DribbleForm::Single) {
      MdpAction a = tree.choose(S("MidfieldRight0KickableStill"), model.mask(S("MidfieldRight0KickableStill")));
      ASSERT_EQ(model.dribble_targets(a).size(), 1u);
      EXPECT_EQ(state_name(model.dribble_targets(a)[0]), "StillMidfieldRight0");
    }
  }
}

}  // namespace
}  // namespace kicker
