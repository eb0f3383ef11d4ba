// The state classifier (thesis §5.1.1, §5.1.3; SPEC §3, §5): every one of
// the 149 states comes back from a Situation built from its facts; the
// same situation is different states in different sets; transient
// situations are no state; and the end-set priority.
#include "kicker/env/mdp/state_classifier.h"

#include <gtest/gtest.h>

#include "mdp_test_util.h"

namespace kicker {
namespace {

constexpr StateSet kSets[] = {StateSet::DribbleStart, StateSet::KickStart, StateSet::KickImmediatelyStart,
                              StateSet::OpponentStart, StateSet::Goal,     StateSet::KickEnd};

// a robot rod controls a seen ball
Situation robot(RodRole rod, Region region, Band band, SpeedClass speed, bool locked = false) {
  Situation s;
  s.ball_known = true;
  s.controller = Controller::Robot;
  s.rod = rod;
  s.region = region;
  s.band = band;
  s.speed = speed;
  s.locked = locked;
  return s;
}

Situation opponent(RodRole rod) {
  Situation s;
  s.ball_known = true;
  s.controller = Controller::Opponent;
  s.rod = rod;
  s.speed = SpeedClass::Slow;
  return s;
}

Situation goal_for(Team team) {
  Situation s;
  s.ball_known = true;
  s.goal_for = team;
  return s;
}

// the situation a state describes, from its facts alone (the inverse of the
// classifier's rules); a rolling ball is put in the negative lock band, one
// of the "any band" it allows
Situation situation_for(MdpState st) {
  const StateInfo& si = state_info(st);
  switch (si.set) {
    case StateSet::Goal: return goal_for(si.kind == StateKind::OpponentGoal ? Team::Robot : Team::Opponent);
    case StateSet::OpponentStart: return opponent(*si.rod);
    default: break;
  }
  Band band = si.band == Band::None ? Band::NegativeLock : si.band;
  return robot(*si.rod, *si.region, band, *si.speed, si.locked);
}

std::optional<MdpState> named(const char* name) {
  std::optional<MdpState> s = state_from_name(name);
  EXPECT_TRUE(s) << name;
  return s;
}

// ---- every state round-trips ------------------------------------------------------

TEST(StateClassifier, EveryStateComesBackFromItsSituationInItsSet) {
  for (MdpState s : all_states()) {
    Situation sit = situation_for(s);
    EXPECT_EQ(classify(sit, state_set(s)), s) << state_name(s);
  }
}

TEST(StateClassifier, EveryKickEndStateComesBackFromClassifyEnd) {
  for (MdpState s : states_of(StateSet::KickEnd)) {
    Situation sit = situation_for(s);
    EXPECT_EQ(classify_end(sit), s) << state_name(s);
    EXPECT_EQ(classify(sit, StateSet::KickEnd), s) << state_name(s);
  }
}

TEST(StateClassifier, RollingStatesComeBackFromEveryBandOfTheRod) {
  for (MdpState s : states_of(StateSet::KickImmediatelyStart))
    for (Band band : {Band::NegativeLock, Band::Kickable, Band::PositiveLock}) {
      Situation sit = situation_for(s);
      sit.band = band;
      EXPECT_EQ(classify(sit, StateSet::KickImmediatelyStart), s) << state_name(s) << " in " << band_name(band);
      EXPECT_EQ(classify_end(sit), s) << state_name(s) << " in " << band_name(band);
    }
}

TEST(StateClassifier, AStateIsOnlyInTheSetsItsSituationBelongsTo) {
  // a DribbleStart situation is no KickImmediatelyStart state, an opponent's
  // ball no robot state, a goal nothing but a goal, ...
  for (MdpState s : all_states()) {
    Situation sit = situation_for(s);
    for (StateSet set : {StateSet::OpponentStart, StateSet::Goal, StateSet::KickImmediatelyStart}) {
      if (set == state_set(s)) continue;
      if (set == StateSet::KickImmediatelyStart && state_info(s).kind == StateKind::LowSpeed) continue;
      EXPECT_FALSE(classify(sit, set)) << state_name(s) << " as " << state_set_name(set);
    }
  }
}

// ---- one situation, several sets ------------------------------------------------

TEST(StateClassifier, AStillKickableBallIsAKickStartAndADribbleStartState) {
  Situation sit = robot(RodRole::Defender, Region::Middle, Band::Kickable, SpeedClass::Still);
  EXPECT_EQ(classify(sit, StateSet::KickStart), named("StillDefenderMiddle"));
  EXPECT_EQ(classify(sit, StateSet::DribbleStart), named("DefenderMiddleKickableStill"));
  EXPECT_EQ(classify_end(sit), named("DefenderMiddleKickableStill"));
  EXPECT_FALSE(classify(sit, StateSet::KickImmediatelyStart));
}

TEST(StateClassifier, ASlowKickableBallIsLowSpeedForDribbleKickAndRollingAtTheEnd) {
  Situation sit = robot(RodRole::Defender, Region::Left0, Band::Kickable, SpeedClass::Slow);
  EXPECT_EQ(classify(sit, StateSet::KickStart), named("LowSpeedDefenderLeft0"));
  EXPECT_EQ(classify(sit, StateSet::KickImmediatelyStart), named("RollingDefenderLeft0"));
  EXPECT_EQ(classify_end(sit), named("RollingDefenderLeft0"));
  EXPECT_FALSE(classify(sit, StateSet::DribbleStart));
}

TEST(StateClassifier, KickStartSituationsEndAsTheirKickEndCounterparts) {
  // KickStart is not in KickEndStates: its Still situations end as
  // KickableStill, its LowSpeed situations as Rolling
  for (MdpState s : states_of(StateSet::KickStart)) {
    const StateInfo& si = state_info(s);
    StateKind end_kind = si.kind == StateKind::Still ? StateKind::KickableStill : StateKind::Rolling;
    EXPECT_EQ(classify_end(situation_for(s)), region_state(end_kind, *si.rod, *si.region)) << state_name(s);
  }
}

// ---- the rules --------------------------------------------------------------------

TEST(StateClassifier, ALockedBallIsALockStateAtAnySpeedClass) {
  for (SpeedClass speed : {SpeedClass::Still, SpeedClass::Slow, SpeedClass::Medium}) {
    Situation sit = robot(RodRole::Midfield, Region::Right1, Band::PositiveLock, speed, true);
    EXPECT_EQ(classify(sit, StateSet::DribbleStart), named("MidfieldRight1PositiveLock")) << speed_class_name(speed);
    EXPECT_EQ(classify_end(sit), named("MidfieldRight1PositiveLock")) << speed_class_name(speed);
    EXPECT_FALSE(classify(sit, StateSet::KickImmediatelyStart)) << "a pressed ball is not rolling";
  }
}

TEST(StateClassifier, LockedCountsOnlyInALockBand) {
  Situation sit = robot(RodRole::Attacker, Region::Middle, Band::Kickable, SpeedClass::Still, true);
  EXPECT_EQ(classify(sit, StateSet::DribbleStart), named("AttackerMiddleKickableStill"));
  EXPECT_EQ(classify(sit, StateSet::KickStart), named("StillAttackerMiddle"));
}

TEST(StateClassifier, AStillUnlockedBallInALockBandIsLockStill) {
  EXPECT_EQ(classify(robot(RodRole::Attacker, Region::Left1, Band::NegativeLock, SpeedClass::Still),
                     StateSet::DribbleStart),
            named("AttackerLeft1NegativeLockStill"));
  EXPECT_EQ(classify_end(robot(RodRole::Attacker, Region::Left1, Band::PositiveLock, SpeedClass::Still)),
            named("AttackerLeft1PositiveLockStill"));
}

TEST(StateClassifier, KickStartNeedsTheKickableBand) {
  EXPECT_FALSE(classify(robot(RodRole::Defender, Region::Middle, Band::NegativeLock, SpeedClass::Still),
                        StateSet::KickStart));
  EXPECT_FALSE(classify(robot(RodRole::Defender, Region::Middle, Band::PositiveLock, SpeedClass::Slow),
                        StateSet::KickStart));
}

TEST(StateClassifier, GoalkeeperOuterRegionsFold) {
  EXPECT_EQ(classify_end(robot(RodRole::Goalkeeper, Region::Left1, Band::NegativeLock, SpeedClass::Still, true)),
            named("GoalkeeperLeft0NegativeLock"));
  EXPECT_EQ(classify(robot(RodRole::Goalkeeper, Region::Right1, Band::Kickable, SpeedClass::Slow),
                     StateSet::KickStart),
            named("LowSpeedGoalkeeperRight0"));
}

TEST(StateClassifier, TheOpponentsGoalkeeperIsOpponentDefender) {
  EXPECT_EQ(classify_end(opponent(RodRole::Goalkeeper)), named("OpponentDefender"));
  EXPECT_EQ(classify_end(opponent(RodRole::Defender)), named("OpponentDefender"));
  EXPECT_EQ(classify_end(opponent(RodRole::Midfield)), named("OpponentMidfield"));
  EXPECT_EQ(classify(opponent(RodRole::Attacker), StateSet::OpponentStart), named("OpponentAttacker"));
}

TEST(StateClassifier, GoalsAreNamedByWhoScored) {
  EXPECT_EQ(classify_end(goal_for(Team::Robot)), kOpponentGoal);
  EXPECT_EQ(classify_end(goal_for(Team::Opponent)), kOwnGoal);
}

// ---- priority ---------------------------------------------------------------------

TEST(StateClassifier, AGoalOverridesEverythingEvenAnUnseenBall) {
  Situation sit = robot(RodRole::Defender, Region::Middle, Band::NegativeLock, SpeedClass::Still, true);
  sit.goal_for = Team::Opponent;
  EXPECT_EQ(classify_end(sit), kOwnGoal);
  EXPECT_FALSE(classify(sit, StateSet::DribbleStart));
  sit.ball_known = false;
  EXPECT_EQ(classify_end(sit), kOwnGoal);
  EXPECT_EQ(classify(sit, StateSet::Goal), kOwnGoal);
}

TEST(StateClassifier, OpponentControlOverridesTheRobotRodFields) {
  Situation sit = robot(RodRole::Midfield, Region::Middle, Band::Kickable, SpeedClass::Still);
  sit.controller = Controller::Opponent;
  EXPECT_EQ(classify_end(sit), named("OpponentMidfield"));
  EXPECT_FALSE(classify(sit, StateSet::DribbleStart));
  EXPECT_FALSE(classify(sit, StateSet::KickStart));
}

TEST(StateClassifier, AStillBallEndsAsDribbleStartNotRolling) {
  Situation still = robot(RodRole::Defender, Region::Right0, Band::NegativeLock, SpeedClass::Still);
  EXPECT_EQ(state_set(*classify_end(still)), StateSet::DribbleStart);
  Situation slow = robot(RodRole::Defender, Region::Right0, Band::NegativeLock, SpeedClass::Slow);
  EXPECT_EQ(state_set(*classify_end(slow)), StateSet::KickImmediatelyStart);
}

// ---- transient situations -------------------------------------------------------

TEST(StateClassifier, AnUnknownBallIsNoState) {
  for (MdpState s : all_states()) {
    if (is_terminal(s)) continue;
    Situation sit = situation_for(s);
    sit.ball_known = false;
    for (StateSet set : kSets) EXPECT_FALSE(classify(sit, set)) << state_name(s) << " in " << state_set_name(set);
  }
}

TEST(StateClassifier, ABallNobodyControlsIsNoState) {
  Situation sit = robot(RodRole::Midfield, Region::Middle, Band::Kickable, SpeedClass::Still);
  sit.controller = Controller::Nobody;
  for (StateSet set : kSets) EXPECT_FALSE(classify(sit, set)) << state_set_name(set);
  EXPECT_FALSE(classify_end(Situation{}));  // the default situation: nothing known
}

TEST(StateClassifier, MediumAndFastUnlockedBallsAreTransient) {
  for (SpeedClass speed : {SpeedClass::Medium, SpeedClass::Fast})
    for (Band band : {Band::NegativeLock, Band::Kickable, Band::PositiveLock}) {
      Situation sit = robot(RodRole::Attacker, Region::Left0, band, speed);
      for (StateSet set : kSets)
        EXPECT_FALSE(classify(sit, set)) << speed_class_name(speed) << " in " << band_name(band) << " as "
                                         << state_set_name(set);
    }
}

TEST(StateClassifier, ARobotControllerWithoutABandIsNoState) {
  Situation sit = robot(RodRole::Defender, Region::Middle, Band::None, SpeedClass::Still);
  for (StateSet set : kSets) EXPECT_FALSE(classify(sit, set)) << state_set_name(set);
}

}  // namespace
}  // namespace kicker
