#include <gtest/gtest.h>
#include <cstdio>
#include <cmath>
#include <random>
#include "opponent_test_util.h"
#include "kicker/env/actions/rod_motion.h"

namespace kicker {
namespace {
using namespace test;

// a swing through the ball from `from` to `to` after a safe turn to `from`
class Swing final : public AtomicAction {
 public:
  Swing(RodRole r, const ActionConfig& c, double from, double to, double speed, double torque)
      : AtomicAction(r), c_(c), from_(from), to_(to), speed_(speed), torque_(torque) {}
  const char* name() const override { return "Swing"; }
  ActionStatus tick(const WorldModel& w, RodCommands& cmds) override {
    RodCommand& c = cmds[static_cast<int>(rod())];
    const double y = w.ball().y;
    const int f = figure_for(w.table(), rod(), y, w.figure(rod()));
    if (!ready_) {
      c = RodCommand{};
      ready_ = turn_.tick(w, c_, rod(), f, y, from_, c);
      return ActionStatus::Running;
    }
    c = RodCommand{};
    c.slide = slide_to(w, rod(), f, y);
    c.angle = to_;
    c.angle_speed = speed_;
    c.torque_limit = torque_;
    return ActionStatus::Running;
  }
 private:
  const ActionConfig& c_;
  double from_, to_, speed_, torque_;
  bool ready_ = false;
  SafeTurn turn_;
};

struct Forced final : OpponentPolicy {
  Forced(const TableConfig& t, const WorldModelConfig& wc) : w(t, wc) {}
  void reset(std::uint64_t) override { w.reset(); }
  void act(const Observation& v, RodCommands& c) override {
    w.update(v);
    for (int r = 0; r < 4; ++r) { if (r == rod) continue; c[r] = RodCommand{}; c[r].angle = 1.5708; }
    if (a && k++ > 5) a->tick(w, c); else { c[rod] = RodCommand{}; }
  }
  WorldModel w;
  AtomicAction* a = nullptr;
  int rod = 1, k = 0;
};

TEST(Scratch, NegativeBand) {
  SimConfig sc = sim_config();
  SimTable sim(sc);
  const ActionConfig ac = ActionConfig::load(config_dir() / "actions.json");
  auto f = std::make_shared<Forced>(sc.table, WorldModelConfig::load(config_dir() / "world.json"));
  sim.set_opponent(f);
  for (int rod : {0, 1, 3}) {
    const double ox = rod_x(sc.table, Team::Opponent, static_cast<RodRole>(rod));
    for (int mode = 0; mode < 3; ++mode) {
      for (double dxo : {-0.025, -0.03, -0.035, -0.04, -0.044}) {
        int ok = 0; double vsum = 0;
        for (double yo : {-0.05, 0.0, 0.03}) {
          Swing fwd(static_cast<RodRole>(rod), ac, -1.2, 1.2, 100, 3.0);
          Swing fwds(static_cast<RodRole>(rod), ac, -1.2, 1.2, 12, 0.6);
          Swing back(static_cast<RodRole>(rod), ac, 0.4, -1.2, 12, 0.6);
          f->rod = rod; f->k = 0;
          f->a = mode == 0 ? static_cast<AtomicAction*>(&fwd) : mode == 1 ? static_cast<AtomicAction*>(&fwds) : static_cast<AtomicAction*>(&back);
          start_trial(sim, 5, 1.5708, {ox - dxo, -yo});
          for (int i = 0; i < 4; ++i) sim.place_rod(Team::Opponent, static_cast<RodRole>(i), 0.0, i == rod ? 0.0 : 1.5708);
          RodCommands cmd = robot_rods(1.5708);
          double v = 0;
          for (int k = 0; k < 75; ++k) { sim.write(cmd); BallState b = sim.ball(); v = std::max(v, std::hypot(b.velocity.x, b.velocity.y)); }
          BallState b = sim.ball();
          double dx_end = -b.position.x - (-ox);
          if (v > 0.3 && std::abs(dx_end) > 0.045) ++ok;
          vsum += v;
        }
        std::printf("rod %d mode %s dx %.3f ok %d/3 mean v %.2f\n", rod, mode == 0 ? "fwd-fast" : mode == 1 ? "fwd-slow" : "back-tap", dxo, ok, vsum / 3);
      }
    }
  }
}

}  // namespace
}  // namespace kicker
