#include "robot_games.h"

#include <algorithm>
#include <cstdio>
#include <cstring>

#include "game_report.h"
#include "kicker/env/world/paths.h"

namespace kicker::cli {

std::vector<CliArgs::Option> game_options() {
  return {{"game", "NAME", "play this action game instead (lockfast, passparallel, passshortback, passlongback,\n"
                           "touch, kickimmediately, kickslow, kickfast), counted as kicker game counts it", ""},
          {"rod", "ROD", "--game: the robot rod that plays: goalkeeper|defender|midfield|attacker", "defender"},
          {"trials", "N", "--game: repetitions", "20"},
          {"games", "FILE", "--game: game settings", "configs/games.json"}};
}

std::optional<GameOptions> game_from_args(const CliArgs& args, const std::string& command) {
  const std::string name = args.optional_str("game");
  if (name.empty()) return std::nullopt;
  const std::optional<GameKind> kind = game_from_name(name);
  if (!kind) throw UsageError("kicker " + command + ": unknown game '" + name + "' (kicker game --help)");
  GameOptions o;
  o.kind = *kind;
  o.rod = rod_from_name(args.str("rod"), command);
  const std::int64_t trials = args.integer("trials");
  if (trials < 1 || trials > 1000000) throw UsageError("kicker " + command + ": --trials must be in [1, 1000000]");
  o.trials = static_cast<int>(trials);
  o.seed = args.seed("seed");
  return o;
}

GameConfig game_config_from_args(const CliArgs& args) { return GameConfig::load(data_path(args.str("games"))); }

void fill_console_game(ConsoleGame& g, const GameResult& r, int done, bool active) {
  g.active = active;
  g.kind = static_cast<int>(r.options.kind);
  g.rod = static_cast<int>(r.options.rod);
  g.asked = r.options.trials;
  g.done = done;
  g.trials = r.trials;
  g.successes = r.successes;
  g.not_started = r.not_started;
  g.outcomes = 0;
  for (const auto& [name, n] : r.outcomes) {
    if (g.outcomes == ConsoleGame::kMaxOutcomes) break;
    auto& slot = g.name[static_cast<std::size_t>(g.outcomes)];
    slot.fill('\0');
    std::memcpy(slot.data(), name.data(), std::min(name.size(), slot.size() - 1));
    g.count[static_cast<std::size_t>(g.outcomes++)] = n;
  }
}

GameResult play_on_runner(Runner& runner, const RunnerConfig& config, const GameConfig& games, const Clock& clock,
                          GameStage stage, const std::atomic<bool>& stop, const GameOptions& options,
                          RobotConsole& console) {
  GameResult none;
  none.options = options;
  fill_console_game(console.game(), none, 0, true);
  RunnerGame field(runner, config, games, clock, std::move(stage), stop);
  // the drives booted before the first trial's set-up
  while (!runner.playing() && !stop.load()) field.cycle(nullptr);
  std::fprintf(stderr, "game %s on the %s: %d trials\n", game_name(options.kind), rod_role_name(options.rod),
               options.trials);
  int played = 0;
  GameResult r = play_game(field, games, options, [&](int done, const GameResult& so_far) {
    played = done;
    fill_console_game(console.game(), so_far, done, true);
    std::fprintf(stderr, "game %s: %d/%d trials, %d successes\n", game_name(options.kind), done, options.trials,
                 so_far.successes);
  });
  fill_console_game(console.game(), r, played, false);
  return r;
}

}  // namespace kicker::cli
