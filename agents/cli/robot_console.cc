#include "robot_console.h"

#include "console_args.h"
#include "kicker/agents/adp/table_file.h"

#include <stdexcept>

namespace kicker::cli {

RobotConsole::RobotConsole(const CliArgs& args, const RunnerConfig& config, RobotPlayer& player,
                           const std::string& command, std::vector<std::string> controls, bool has_truth)
    : player_(player), playing_(player.agent.get()) {
  ConsoleFacts facts;
  facts.command = command;
  facts.player = player.what;
  facts.has_truth = has_truth;
  facts.controls = std::move(controls);
  facts.controls.push_back("stop");
  facts.controls.push_back("game");
  if (player.what != "planner") facts.controls.push_back("dribble");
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
      if (!playing_) throw std::logic_error("a baseline plays this Dribble form: no table to save");
      std::filesystem::path to =
          !file.empty() ? file : (!player_.save_to.empty() ? player_.save_to : std::filesystem::path(player_.what));
      // another form's table never overwrites the run's own: name.single.table
      if (file.empty() && playing_ != player_.agent.get())
        to.replace_extension(std::string(".") + dribble_form_name(playing_->model().form()) + ".table");
      TableData data = TableData::from_agent(*playing_, player_.data->player, player_.data->info);
      save_table(to, data, playing_);
      return to;
    };
  }
  hooks.dribble = static_cast<int>(player_.model->form());
  hooks.set_dribble = [this, &runner](DribbleForm form) {
    const FormPlayer f = form_player(player_, form);
    runner.switch_model(f.model, f.agent);
    watch_->set_inner(f.selector);
    playing_ = f.agent;
    return f.agent;
  };
  hooks.start_game = [this](GameKind kind, RodRole rod, int trials) {
    if (asked_ || game_.active) throw std::logic_error("a game is under way; it ends after its trials, or with End run");
    asked_ = GameAsk{kind, rod, trials};
  };
  hooks.game = [this](ConsoleGame& g) { g = game_; };
  hooks.stop = [] { StopOnSignal::request(); };
  link_ = std::make_unique<RunnerConsole>(*server_, runner, *watch_, player_.agent.get(), std::move(hooks),
                                          console_config().policy_every);
}

std::optional<RobotConsole::GameAsk> RobotConsole::take_game() {
  std::optional<GameAsk> a = asked_;
  asked_.reset();
  return a;
}

}  // namespace kicker::cli
