#include "robot_console.h"

#include "console_args.h"
#include "kicker/agents/adp/table_file.h"

namespace kicker::cli {

RobotConsole::RobotConsole(const CliArgs& args, const RunnerConfig& config, RobotPlayer& player,
                           const std::string& command, std::vector<std::string> controls, bool has_truth)
    : player_(player) {
  ConsoleFacts facts;
  facts.command = command;
  facts.player = player.what;
  facts.has_truth = has_truth;
  facts.controls = std::move(controls);
  facts.controls.push_back("stop");
  if (player.agent) {
    facts.controls.push_back("opponent");
    facts.controls.push_back("iterate_offline");
    facts.controls.push_back("save_table");
  }
  server_ = open_console(args, config.table, *player.model, facts);
  if (server_) watch_ = std::make_unique<DecisionWatch>(player.selector());
}

RobotConsole::~RobotConsole() {
  link_.reset();  // the loop's side first: it answers waiting requests through the server
  if (server_) server_->stop();
}

Selector& RobotConsole::selector() { return watch_ ? static_cast<Selector&>(*watch_) : player_.selector(); }

void RobotConsole::attach(Runner& runner, ConsoleHooks hooks) {
  if (!server_) return;
  if (player_.agent) {
    hooks.save_table = [this](const std::filesystem::path& file) {
      const std::filesystem::path to =
          !file.empty() ? file : (!player_.save_to.empty() ? player_.save_to : std::filesystem::path(player_.what));
      TableData data = TableData::from_agent(*player_.agent, player_.data->player, player_.data->info);
      save_table(to, data, player_.agent.get());
      return to;
    };
  }
  hooks.stop = [] { StopOnSignal::request(); };
  link_ = std::make_unique<RunnerConsole>(*server_, runner, *watch_, player_.agent.get(), std::move(hooks),
                                          console_config().policy_every);
}

}  // namespace kicker::cli
