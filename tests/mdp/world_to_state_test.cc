// From what the robot senses to the MDP state: for every one of the 149
// states, a ball placed (and moving) as that state describes, seen through
// the camera model's 3 mm noise, with the robot's own rods from encoders,
// goes through WorldModel and the classifier and comes out as that state,
// steadily (no flicker).
#include <gtest/gtest.h>

#include "../world/world_test_util.h"

#include <cmath>
#include <random>
#include <string>

#include "kicker/env/mdp/mdp_state.h"
#include "kicker/env/mdp/state_classifier.h"
#include "kicker/env/world/geometry.h"
#include "kicker/env/world/world_model.h"

namespace kicker {
namespace {

using test::config_path;

// the y a state's region is tested at: its centre, or for the goalkeeper
// (whose figure reaches ±travel) just inside its region and reach
double region_y(const TableConfig& t, RodRole rod, Region r) {
  double y = (static_cast<int>(r) - 2) * t.regions.width;
  if (rod == RodRole::Goalkeeper && r != Region::Middle)
    y = (y > 0 ? 1 : -1) * (0.5 * t.regions.width + 0.012);
  return y;
}

double band_dx(const TableConfig& t, Band b) {
  const double mid = 0.5 * (t.bands.kickable + t.bands.lock_outer);
  return b == Band::PositiveLock ? mid : b == Band::NegativeLock ? -mid : 0.0;
}

class WorldToState : public ::testing::TestWithParam<int> {};

TEST_P(WorldToState, ABallPlacedAsTheStateDescribesIsClassifiedAsThatState) {
  const MdpState state{GetParam()};
  const StateInfo& info = state_info(state);
  TableConfig t = TableConfig::load(config_path("table.json"));
  WorldModel world(t, WorldModelConfig::load(config_path("world.json")));
  std::mt19937 rng(static_cast<unsigned>(1000 + state.id));
  std::normal_distribution<double> noise(0.0, 0.003);

  // where the ball is and how it moves; the robot's rods
  Vec2 p{0, 0}, v{0, 0};
  RodStates rods{};
  for (RodState& r : rods) r.angle = 1.2;  // figures raised out of the way
  if (info.set == StateSet::Goal) {
    p = {(info.kind == StateKind::OpponentGoal ? 1 : -1) * (0.5 * t.field.length + t.ball.radius + 0.03), 0.0};
  } else if (info.set == StateSet::OpponentStart) {
    p = {rod_x(t, Team::Opponent, *info.rod), 0.05};
  } else {
    const RodRole rod = *info.rod;
    Band band = info.band == Band::None ? Band::Kickable : info.band;
    double y = region_y(t, rod, *info.region);
    p = {rod_x(t, Team::Robot, rod) + band_dx(t, band), y};
    if (info.speed == SpeedClass::Slow) {
      // rolling slowly along the rod, inside the region: outwards from
      // the goalkeeper's near-boundary point, else through the centre
      // (slower there: the goalkeeper reaches only ±(travel + reach margin))
      bool outwards = rod == RodRole::Goalkeeper && *info.region != Region::Middle;
      v = {0.0, outwards ? (y < 0 ? -0.045 : 0.045) : 0.1};
      if (outwards) p.y -= (y < 0 ? -0.005 : 0.005);
      else p.y -= 0.04;
    }
    RodState& r = rods[static_cast<int>(rod)];
    int f = figure_for(t, rod, y, -1);
    r.slide = slide_for(t, rod, f, y);
    r.angle = info.locked ? (band == Band::PositiveLock ? 0.8 : -0.8) : 0.0;
  }

  // settle, then count the cycles classified as the state
  const StateSet set = info.set;
  int hits = 0, changes = 0, cycles = 40;
  std::optional<MdpState> last;
  double time = 0;
  for (int k = 0; k < 30 + cycles; ++k) {
    time += 0.02;
    Observation o;
    o.time = time;
    o.ball_time = time - 0.02;
    Vec2 at{p.x + v.x * o.ball_time, p.y + v.y * (o.ball_time - 0.6)};
    o.ball = Vec2{at.x + noise(rng), at.y + noise(rng)};
    o.rods = rods;
    world.update(o);
    if (k < 30) continue;
    std::optional<MdpState> got = classify(world.situation(), set);
    hits += got == state;
    if (k > 30 && got != last) ++changes;
    last = got;
  }
  EXPECT_GE(hits, cycles - 2) << state_name(state) << ": classified so in " << hits << " of " << cycles;
  EXPECT_LE(changes, 2) << state_name(state) << " flickered";
}

INSTANTIATE_TEST_SUITE_P(AllStates, WorldToState, ::testing::Range(0, kNumMdpStates),
                         [](const ::testing::TestParamInfo<int>& i) {
                           return std::string(state_name(MdpState{i.param}));
                         });

}  // namespace
}  // namespace kicker
