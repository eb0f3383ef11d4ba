// The console on the hardware runner (kicker run, kicker virtual-table):
// the server, the watched selector the Runner is given, and the loop's side
// (RunnerConsole) with the controls both commands share: save the table
// (atomically, to the run's table file or one the page names), iterate
// offline, the opponent model, the Dribble form, an action game, end the
// run. Inactive without --console.
//
//   RobotConsole console(args, config, player, "run", facts);
//   Runner runner(..., console.selector(), player.agent.get(), log);
//   console.attach(runner, hooks);
//   runner.run(stop, seconds, [&] { console.after_cycle(); });
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "cli_args.h"
#include "robot_args.h"
#include "kicker/agents/console/runner_console.h"
#include "kicker/env/games/action_games.h"
#include "kicker/hardware/runner/runner.h"

namespace kicker::cli {

class RobotConsole {
 public:
  // `controls`: what the command offers beyond the shared ones
  RobotConsole(const CliArgs& args, const RunnerConfig& config, RobotPlayer& player, const std::string& command,
               std::vector<std::string> controls, bool has_truth);
  ~RobotConsole();

  bool active() const { return server_ != nullptr; }
  // what the Runner is to be given as its Selector
  Selector& selector();
  // the loop's side, once the Runner exists; `hooks` gets save_table and stop added
  void attach(Runner& runner, ConsoleHooks hooks);
  // at each cycle boundary (does nothing when inactive)
  void after_cycle() {
    if (link_) link_->after_cycle();
  }

  // an action game the page asked for; the command plays it between two
  // runs of its loop (robot_games.h) and shows its progress in game()
  struct GameAsk {
    GameKind kind = GameKind::LockFast;
    RodRole rod = RodRole::Defender;
    int trials = 0;
    // the game's options, seeded by seed
    GameOptions options(std::uint64_t seed) const {
      GameOptions o;
      o.kind = kind;
      o.rod = rod;
      o.trials = trials;
      o.seed = seed;
      return o;
    }
  };
  bool game_asked() const { return asked_.has_value(); }
  std::optional<GameAsk> take_game();
  ConsoleGame& game() { return game_; }

 private:
  RobotPlayer& player_;
  AdpAgent* playing_;       // the table playing now (the Dribble form's), or null
  std::optional<GameAsk> asked_;
  ConsoleGame game_{};
  std::unique_ptr<ConsoleServer> server_;
  std::unique_ptr<DecisionWatch> watch_;
  std::unique_ptr<RunnerConsole> link_;
};

}  // namespace kicker::cli
