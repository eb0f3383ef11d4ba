// The hardware runner, unchanged, playing through the virtual table,
// and the same table played in MdpEnv, for the end-to-end tests: a
// pretrained table (its converged policy, no learning) against the Blocked
// opponent; the runner calibrates the camera from rendered frames, boots
// the drives over CAN and plays from frames and CAN frames only.
#pragma once

#include <cmath>
#include <string>

#include "kicker/agents/adp/table_file.h"
#include "kicker/env/gym/mdp_env.h"
#include "kicker/hardware/camera/ball_locator.h"
#include "kicker/hardware/runner/runner.h"
#include "kicker/hardware/virtual_table/virtual_table.h"

namespace kicker::test {

inline const char* pretrained_table() { return KICKER_SOURCE_DIR "/assets/tables/blocked_combined_30h.table"; }

struct RunnerGame {
  RunnerStats runner;
  VirtualTableStats table;
  SafetyCause worst = SafetyCause::None;  // a hard fault seen during play, if any
  long cycles_in_play = 0, cycles_ball_seen = 0;  // the ball on the table / located in that cycle's frame
  double calibration_rms = 0;
};

inline bool hard(SafetyState s) { return s == SafetyState::QuickStop || s == SafetyState::Disabled; }

inline RunnerGame play_runner_game(double seconds, std::uint64_t seed, const std::string& opponent = "blocked") {
  const std::string hw = KICKER_SOURCE_DIR "/configs/hardware.json";
  RunnerConfig config = RunnerConfig::load(hw);
  VirtualTableConfig vt = VirtualTableConfig::load(hw);
  vt.env.opponent = opponent;
  config.camera_latency = vt.env.sim.camera.latency_cycles * config.period;

  TableData data = load_table(pretrained_table());
  MdpModel model(data.form);
  AdpAgent agent(model, data.config, data.rewards, seed);
  data.apply_to(agent);
  agent.iterate_offline();
  agent.set_learning(false);
  config.player = data.player;

  ManualClock clock;
  InProcessBus bus(clock);
  VirtualTable table(vt, bus, clock);
  table.reset(seed);
  RunnerGame g;
  Calibration cal = table.calibrate();
  g.calibration_rms = cal.rms;
  std::unique_ptr<CanTransport> port = bus.attach("master");
  DriveMaster master(config.drives, *port);
  BallLocator locator(config.camera.detector, cal);
  PolledBallSensor sensor(table.camera(), locator, clock);
  Runner runner(config, model, master, sensor, clock, agent, &agent);
  runner.start();
  std::atomic<bool> stop{false};
  runner.run(stop, seconds, [&] {
    table.advance();
    if (!runner.playing()) return;
    if (hard(runner.supervisor().state())) g.worst = runner.supervisor().last_cause();
    const BallState b = table.sim().ball();
    if (b.position.z < 0.1 && table.stats().serves > 0) {
      ++g.cycles_in_play;
      if (runner.body().camera().ball) ++g.cycles_ball_seen;
    }
  });
  g.runner = runner.stats();
  g.table = table.stats();
  return g;
}

// the same table in MdpEnv against the same opponent, over `games`
// episodes: goals (MdpEnv ends an episode on a goal the simulation
// confirms), the perceived goals it overruled, decisions, kicks, and the
// simulated seconds they took
struct MdpGame {
  int goals_for = 0, goals_against = 0;
  int overruled = 0;
  long decisions = 0, kicks = 0;
  double seconds = 0;
};

inline MdpGame play_mdp_games(int games, std::uint64_t seed, const std::string& opponent = "blocked") {
  MdpEnvConfig env = MdpEnvConfig::load(KICKER_SOURCE_DIR "/configs/mdp_env.json");
  env.opponent = opponent;
  TableData data = load_table(pretrained_table());
  env.dribble = data.form;
  env.player = data.player;
  MdpModel model(data.form);
  AdpAgent agent(model, data.config, data.rewards, seed);
  data.apply_to(agent);
  agent.iterate_offline();
  agent.set_learning(false);
  MdpEnv e(env);
  MdpGame m;
  for (int g = 0; g < games; ++g) {
    auto [s, info] = e.reset(seed * 1000 + static_cast<std::uint64_t>(g));
    for (;;) {
      MdpStepResult r = e.step(agent.choose(MdpState{s}, info.action_mask).id);
      ++m.decisions;
      if (r.terminated || r.truncated) {
        m.goals_for += r.info.goals_for;
        m.goals_against += r.info.goals_against;
        m.seconds += r.info.sim_seconds;
        m.kicks += r.info.kicks;
        m.overruled += r.info.goals_overruled;
        break;
      }
      s = r.observation;
      info = std::move(r.info);
    }
  }
  return m;
}

}  // namespace kicker::test
