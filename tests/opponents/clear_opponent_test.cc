// Clear (SPEC §7, thesis §6.3.2): no opponent. Balls rolled through every
// opponent rod never touch an opponent figure: the ball's path is the path
// it takes on a table whose opponent figures are all held turned up from
// the start (figures collide with the ball only, so any touch bends the
// path), and no cycle ends with a MuJoCo contact between the ball and an
// opponent figure.
#include <gtest/gtest.h>

#include <mujoco/mujoco.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "opponent_test_util.h"

namespace kicker {
namespace {
using namespace test;

// the reference: every opponent figure held turned up
struct HeldUp final : OpponentPolicy {
  explicit HeldUp(double angle) : up(angle) {}
  void reset(std::uint64_t) override {}
  void act(const Observation&, RodCommands& c) override {
    for (RodCommand& r : c) {
      r = RodCommand{};
      r.angle = up;
    }
  }
  double up;
};

struct BallRun {
  std::vector<Vec2> path;  // the ball, every cycle
  int contacts = 0;        // cycles ending with a ball-opponent-figure contact
  int crossings = 0;       // opponent rod lines crossed
};

// ball i of a seeded set, rolled from the robot's side through the
// opponent's rods; the opponent's figures start at `opponent_angle`
BallRun roll(std::shared_ptr<OpponentPolicy> opponent, int i, double opponent_angle) {
  SimTable sim(sim_config());
  sim.set_opponent(opponent);
  const mjModel* m = sim.model();
  const int ball = mj_name2id(m, mjOBJ_GEOM, "ball");
  std::set<int> figures;
  for (const char* rod : {"goalkeeper", "defender", "midfield", "attacker"})
    for (int f = 0; f < 5; ++f) {
      int id = mj_name2id(m, mjOBJ_GEOM, ("opponent_" + std::string(rod) + "_figure" + std::to_string(f)).c_str());
      if (id >= 0) figures.insert(id);
    }
  EXPECT_EQ(figures.size(), 11u);
  std::mt19937_64 rng(2024 + static_cast<std::uint64_t>(i));
  const double y = std::uniform_real_distribution<double>(-0.28, 0.28)(rng);
  const double v = std::uniform_real_distribution<double>(0.4, 2.0)(rng);
  const double vy = std::uniform_real_distribution<double>(-0.1, 0.1)(rng);
  const double up = up_angle();
  start_trial(sim, 100 + static_cast<std::uint64_t>(i), up, {-0.45, y}, {}, opponent_angle);
  const RodCommands cmd = robot_rods(up);
  for (int k = 0; k < 10; ++k) sim.write(cmd);  // 0.2 s to turn up
  roll_ball(sim, {-0.45, y}, {v, vy});
  BallRun out;
  Vec2 prev{-0.45, y};
  for (int k = 0; k < 175; ++k) {
    sim.write(cmd);
    const BallState b = sim.ball();
    const Vec2 p{b.position.x, b.position.y};
    out.path.push_back(p);
    for (int r = 0; r < kRodsPerTeam; ++r) {
      const double x = rod_x(sim.table(), Team::Opponent, static_cast<RodRole>(r));
      if ((prev.x - x) * (p.x - x) < 0) ++out.crossings;
    }
    prev = p;
    const mjData* d = sim.data();
    for (int c = 0; c < d->ncon; ++c) {
      const int g1 = d->contact[c].geom1, g2 = d->contact[c].geom2;
      if ((g1 == ball && figures.count(g2)) || (g2 == ball && figures.count(g1))) ++out.contacts;
    }
  }
  return out;
}

double deviation(const BallRun& a, const BallRun& b) {
  double worst = 0;
  for (std::size_t k = 0; k < a.path.size() && k < b.path.size(); ++k)
    worst = std::max(worst, std::hypot(a.path[k].x - b.path[k].x, a.path[k].y - b.path[k].y));
  return worst;
}

constexpr int kBalls = 16;

TEST(ClearOpponent, NeverTouchesTheBall) {
  int crossings = 0, contacts = 0, bent = 0;
  double worst = 0;
  for (int i = 0; i < kBalls; ++i) {
    // Clear's figures start hanging: the policy must turn them up
    const BallRun clear = roll(std::shared_ptr<OpponentPolicy>(make_opponent("clear", config_dir())), i, 0.0);
    const BallRun free = roll(std::make_shared<HeldUp>(up_angle()), i, up_angle());
    const double d = deviation(clear, free);
    worst = std::max(worst, d);
    bent += d > 1e-3;
    crossings += clear.crossings;
    contacts += clear.contacts;
  }
  std::printf("clear: %d balls crossed opponent rod lines %d times; %d contacts; %d paths bent "
              "(largest deviation from the free path %.2g m)\n",
              kBalls, crossings, contacts, bent, worst);
  EXPECT_GE(crossings, 4 * kBalls);  // every ball passed every opponent rod
  EXPECT_EQ(contacts, 0);
  EXPECT_EQ(bent, 0);
}

TEST(ClearOpponent, TheSameTestCatchesFiguresInTheWay) {
  // the detector works: hanging, centred figures (HoldCentered) bend paths
  int bent = 0;
  for (int i = 0; i < kBalls; ++i) {
    const BallRun held = roll(std::make_shared<HoldCentered>(), i, 0.0);
    const BallRun free = roll(std::make_shared<HeldUp>(up_angle()), i, up_angle());
    bent += deviation(held, free) > 1e-3 || held.contacts > 0;
  }
  std::printf("hold-centered: %d of %d paths bent\n", bent, kBalls);
  EXPECT_GE(bent, kBalls / 2);
}

TEST(ClearOpponent, KeepsEveryFigureTurnedUp) {
  SimTable sim(sim_config());
  std::shared_ptr<ScriptedOpponent> o = make_scripted_opponent("clear", config_dir());
  sim.set_opponent(o);
  const double up = up_angle();
  start_trial(sim, 9, up, {0.1, 0.0}, {0.5, 0.2}, 0.0);
  const RodCommands cmd = robot_rods(up);
  for (int k = 0; k < 100; ++k) {
    sim.write(cmd);
    for (int r = 0; r < kRodsPerTeam; ++r) EXPECT_EQ(o->choices()[r].play, Play::Clear);
  }
  for (const RodState& r : sim.rods(Team::Opponent))
    EXPECT_NEAR(std::remainder(r.angle - up, 2 * M_PI), 0.0, 0.1);
}

}  // namespace
}  // namespace kicker
