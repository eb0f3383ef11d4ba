// Runner: the 50 Hz loop with the real drive master over CAN to emulated
// drives: it boots and enables them, plays (decisions, transitions, the
// log), reacts to a Player that fails, and stops the rods at the end.
#include "kicker/hardware/runner/runner.h"

#include <atomic>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>

#include "kicker/agents/adp/table_file.h"

#include <gtest/gtest.h>

#include "runner_rig.h"

namespace kicker {
namespace {

using test::RunnerRig;

TEST(Runner, BootsAndEnablesTheDrivesThenPlays) {
  RunnerRig rig;
  rig.boot();
  EXPECT_LT(rig.runner->stats().boot_cycles, 100);
  for (const auto& d : rig.drives) EXPECT_EQ(d->state(), cia402::State::OperationEnabled);
  // a still ball in front of the attacker: the Player decides and acts
  rig.camera.ball = {0.2, 0.05};
  for (int k = 0; k < 250; ++k) rig.step();
  EXPECT_GT(rig.runner->stats().decisions, 0);
  EXPECT_EQ(rig.runner->stats().player_errors, 0);
  EXPECT_EQ(rig.runner->supervisor().state(), SafetyState::Active);
}

TEST(Runner, AFailingPlayerHoldsTheRodsThenQuickStops) {
  struct Throwing final : Selector {
    MdpAction choose(MdpState, const ActionMask&) override { throw std::runtime_error("selector crashed"); }
  };
  RunnerRig rig;
  Throwing throwing;
  Runner runner(rig.config, rig.model, *rig.master, rig.camera, rig.clock, throwing);
  rig.runner.reset();  // the rig's own runner is not used
  runner.start();
  for (int k = 0; k < rig.config.boot_cycles && !runner.playing(); ++k) {
    runner.cycle();
    rig.between();
  }
  ASSERT_TRUE(runner.playing());
  rig.camera.ball = {0.2, 0.05};  // a still ball: a decision point comes, the selector throws
  bool held = false;
  for (int k = 0; k < 300 && runner.supervisor().state() != SafetyState::QuickStop; ++k) {
    runner.cycle();
    rig.between();
    held = held || runner.supervisor().state() == SafetyState::Holding;
  }
  EXPECT_TRUE(held);
  EXPECT_EQ(runner.supervisor().state(), SafetyState::QuickStop);
  EXPECT_EQ(runner.supervisor().last_cause(), SafetyCause::CommandTimeout);
  EXPECT_GT(runner.stats().player_errors, 0);
}

TEST(Runner, LogsDecisionsTransitionsAndSafetyEvents) {
  const std::filesystem::path p = std::filesystem::temp_directory_path() / "kicker_runner_test.jsonl";
  std::filesystem::remove(p);
  {
    RunnerRig rig;
    RunLog log(p);
    rig.runner = std::make_unique<Runner>(rig.config, rig.model, *rig.master, rig.camera, rig.clock, rig.selector,
                                          nullptr, &log);
    rig.boot();
    rig.camera.ball = {0.2, 0.05};
    for (int k = 0; k < 250; ++k) rig.step();
    rig.camera.frames_on = false;
    for (int k = 0; k < 10; ++k) rig.step();
    rig.runner->stop_rods(50, [&] { rig.between(); });
  }
  std::ifstream in(p);
  std::map<std::string, int> types;
  for (std::string line; std::getline(in, line);) ++types[nlohmann::json::parse(line)["type"].get<std::string>()];
  EXPECT_EQ(types["start"], 1);
  EXPECT_EQ(types["playing"], 1);
  EXPECT_GT(types["decision"], 0);
  EXPECT_GT(types["obs"], 200);
  EXPECT_GE(types["safety"], 1);  // the camera stall
  EXPECT_EQ(types["stopped"], 1);
}

TEST(Runner, StopRodsQuickStopsAndDisablesTheDrives) {
  RunnerRig rig;
  rig.boot();
  rig.runner->stop_rods(50, [&] { rig.between(); });
  EXPECT_FALSE(rig.runner->playing());
  for (const auto& d : rig.drives) EXPECT_EQ(d->state(), cia402::State::SwitchOnDisabled);
}

std::atomic<bool> g_stop{false};
void on_signal(int) { g_stop = true; }

// what `kicker run --learn dynamic` does on Ctrl-C: the loop ends at the
// signal, the rods are stopped, the learned table is saved and loads back
// with the counts it learned
TEST(Runner, ASignalStopsALearningRunWhoseTableIsSavedWithWhatItLearned) {
  TableData data = load_table(KICKER_SOURCE_DIR "/assets/tables/blocked_combined_30h.table");
  RunnerRig rig;
  AdpConfig adp = data.config;
  adp.weighting = Weighting::Dynamic;
  AdpAgent agent(rig.model, adp, data.rewards, 3);
  data.apply_to(agent);
  agent.iterate_offline();
  agent.set_learning(true);
  std::int64_t before = 0;
  for (const TableData::Count& c : data.counts) before += c.n;
  rig.runner = std::make_unique<Runner>(rig.config, rig.model, *rig.master, rig.camera, rig.clock, agent, &agent);
  rig.boot();

  g_stop = false;
  std::signal(SIGINT, on_signal);
  int cycles = 0;
  rig.runner->run(g_stop, -1, [&] {
    rig.between();
    // the ball rolls up and down the table, past every rod (it does not feel the kicks)
    rig.camera.ball = {0.55 * std::sin(0.02 * cycles), 0.12 * std::cos(0.013 * cycles)};
    if (++cycles == 400) std::raise(SIGINT);
  });
  std::signal(SIGINT, SIG_DFL);
  EXPECT_EQ(cycles, 400);  // the loop ended at the signal
  rig.runner->stop_rods(50, [&] { rig.between(); });
  for (const auto& d : rig.drives) EXPECT_EQ(d->state(), cia402::State::SwitchOnDisabled);

  const std::filesystem::path p = std::filesystem::temp_directory_path() / "kicker_runner_learned.table";
  save_table(p, TableData::from_agent(agent, data.player, data.info), &agent);
  const TableData saved = load_table(p);
  std::int64_t after = 0;
  for (const TableData::Count& c : saved.counts) after += c.n;
  EXPECT_GT(rig.runner->stats().transitions, 0);
  EXPECT_GT(after, before);
  std::filesystem::remove(p);
}

}  // namespace
}  // namespace kicker
