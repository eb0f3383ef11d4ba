#include "kicker/env/mdp/possession.h"

#include <cmath>

#include "kicker/env/world/geometry.h"

namespace kicker {

PossessionRule PossessionRule::read(const JsonConfig::Node& n) {
  PossessionRule r;
  r.enabled = n.boolean("enabled");
  r.five_man_rod = n.positive("five_man_rod");
  r.other_rods = n.positive("other_rods");
  r.shoot_margin = n.number("shoot_margin", 0.0, 60.0);
  if (r.shoot_margin >= std::min(r.five_man_rod, r.other_rods))
    n.fail("shoot_margin", "must be shorter than the shortest limit");
  return r;
}

nlohmann::json PossessionRule::to_json() const {
  return {{"enabled", enabled}, {"five_man_rod", five_man_rod}, {"other_rods", other_rods}, {"shoot_margin", shoot_margin}};
}

std::optional<PossessionZone> possession_zone(const TableConfig& t, double x) {
  const double reach = rod_reach(t);
  for (Team team : {Team::Robot, Team::Opponent}) {
    // in the team's own frame: x grows towards the other team's goal
    const double own = team == Team::Robot ? x : -x;
    const double defender = t.rod_type(RodRole::Defender).x;
    if (own <= defender + reach) return PossessionZone{team, RodRole::Defender};
    for (RodRole rod : {RodRole::Midfield, RodRole::Attacker})
      if (std::abs(own - t.rod_type(rod).x) <= reach) return PossessionZone{team, rod};
  }
  return std::nullopt;
}

double possession_limit(const PossessionRule& r, PossessionZone z) {
  return z.rod == RodRole::Midfield ? r.five_man_rod : r.other_rods;
}

PossessionZone possession_given_to(PossessionZone z) {
  const Team other = z.team == Team::Robot ? Team::Opponent : Team::Robot;
  return {other, z.rod == RodRole::Attacker ? RodRole::Defender : RodRole::Midfield};
}

bool may_hold(const PossessionRule& r, const PossessionClock& c, double time) {
  std::optional<PossessionZone> z = c.zone();
  if (!r.enabled || !z || z->team != Team::Robot) return true;
  return c.held(time) < possession_limit(r, *z) - r.shoot_margin;
}

void PossessionClock::update(const TableConfig& t, double time, double x) {
  std::optional<PossessionZone> z = possession_zone(t, x);
  if (z != zone_) since_ = time;
  zone_ = z;
}

}  // namespace kicker
