// The adaptive step schedule plays the same table as fine steps everywhere
// (0.25 ms), and free and partial steps (the ball and the rods stepped
// apart while no figure can reach the ball; the ball with the rods whose
// figures can, the other rods apart) the same as steps of the whole model:
// every action game on the defender and the attacker, the ball's height and
// the goals in full play agree within their statistical noise. So does the
// fastest table, configs/overlays/fast.json (partial steps, rest steps, the
// conjugate-gradient solver for the ball alone and rods at their travel
// limits in worlds of their own).
#include <gtest/gtest.h>

#include <cmath>
#include <optional>

#include "kicker/agents/training/fidelity.h"
#include "kicker/env/world/config_overlay.h"
#include "../../world/world_test_util.h"

namespace kicker {
namespace {

struct Shortcuts {
  bool free_steps = true, partial_steps = true;
};

// `s` the shortcuts, or (nullopt) as the configs and active overlays have them
FidelityReport measure(TableConfig::Schedule schedule, std::optional<Shortcuts> s = Shortcuts{}) {
  FidelityInputs in{MdpEnvConfig::load(test::config_path("mdp_env.json")),
                    GameConfig::load(test::config_path("games.json")), AdpConfig::load(test::config_path("adp.json")),
                    FidelityConfig::load(test::config_path("fidelity.json"))};
  in.env.sim.table.physics.schedule = schedule;
  if (s) {
    in.env.sim.table.physics.free_steps = s->free_steps;
    in.env.sim.table.physics.partial_steps = s->partial_steps;
  }
  FidelityOptions o;
  o.rods = {RodRole::Defender, RodRole::Attacker};
  o.trials = 60;
  o.seed = 21;
  // the cycles above 3 cm come in excursions of several cycles, so their
  // count varies more than a Poisson count of cycles would: six minutes
  // gave 35 against 9 cycles on seed 21, thirty 134 against 100
  o.minutes = 30;
  o.goals = 1;
  return run_fidelity(in, o);
}

// two rates of n1 and n2 trials agree: within 3 standard errors of their
// pooled rate (a two-proportion test), plus one trial's worth
bool agree(int s1, int n1, int s2, int n2) {
  if (n1 == 0 || n2 == 0) return n1 == n2;
  const double p = double(s1 + s2) / (n1 + n2);
  const double se = std::sqrt(p * (1 - p) * (1.0 / n1 + 1.0 / n2));
  return std::abs(double(s1) / n1 - double(s2) / n2) <= 3 * se + 1.0 / std::min(n1, n2);
}

// the games, the ball's height and the goals of `a` and `b` agree
void expect_same_play(const FidelityReport& a, const FidelityReport& b, const char* na, const char* nb) {
  ASSERT_EQ(a.games.size(), b.games.size());
  for (std::size_t i = 0; i < a.games.size(); ++i) {
    const GameResult& x = a.games[i];
    const GameResult& y = b.games[i];
    const std::string name = std::string(rod_role_name(x.options.rod)) + " " + game_name(x.options.kind);
    std::printf("%-26s %s %3d/%-3d %s %3d/%-3d\n", name.c_str(), na, x.successes, x.trials, nb, y.successes,
                y.trials);
    EXPECT_TRUE(agree(x.successes, x.trials, y.successes, y.trials))
        << name << ": " << na << " " << x.successes << "/" << x.trials << ", " << nb << " " << y.successes << "/"
        << y.trials;
  }
  const BallHeightStats& ha = a.height;
  const BallHeightStats& hb = b.height;
  std::printf("ball above 3 cm: %s %.2f %%, %s %.2f %%; flights/min %.2f vs %.2f; max %.3f vs %.3f m\n", na,
              100 * ha.low_fraction(), nb, 100 * hb.low_fraction(), ha.flights_per_minute(), hb.flights_per_minute(),
              ha.max_height, hb.max_height);
  std::printf("goals in full play: %s %lld : %lld, %s %lld : %lld\n", na, static_cast<long long>(ha.play.goals_for),
              static_cast<long long>(ha.play.goals_against), nb, static_cast<long long>(hb.play.goals_for),
              static_cast<long long>(hb.play.goals_against));
  // counts of rare events over thirty minutes: Poisson noise, 3 sigma
  auto poisson_agree = [](double x, double y) { return std::abs(x - y) <= 3 * std::sqrt(x + y) + 2; };
  auto d = [](std::int64_t n) { return static_cast<double>(n); };
  EXPECT_TRUE(poisson_agree(d(ha.cycles_above_low), d(hb.cycles_above_low) * d(ha.cycles) / d(hb.cycles)));
  EXPECT_TRUE(poisson_agree(d(ha.flights), d(hb.flights)));
  EXPECT_TRUE(poisson_agree(d(ha.high_or_out), d(hb.high_or_out)));
  EXPECT_TRUE(poisson_agree(d(ha.play.goals_for), d(hb.play.goals_for)));
  EXPECT_TRUE(poisson_agree(d(ha.play.goals_against), d(hb.play.goals_against)));
}

TEST(StepScheduleSlow, AdaptiveStepsPlayTheGamesAndTheBallHeightOfFineSteps) {
  expect_same_play(measure(TableConfig::Schedule::Adaptive), measure(TableConfig::Schedule::Fine), "adaptive",
                   "fine");
}

TEST(StepScheduleSlow, FreeAndPartialStepsPlayTheGamesTheBallHeightAndTheGoalsOfWholeModelSteps) {
  expect_same_play(measure(TableConfig::Schedule::Adaptive, Shortcuts{true, true}),
                   measure(TableConfig::Schedule::Adaptive, Shortcuts{false, false}), "free+partial", "whole");
}

TEST(StepScheduleSlow, TheFastOverlayPlaysTheGamesTheBallHeightAndTheGoalsOfWholeModelSteps) {
  FidelityReport fast;
  {
    const ScopedOverlays overlays({ConfigOverlay::load(test::config_path("overlays/fast.json"))});
    const TableConfig::Physics ph = MdpEnvConfig::load(test::config_path("mdp_env.json")).sim.table.physics;
    ASSERT_TRUE(ph.free_steps && ph.partial_steps && ph.rest_steps && ph.limit_worlds);
    ASSERT_EQ(ph.free_solver, TableConfig::Physics::Solver::CG);
    fast = measure(TableConfig::Schedule::Adaptive, std::nullopt);
  }
  expect_same_play(fast, measure(TableConfig::Schedule::Adaptive, Shortcuts{false, false}), "fast", "whole");
}

}  // namespace
}  // namespace kicker
