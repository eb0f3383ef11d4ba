// The sweep (agents/training/sweep.h): at a decision it takes the
// least-counted applicable action (ties: the lowest id); its table depends
// on the seed and the number of envs, not on the threads; pairs it cannot
// bring to N_e are listed with a reason; and its table is where the
// Trainer goes on from.
#include "kicker/agents/training/sweep.h"

#include <gtest/gtest.h>

#include "../../world/world_test_util.h"

#include "kicker/agents/training/trainer.h"

namespace kicker {
namespace {

const std::filesystem::path kConfigs = std::filesystem::path(KICKER_SOURCE_DIR) / "configs";

MdpEnvConfig env_config(DribbleForm form = DribbleForm::Combined) {
  MdpEnvConfig c = MdpEnvConfig::load(kConfigs / "mdp_env.json");
  c.opponent = "blocked";
  c.dribble = form;
  return c;
}

AdpConfig adp() { return AdpConfig::load(kConfigs / "adp.json"); }

// the sweep cut short after `hours` of simulated play
SweepConfig short_sweep(const MdpEnvConfig& env, double hours) {
  SweepConfig c = SweepConfig::load(kConfigs / "sweep.json", env.sim.table);
  c.max_sim_hours = hours;
  return c;
}

TEST(Sweep, ChoosesTheLeastCountedApplicableActionAndTheLowestIdAmongEquals) {
  MdpModel model(DribbleForm::Combined);
  TransitionTable table(model, adp());
  const MdpState s = *region_state(StateKind::Rolling, RodRole::Defender, Region::Middle);
  const MdpAction kick = to_action(BasicAction::KickFastForward), wait = to_action(BasicAction::DoNothing);
  ASSERT_LT(kick, wait);
  const ActionMask mask = model.mask(s);
  EXPECT_EQ(least_counted(table, s, mask), kick) << "both uncounted: the lower id";
  table.add(s, kick, kOpponentGoal);
  EXPECT_EQ(least_counted(table, s, mask), wait);
  table.add(s, wait, kOwnGoal);
  table.add(s, wait, kOwnGoal);
  EXPECT_EQ(least_counted(table, s, mask), kick);
  // rows `open` excludes are chosen only when no open row applies
  std::vector<std::uint8_t> open(static_cast<std::size_t>(model.num_rows()), 1);
  open[static_cast<std::size_t>(*model.row(s, kick))] = 0;
  EXPECT_EQ(least_counted(table, s, mask, open), wait);
  open[static_cast<std::size_t>(*model.row(s, wait))] = 0;
  EXPECT_EQ(least_counted(table, s, mask, open), kick);
}

TEST(Sweep, ChoosesOnlyActionsTheMaskAllows) {
  MdpModel model(DribbleForm::Combined);
  TransitionTable table(model, adp());
  const MdpState s = *region_state(StateKind::Still, RodRole::Midfield, Region::Left0);
  std::vector<std::uint64_t> words(model.mask(s).words().begin(), model.mask(s).words().end());
  words[0] &= ~(std::uint64_t{1} << static_cast<int>(BasicAction::KickFastForward));
  const ActionMask mask(words, model.num_actions());
  EXPECT_EQ(least_counted(table, s, mask), to_action(BasicAction::KickFastLeft));
}

TEST(Sweep, OnASmallBudgetTheTableIsTheSameWithOneThreadOrTwo) {
  const MdpEnvConfig env = env_config();
  const SweepConfig c = short_sweep(env, 0.01);
  // each sweep kept: its table refers to the sweep's model
  auto run = [&](int threads) {
    SweepOptions o;
    o.envs = 3;
    o.threads = threads;
    o.seed = 5;
    auto sweep = std::make_unique<Sweep>(env, adp(), c, o);
    sweep->run();
    return sweep;
  };
  const std::unique_ptr<Sweep> sweep_one = run(1), sweep_two = run(2);
  const TransitionTable &one = sweep_one->agent().table(), &two = sweep_two->agent().table();
  const SweepReport &report_one = sweep_one->report(), &report_two = sweep_two->report();
  EXPECT_TRUE(one.same_data(two));
  EXPECT_EQ(report_one.placements, report_two.placements);
  EXPECT_EQ(report_one.decisions, report_two.decisions);
  EXPECT_GT(report_one.stats.total_transitions(), 0);
  EXPECT_EQ(report_one.stats.total_transitions(), one.module_total(Module::Opponent) +
                                                      one.module_total(Module::KickImmediately) +
                                                      one.module_total(Module::DribbleKick) +
                                                      one.module_total(Module::Dribble))
      << "every transition the Player emitted is counted";
}

TEST(Sweep, PairsItCannotReachAreListedWithTheirReason) {
  const MdpEnvConfig env = env_config();
  SweepConfig c = short_sweep(env, 0.005);
  // so wide a margin that the goalkeeper's outer regions lie outside its reach
  c.placement.y_margin = 0.05;
  SweepOptions o;
  o.envs = 2;
  o.threads = 2;
  Sweep sweep(env, adp(), c, o);
  sweep.run();
  const SweepReport r = sweep.report();
  ASSERT_FALSE(r.unreachable.empty());
  const MdpState goalkeeper_left = *region_state(StateKind::PositiveLock, RodRole::Goalkeeper, Region::Left0);
  int listed = 0;
  for (const UnreachablePair& u : r.unreachable) {
    EXPECT_FALSE(u.reason.empty());
    if (u.state == goalkeeper_left) {
      ++listed;
      EXPECT_CONTAINS(u.reason, "no placement");
      EXPECT_CONTAINS(u.reason, "reach");
    }
  }
  EXPECT_EQ(listed, static_cast<int>(sweep.model().actions(goalkeeper_left).size()));
  // the time limit cut the rest short, and says so
  int unreachable = 0;
  for (const SweepReport::ModuleRows& m : r.modules) unreachable += m.unreachable;
  EXPECT_EQ(unreachable, static_cast<int>(r.unreachable.size()));
  EXPECT_EQ(r.reachable() + unreachable, sweep.model().num_rows());
  // and the table's [info] lists them
  const TableData t = sweep.table(TrainOptions{});
  const std::string key = "sweep.unreachable." + std::string(state_name(goalkeeper_left)) + "." +
                          std::string(sweep.model().action_name(sweep.model().actions(goalkeeper_left)[0]));
  ASSERT_TRUE(t.info.count(key)) << key;
  EXPECT_CONTAINS(t.info.at(key), "reach");
}

TEST(Sweep, TheTrainerGoesOnFromTheSweepsCountsAndKeepsItsReport) {
  const MdpEnvConfig env = env_config();
  SweepOptions so;
  so.envs = 2;
  Sweep sweep(env, adp(), short_sweep(env, 0.005), so);
  sweep.run();
  TrainOptions to;
  to.envs = 2;
  to.round_seconds = 5;
  to.sim_hours = 2.0 * 5 / 3600;  // one round
  const TableData swept = sweep.table(to);
  Trainer trainer(env, adp(), to);
  trainer.resume(swept);
  EXPECT_TRUE(trainer.agent().table().same_data(sweep.agent().table()));
  EXPECT_EQ(trainer.stats().total_transitions(), 0) << "the Trainer's budget is on top of the sweep";
  trainer.run();
  EXPECT_EQ(trainer.rounds(), 1);
  const TableData after = trainer.table();
  EXPECT_EQ(after.info.at("sweep.complete"), "1");
  EXPECT_EQ(after.info.at("sweep.placements"), swept.info.at("sweep.placements"));
  EXPECT_GE(trainer.agent().table().module_total(Module::Opponent),
            sweep.agent().table().module_total(Module::Opponent));
}

}  // namespace
}  // namespace kicker
