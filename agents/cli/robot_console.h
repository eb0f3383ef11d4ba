// The console on the hardware runner (kicker run, kicker virtual-table):
// the server, the watched selector the Runner is given, and the loop's side
// (RunnerConsole) with the controls both commands share: save the table
// (atomically, to the run's table file or one the page names), iterate
// offline, the opponent model, end the run. Inactive without --console.
//
//   RobotConsole console(args, config, player, "run", facts);
//   Runner runner(..., console.selector(), player.agent.get(), log);
//   console.attach(runner, hooks);
//   runner.run(stop, seconds, [&] { console.after_cycle(); });
#pragma once

#include <memory>
#include <string>

#include "cli_args.h"
#include "robot_args.h"
#include "kicker/agents/console/runner_console.h"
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

 private:
  RobotPlayer& player_;
  std::unique_ptr<ConsoleServer> server_;
  std::unique_ptr<DecisionWatch> watch_;
  std::unique_ptr<RunnerConsole> link_;
};

}  // namespace kicker::cli
