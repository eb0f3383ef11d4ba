// The time-of-possession rule of table soccer (ITSF rules: 10 s on the
// five-man rod, 15 s on every other rod, the goalkeeper and the defender
// counting as one rod). After a violation the opponent gets the ball: at
// its two-man rod (defender) when the ball was held on the three-man rod
// (attacker), at its five-man rod (midfield) otherwise.
//
// Possession is a place, not a touch: the ball is in a team's zone while it
// is within reach (rod_reach) of one of its rods, or anywhere from its end
// wall to the reach in front of its defender (goalkeeper and defender as
// one). The zones of the two teams do not overlap; between them the ball
// is nobody's and the clock stops. A PossessionClock times how long the
// ball has stayed in one zone. The referee (MdpEnv) keeps one on the true
// ball and enforces the rule; the robot's Player keeps one on the ball it
// sees, so that it shoots before its time is up (player.h).
#pragma once

#include <optional>

#include <nlohmann/json.hpp>

#include "kicker/env/mdp/mdp_state.h"
#include "kicker/env/world/json_config.h"
#include "kicker/env/world/table_config.h"

namespace kicker {

struct PossessionRule {
  bool enabled = true;
  double five_man_rod = 10;  // the longest a team may keep the ball at its midfield (s)
  double other_rods = 15;    // at its attacker, or its goalkeeper and defender together (s)
  // the robot's Player: with less than this left, it no longer chooses to
  // hold the ball (DoNothing) where it may kick (s)
  double shoot_margin = 3;

  static PossessionRule read(const JsonConfig::Node& node);
  nlohmann::json to_json() const;  // the same keys
};

// a team's possession zone: its attacker, its midfield, or its goalkeeper
// and defender as one (named by the defender)
struct PossessionZone {
  Team team = Team::Robot;
  RodRole rod = RodRole::Defender;  // Defender (goalkeeper and defender), Midfield or Attacker
  friend bool operator==(PossessionZone, PossessionZone) = default;
};

// the zone the ball's centre at world x lies in; nullopt between zones
std::optional<PossessionZone> possession_zone(const TableConfig& t, double x);
// the time the rule allows in a zone (s)
double possession_limit(const PossessionRule& r, PossessionZone z);
// where the rule gives the ball after `z`'s team held it too long: the
// other team's defender after an attacker's violation, its midfield
// otherwise
PossessionZone possession_given_to(PossessionZone z);

class PossessionClock;
// the robot may still choose to hold the ball (DoNothing) at `time`: the
// rule is off, the ball is not in a robot zone, or more than shoot_margin
// of the zone's limit is left
bool may_hold(const PossessionRule& r, const PossessionClock& c, double time);

// how long the ball has stayed in one zone
class PossessionClock {
 public:
  void reset() { zone_.reset(); }
  // one cycle: the ball's centre at world x at time t (s)
  void update(const TableConfig& t, double time, double x);
  std::optional<PossessionZone> zone() const { return zone_; }
  // seconds the ball has been in zone() (0 between zones)
  double held(double time) const { return zone_ ? time - since_ : 0; }

 private:
  std::optional<PossessionZone> zone_;
  double since_ = 0;
};

}  // namespace kicker
