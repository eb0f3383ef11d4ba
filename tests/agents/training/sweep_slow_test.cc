// The whole sweep (agents/training/sweep.h) with Combined-Dribble against
// Blocked, as `kicker train --sweep` runs it: every pair it does not give
// up ends well learned, every kick and Opponent pair is reachable, and the
// Dribble pairs it gives up are few and each has its reason. About two
// minutes on two threads (label `slow`).
#include "kicker/agents/training/sweep.h"

#include <gtest/gtest.h>

namespace kicker {
namespace {

const std::filesystem::path kConfigs = std::filesystem::path(KICKER_SOURCE_DIR) / "configs";

TEST(SweepSlow, CombinedAgainstBlockedBringsEveryReachablePairToItsThreshold) {
  MdpEnvConfig env = MdpEnvConfig::load(kConfigs / "mdp_env.json");
  env.opponent = "blocked";
  env.dribble = DribbleForm::Combined;
  const AdpConfig adp = AdpConfig::load(kConfigs / "adp.json");
  SweepOptions o;
  o.envs = 8;
  o.threads = 2;
  o.seed = 1;
  Sweep sweep(env, adp, SweepConfig::load(kConfigs / "sweep.json", env.sim.table), o);
  sweep.run();
  const SweepReport r = sweep.report();
  EXPECT_EQ(r.well_learned(), r.reachable());
  for (Module m : {Module::Opponent, Module::KickImmediately, Module::DribbleKick})
    EXPECT_EQ(r.modules[static_cast<int>(m)].unreachable, 0) << module_name(m);
  const SweepReport::ModuleRows& dribble = r.modules[static_cast<int>(Module::Dribble)];
  EXPECT_LE(dribble.unreachable, dribble.rows / 20) << "at most 5 % of the Dribble pairs given up";
  for (const UnreachablePair& u : r.unreachable) EXPECT_FALSE(u.reason.empty());
  EXPECT_LT(r.stats.hours(), SweepConfig::load(kConfigs / "sweep.json", env.sim.table).max_sim_hours)
      << "done before the time limit";
}

}  // namespace
}  // namespace kicker
