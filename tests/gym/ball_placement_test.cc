// Ball placements (env/gym/ball_placement.h): a placement for a start
// state puts the ball where that state begins, and MdpEnv::reset(seed,
// placement) then has the Player decide (or, for an Opponent state, run
// the Opponent module) in that state — in most seeded attempts, one start
// state of each kind per rod.
#include "kicker/env/gym/ball_placement.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "../world/world_test_util.h"

#include "kicker/env/gym/mdp_env.h"
#include "kicker/env/world/geometry.h"

namespace kicker {
namespace {

const std::filesystem::path kConfigs = std::filesystem::path(KICKER_SOURCE_DIR) / "configs";

MdpEnvConfig env_config(const std::string& opponent = "blocked") {
  MdpEnvConfig c = MdpEnvConfig::load(kConfigs / "mdp_env.json");
  c.opponent = opponent;
  c.episode_seconds = 60;
  return c;
}

BallPlacementConfig placement_config(const TableConfig& t) {
  JsonConfig doc = JsonConfig::load(kConfigs / "sweep.json");
  return BallPlacementConfig::read(doc.root().at("placement"), t);
}

// the first decision (or Opponent transition) after a placed reset is the target
bool started_in(MdpState target, const std::pair<int, MdpInfo>& r) {
  if (r.first == target.id) return true;
  for (const Transition& t : r.second.transitions)
    if (t.state == target && !t.credited) return true;
  return false;
}

// the fraction of `attempts` seeded placements of `target` that start in it
double start_rate(MdpEnv& env, const BallPlacementConfig& c, MdpState target, int attempts, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  int hits = 0;
  for (int k = 0; k < attempts; ++k) {
    std::optional<BallPlacement> p = place_ball_for(target, env.sim().table(), c, rng);
    EXPECT_TRUE(p.has_value()) << state_name(target);
    if (!p) return 0;
    auto r = env.reset(seed * 100 + static_cast<std::uint64_t>(k), *p);
    if (started_in(target, r)) ++hits;
    else if (std::getenv("KICKER_PLACEMENT_TRACE"))
      std::fprintf(stderr, "%s: first decision %s\n", std::string(state_name(target)).c_str(),
                   std::string(state_name(MdpState{r.first})).c_str());
  }
  return static_cast<double>(hits) / attempts;
}

// one state of `kind` per rod, in the Middle region
void expect_kind_starts(StateKind kind, double min_rate) {
  MdpEnv env(env_config());
  const BallPlacementConfig c = placement_config(env.sim().table());
  for (RodRole rod : {RodRole::Goalkeeper, RodRole::Defender, RodRole::Midfield, RodRole::Attacker}) {
    MdpState s = *region_state(kind, rod, Region::Middle);
    const double rate = start_rate(env, c, s, 6, 3);
    EXPECT_GE(rate, min_rate) << state_name(s);
  }
}

TEST(BallPlacement, ALockedDribbleStartPlacementStartsLocked) { expect_kind_starts(StateKind::PositiveLock, 0.8); }
TEST(BallPlacement, ANegativeLockPlacementStartsLocked) { expect_kind_starts(StateKind::NegativeLock, 0.8); }
TEST(BallPlacement, AStillBallInALockBandStartsLockStill) { expect_kind_starts(StateKind::PositiveLockStill, 0.8); }
TEST(BallPlacement, AStillBallInTheKickableBandStartsKickableStill) {
  expect_kind_starts(StateKind::KickableStill, 0.8);
}
TEST(BallPlacement, AKickStartPlacementIsADribbleKickDecision) { expect_kind_starts(StateKind::Still, 0.8); }
TEST(BallPlacement, ASlowBallAlongTheRodStartsLowSpeed) { expect_kind_starts(StateKind::LowSpeed, 0.8); }
TEST(BallPlacement, ABallRolledSlowlyIntoALockBandStartsRolling) { expect_kind_starts(StateKind::Rolling, 0.8); }

TEST(BallPlacement, TheOpponentGivenTheBallStartsTheOpponentModuleThere) {
  MdpEnv env(env_config());
  const BallPlacementConfig c = placement_config(env.sim().table());
  for (RodRole rod : {RodRole::Defender, RodRole::Midfield, RodRole::Attacker}) {
    MdpState s = opponent_state(rod);
    EXPECT_GE(start_rate(env, c, s, 6, 5), 0.8) << state_name(s);
  }
}

TEST(BallPlacement, APlacementLiesInItsStatesBandRegionAndSpeedClass) {
  const TableConfig t = env_config().sim.table;
  const BallPlacementConfig c = placement_config(t);
  std::mt19937_64 rng(11);
  for (MdpState s : all_states()) {
    const StateInfo& info = state_info(s);
    if (info.set == StateSet::Goal) {
      EXPECT_FALSE(place_ball_for(s, t, c, rng).has_value());
      continue;
    }
    std::string why;
    std::optional<BallPlacement> p = place_ball_for(s, t, c, rng, &why);
    if (!p) {
      // only a goalkeeper region outside its reach may fail, and says why
      EXPECT_CONTAINS(why, "reach") << state_name(s);
      continue;
    }
    const double speed = std::hypot(p->velocity.x, p->velocity.y);
    if (info.set == StateSet::OpponentStart) {
      EXPECT_LE(std::abs(p->position.x - rod_x(t, Team::Opponent, p->opponent_rod)), t.bands.lock_outer);
      EXPECT_EQ(speed, 0.0);
      continue;
    }
    const double dx = p->position.x - rod_x(t, Team::Robot, *info.rod);
    EXPECT_EQ(region_of(t, *info.rod, p->position.y), info.region) << state_name(s);
    if (info.kind == StateKind::Rolling) {
      EXPECT_EQ(band_of(t, dx), Band::None) << "starts outside the band it rolls into";
      EXPECT_LT(p->velocity.x * dx, 0.0) << "towards the rod";
    } else {
      EXPECT_EQ(band_of(t, dx), info.band) << state_name(s);
    }
    EXPECT_EQ(speed_class(t, speed), info.kind == StateKind::LowSpeed || info.kind == StateKind::Rolling
                                         ? SpeedClass::Slow
                                         : SpeedClass::Still)
        << state_name(s);
    EXPECT_EQ(p->start_in.has_value(), info.set == StateSet::KickStart);
  }
}

}  // namespace
}  // namespace kicker
