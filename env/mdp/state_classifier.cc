#include "kicker/env/mdp/state_classifier.h"

namespace kicker {
namespace {

bool lock_band(Band b) { return b == Band::NegativeLock || b == Band::PositiveLock; }
// locked counts only in a lock band (the world model's definition)
bool pressed(const Situation& s) { return s.locked && lock_band(s.band); }

std::optional<MdpState> goal(const Situation& s) {
  if (!s.goal_for) return std::nullopt;
  return *s.goal_for == Team::Robot ? kOpponentGoal : kOwnGoal;
}

// a robot rod controls a ball it can see, and no goal was scored
bool robot_controls(const Situation& s) {
  return !s.goal_for && s.ball_known && s.controller == Controller::Robot && s.band != Band::None;
}

std::optional<MdpState> opponent(const Situation& s) {
  if (s.goal_for || !s.ball_known || s.controller != Controller::Opponent) return std::nullopt;
  return opponent_state(s.rod);
}

std::optional<MdpState> dribble_start(const Situation& s) {
  if (!robot_controls(s)) return std::nullopt;
  if (pressed(s))
    return region_state(s.band == Band::NegativeLock ? StateKind::NegativeLock : StateKind::PositiveLock, s.rod,
                        s.region);
  if (s.speed != SpeedClass::Still) return std::nullopt;
  switch (s.band) {
    case Band::NegativeLock: return region_state(StateKind::NegativeLockStill, s.rod, s.region);
    case Band::PositiveLock: return region_state(StateKind::PositiveLockStill, s.rod, s.region);
    case Band::Kickable: return region_state(StateKind::KickableStill, s.rod, s.region);
    case Band::None: break;
  }
  return std::nullopt;
}

std::optional<MdpState> kick_start(const Situation& s) {
  if (!robot_controls(s) || s.band != Band::Kickable) return std::nullopt;
  if (s.speed == SpeedClass::Still) return region_state(StateKind::Still, s.rod, s.region);
  if (s.speed == SpeedClass::Slow) return region_state(StateKind::LowSpeed, s.rod, s.region);
  return std::nullopt;
}

std::optional<MdpState> kick_immediately_start(const Situation& s) {
  if (!robot_controls(s) || pressed(s) || s.speed != SpeedClass::Slow) return std::nullopt;
  return region_state(StateKind::Rolling, s.rod, s.region);
}

}  // namespace

std::optional<MdpState> classify(const Situation& s, StateSet set) {
  switch (set) {
    case StateSet::Goal: return goal(s);
    case StateSet::OpponentStart: return opponent(s);
    case StateSet::DribbleStart: return dribble_start(s);
    case StateSet::KickStart: return kick_start(s);
    case StateSet::KickImmediatelyStart: return kick_immediately_start(s);
    case StateSet::KickEnd: return classify_end(s);
  }
  return std::nullopt;
}

std::optional<MdpState> classify_end(const Situation& s) {
  if (auto g = goal(s)) return g;
  if (auto o = opponent(s)) return o;
  if (auto d = dribble_start(s)) return d;
  return kick_immediately_start(s);
}

}  // namespace kicker
