// The action games on the hardware runner, as `kicker run` and `kicker
// virtual-table` play them: `--game NAME --rod R --trials N` plays one and
// prints what `kicker game` prints (with --json the same JSON, so the real or
// virtual table and the simulation compare side by side); the console can
// ask for one between two runs of the loop, and shows its progress.
#pragma once

#include <atomic>
#include <optional>
#include <string>
#include <vector>

#include "cli_args.h"
#include "robot_console.h"
#include "runner_game.h"

namespace kicker::cli {

// --game, --rod, --trials, --games
std::vector<CliArgs::Option> game_options();
// the game --game asks for (nullopt: none); a UsageError naming `command`
// for an unknown game or rod, or trials out of range
std::optional<GameOptions> game_from_args(const CliArgs& args, const std::string& command);
// the configs/games.json of --games
GameConfig game_config_from_args(const CliArgs& args);

// plays `options` on the runner through `stage` (the runner booted first),
// the console showing the progress and counts after every trial
GameResult play_on_runner(Runner& runner, const RunnerConfig& config, const GameConfig& games, const Clock& clock,
                          GameStage stage, const std::atomic<bool>& stop, const GameOptions& options,
                          RobotConsole& console);
// the console's view of a game: `done` of `asked` trials, counts so far
void fill_console_game(ConsoleGame& g, const GameResult& r, int done, bool active);

}  // namespace kicker::cli
