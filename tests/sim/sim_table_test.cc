// SimTable: the sensor model, determinism and save/restore, the opponent
// hook.
#include <gtest/gtest.h>

#include <mujoco/mujoco.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "kicker/env/opponents/tracker.h"
#include "kicker/env/sim/sim_table.h"
#include "sim_fixture.h"

namespace kicker {
namespace {

using test::clear_the_field;
using test::figures_up;
using test::quiet_sim_config;
using test::rolling_spin;

RodCommands wiggle(int k, const TableConfig& t) {
  RodCommands c{};
  for (int i = 0; i < kRodsPerTeam; ++i) {
    c[i].slide = t.rods[i].travel * std::sin(0.05 * k + i);
    c[i].angle = 0.8 * std::sin(0.11 * k + 2 * i);
  }
  return c;
}

std::vector<double> trajectory(SimTable& sim, int cycles, int k0 = 0) {
  std::vector<double> out;
  for (int k = k0; k < k0 + cycles; ++k) {
    Observation o = sim.read();
    sim.write(wiggle(k, sim.table()));
    BallState b = sim.ball();
    out.insert(out.end(), {b.position.x, b.position.y, b.velocity.x, o.ball ? o.ball->x : -9.0});
  }
  return out;
}

TEST(SimTable, SameSeedSameTrajectoryBitForBit) {
  SimConfig c = SimConfig::load(KICKER_SOURCE_DIR "/configs/sim.json");
  SimTable a(c), b(c);
  for (SimTable* s : {&a, &b}) {
    s->reset(11);
    s->set_opponent(std::make_shared<Tracker>(s->table()));
    s->reset(11);
    s->place_ball({0.1, 0.05, s->table().ball.radius}, {-0.8, 0.3, 0});
  }
  EXPECT_EQ(trajectory(a, 200), trajectory(b, 200));
}

TEST(SimTable, RestoreContinuesExactlyAsAfterSave) {
  SimTable sim(SimConfig::load(KICKER_SOURCE_DIR "/configs/sim.json"));
  sim.reset(3);
  sim.place_ball({-0.1, 0.1, sim.table().ball.radius}, {-1.0, -0.2, 0});
  trajectory(sim, 40);
  SimState saved = sim.save();
  std::vector<double> first = trajectory(sim, 120, 40);
  sim.restore(saved);
  std::vector<double> again = trajectory(sim, 120, 40);
  EXPECT_EQ(first, again);
}

// n numbers bit for bit
bool same_bits(const mjtNum* a, const mjtNum* b, int n) {
  return std::memcmp(a, b, sizeof(mjtNum) * static_cast<std::size_t>(n)) == 0;
}

// the state SimTable integrates, read without data() (which completes the poses)
std::vector<double> state(const SimTable& s) {
  const BallState b = s.ball();
  std::vector<double> out{s.time(), b.position.x, b.position.y, b.position.z, b.velocity.x, b.velocity.y,
                          b.velocity.z, b.angular_velocity.x, b.angular_velocity.y, b.angular_velocity.z};
  for (Team t : {Team::Robot, Team::Opponent})
    for (const RodState& r : s.rods(t)) out.insert(out.end(), {r.slide, r.angle, r.slide_velocity, r.angle_velocity});
  return out;
}

// SimTable's position stage poses only the geoms its contact pairs in use
// test; stepping with MuJoCo's mj_step must give the same simulation, and
// data() the same poses of everything, bit for bit
TEST(SimTable, StepsAsMjStepBitForBit) {
  SimConfig c = SimConfig::load(KICKER_SOURCE_DIR "/configs/sim.json");
  SimTable live(c), reference(c);
  reference.use_mj_step(true);
  const mjModel* m = live.model();
  // balls thrown at every rod, the robot's goalkeeper last
  for (std::uint64_t seed : {5, 6, 7, 8, 9}) {
    for (SimTable* s : {&live, &reference}) {
      s->set_opponent(std::make_shared<Tracker>(s->table()));
      s->reset(seed);
      const double v = 0.5 * static_cast<double>(seed);
      if (seed == 9)
        s->place_ball({-0.45, 0.0, s->table().ball.radius}, {-0.6, 0.05, 0});
      else
        s->place_ball({0.3, 0.04 * static_cast<double>(seed) - 0.25, s->table().ball.radius}, {-v, 0.4, 0});
    }
    for (int k = 0; k < 300; ++k) {
      for (SimTable* s : {&live, &reference}) {
        s->read();
        s->write(wiggle(k, s->table()));
      }
      ASSERT_EQ(state(live), state(reference)) << "seed " << seed << ", cycle " << k;
      ASSERT_EQ(live.goal(), reference.goal()) << "seed " << seed << ", cycle " << k;
      if (k % 100 != 99) continue;
      const mjData* a = live.data();
      const mjData* b = reference.data();
      EXPECT_TRUE(same_bits(a->qacc_warmstart, b->qacc_warmstart, m->nv));
      EXPECT_TRUE(same_bits(a->geom_xpos, b->geom_xpos, 3 * m->ngeom));
      EXPECT_TRUE(same_bits(a->geom_xmat, b->geom_xmat, 9 * m->ngeom));
      EXPECT_TRUE(same_bits(a->site_xpos, b->site_xpos, 3 * m->nsite));
      EXPECT_TRUE(same_bits(a->cam_xpos, b->cam_xpos, 3 * m->ncam));
    }
  }
  // the runs had slots near figures
  EXPECT_GT(live.step_counts().refined_slots, 0);
  EXPECT_EQ(live.step_counts().steps, reference.step_counts().steps);
}

TEST(SimTable, CameraNoiseHasTheConfiguredSigma) {
  SimConfig c = quiet_sim_config();
  c.camera.noise_sigma = 0.003;
  SimTable sim(c);
  sim.reset(9);
  sim.place_ball({0.0, 0.05, c.table.ball.radius});  // at rest, between rods
  double sum2 = 0;
  int n = 0;
  for (int k = 0; k < 1000; ++k) {
    sim.write(RodCommands{});
    Observation o = sim.read();
    ASSERT_TRUE(o.ball);
    BallState b = sim.ball();
    sum2 += std::pow(o.ball->x - b.position.x, 2) + std::pow(o.ball->y - b.position.y, 2);
    n += 2;
  }
  EXPECT_NEAR(std::sqrt(sum2 / n), 0.003, 0.0003);
}

TEST(SimTable, CameraFramesArriveWithTheConfiguredLatency) {
  SimConfig c = quiet_sim_config();
  c.camera.latency_cycles = 3;
  SimTable sim(c);
  sim.reset(1);
  sim.place_ball({-0.3, 0.3, c.table.ball.radius}, {0.5, 0, 0});
  std::vector<double> truth;
  for (int k = 0; k < 30; ++k) {
    sim.write(RodCommands{});
    truth.push_back(sim.ball().position.x);
    Observation o = sim.read();
    ASSERT_TRUE(o.ball);
    if (k >= 3) {
      EXPECT_DOUBLE_EQ(o.ball->x, truth[k - 3]) << "cycle " << k;
      EXPECT_NEAR(o.time - o.ball_time, 3 * c.control_period, 1e-9);
    }
  }
}

TEST(SimTable, TheCameraSeesABallWhilePartOfItIsOverTheField) {
  SimConfig c = quiet_sim_config();
  c.camera.latency_cycles = 0;
  const double line = 0.5 * c.table.field.length, r = c.table.ball.radius;
  SimTable sim(c);
  sim.reset(1);
  // at rest half in the opponent's goal mouth: seen
  sim.place_ball({line + 0.6 * r, 0.0, r});
  sim.write(RodCommands{});
  EXPECT_TRUE(sim.read().ball.has_value());
  EXPECT_EQ(sim.goal(), GoalEvent::None);
  // wholly behind the line: in the goal, out of the camera's view
  sim.reset(1);
  sim.place_ball({line + 1.2 * r, 0.0, r});
  sim.write(RodCommands{});
  EXPECT_FALSE(sim.read().ball.has_value());
  EXPECT_EQ(sim.goal(), GoalEvent::RobotScored);
}

TEST(SimTable, ABallThatHasScoredIsNotSeenAgainEvenWhenItBouncesBackOut) {
  SimConfig c = quiet_sim_config();
  c.camera.latency_cycles = 0;
  SimTable sim(c);
  sim.reset(1);
  clear_the_field(sim);
  // 3.9 m/s into the middle of the opponent's goal: it hits the back wall
  // and comes back over the field (a traced full-play shot)
  const double r = c.table.ball.radius;
  sim.place_ball({0.5, 0.01, r}, {3.9, 0.3, 0}, rolling_spin(3.9, 0.3, r));
  bool scored = false, back_out = false;
  for (int k = 0; k < 25; ++k) {
    sim.write(figures_up());
    if (sim.goal() == GoalEvent::RobotScored) scored = true;
    if (scored) {
      back_out = back_out || sim.ball().position.x < 0.5 * c.table.field.length;
      EXPECT_FALSE(sim.read().ball.has_value()) << "cycle " << k;
    }
  }
  ASSERT_TRUE(scored);
  EXPECT_TRUE(back_out) << "the simulated ball stayed in the goal: the case is not exercised";
}

TEST(SimTable, DroppedFramesOccurAtTheConfiguredRate) {
  SimConfig c = quiet_sim_config();
  c.camera.drop_probability = 0.1;
  SimTable sim(c);
  sim.reset(4);
  int missing = 0;
  const int n = 2000;
  for (int k = 0; k < n; ++k) {
    sim.write(RodCommands{});
    if (!sim.read().ball) ++missing;
  }
  EXPECT_NEAR(double(missing) / n, 0.1, 0.02);
}

TEST(SimTable, TheRobotNeverSeesTheOpponentRods) {
  SimTable sim(quiet_sim_config());
  EXPECT_FALSE(sim.read().opponent_rods.has_value());
  // while the opponent sees the ball and the robot's rods, mirrored
  sim.place_rod(Team::Robot, RodRole::Attacker, 0.05, 0.3);
  Observation v = sim.opponent_view();
  ASSERT_TRUE(v.opponent_rods && v.ball);
  EXPECT_NEAR((*v.opponent_rods)[3].slide, -0.05, 1e-9);
  EXPECT_NEAR((*v.opponent_rods)[3].angle, -0.3, 1e-9);
}

// the opponent hook: a policy's commands move the opponent's rods in its
// own (mirrored) frame
TEST(SimTable, TheOpponentPolicyDrivesTheOpponentRods) {
  struct SlideLeft final : OpponentPolicy {
    void reset(std::uint64_t) override {}
    void act(const Observation&, RodCommands& c) override {
      for (RodCommand& r : c) r = RodCommand{.slide = 0.05};
    }
  };
  SimTable sim(quiet_sim_config());
  sim.set_opponent(std::make_shared<SlideLeft>());
  for (int k = 0; k < 40; ++k) sim.write(RodCommands{});
  for (const RodState& r : sim.rods(Team::Opponent)) EXPECT_NEAR(r.slide, std::min(0.05, r.slide + 1), 2e-3);
  // default opponent: held still and centred
  SimTable still(quiet_sim_config());
  for (int k = 0; k < 20; ++k) still.write(RodCommands{});
  for (const RodState& r : still.rods(Team::Opponent)) EXPECT_NEAR(r.slide, 0.0, 1e-3);
}

TEST(SimTable, ABallOffTheTableIsOutOfPlay) {
  SimTable sim(quiet_sim_config());
  EXPECT_FALSE(sim.ball_out_of_play());
  sim.place_ball({0.0, 0.0, 0.6});
  EXPECT_TRUE(sim.ball_out_of_play());
}

}  // namespace
}  // namespace kicker
