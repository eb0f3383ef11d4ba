// kicker game NAME: one of the action games of thesis §6.2.2, repeated
// --trials times on the simulated table, counted as chapter 7.1 counts them.
#include <cstdio>
#include <iostream>
#include <string>

#include "cli_args.h"
#include "commands.h"
#include "game_report.h"
#include "progress.h"
#include "kicker/env/games/action_games.h"
#include "kicker/env/world/paths.h"

namespace kicker::cli {


int cmd_game(int argc, char** argv) {
  CliArgs args("game NAME",
               "Play an action game of thesis 6.2.2 in simulation and count its outcomes (chapter 7.1).\n"
               "NAME: lockfast, passparallel, passshortback, passlongback, touch, kickimmediately,\n"
               "kickslow, kickfast.",
               {{"rod", "ROD", "the robot rod that plays: goalkeeper|defender|midfield|attacker", "defender"},
                {"trials", "N", "repetitions", "20"},
                {"seed", "S", "random seed (same seed, same games)", "1"},
                {"speed-classes", "", "lockfast: print success by ball-speed class", ""},
                {"json", "", "print the counts and rates as JSON", ""},
                {"plot", "FILE.png", "draw the game's figure", ""},
                {"sim", "FILE", "simulator config", "configs/sim.json"},
                {"world", "FILE", "world model config", "configs/world.json"},
                {"actions", "FILE", "action parameters", "configs/actions.json"},
                {"games", "FILE", "game settings", "configs/games.json"}});
  if (argc < 1 || std::string(argv[0]) == "--help" || std::string(argv[0]) == "-h") {
    if (!args.parse(argc, argv)) {
      std::cout << args.help();
      return 0;
    }
    throw UsageError("kicker game: which game? (kicker game --help)");
  }
  std::optional<GameKind> kind = game_from_name(argv[0]);
  if (!kind) throw UsageError(std::string("kicker game: unknown game '") + argv[0] + "' (kicker game --help)");
  if (!args.parse(argc - 1, argv + 1)) {
    std::cout << args.help();
    return 0;
  }
  GameOptions options;
  options.kind = *kind;
  options.rod = rod_from_name(args.str("rod"), "game");
  std::int64_t trials = args.integer("trials");
  if (trials < 1 || trials > 1000000) throw UsageError("kicker game: --trials must be in [1, 1000000]");
  options.trials = static_cast<int>(trials);
  options.seed = args.seed("seed");
  options.speed_classes = args.flag("speed-classes");

  GameTableConfig tc;
  tc.sim = SimConfig::load(data_path(args.str("sim")));
  tc.world = WorldModelConfig::load(data_path(args.str("world")));
  tc.actions = ActionConfig::load(data_path(args.str("actions")));
  GameConfig gc = GameConfig::load(data_path(args.str("games")));
  GameTable table(tc);

  Progress bar(std::string("game ") + game_name(*kind), options.trials, "trials");
  GameResult r = play_game(table, gc, options, [&](int done) { bar.update(done); });
  bar.finish();

  if (args.flag("json")) {
    std::cout << r.to_json().dump(2) << "\n";
  } else {
    print_game_result(r, options.speed_classes);
  }
  if (args.has("plot") && !args.str("plot").empty()) {
    std::filesystem::path png = args.str("plot");
    if (png.has_parent_path()) std::filesystem::create_directories(png.parent_path());
    plot_game(r, table.table(), png);
    if (!args.flag("json")) std::printf("wrote %s\n", png.string().c_str());
  }
  return 0;
}

}  // namespace kicker::cli
