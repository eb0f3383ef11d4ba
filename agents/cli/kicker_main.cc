// kicker: the command line. `kicker <subcommand> --help` explains each.
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>
#include <vector>

#include "cli_args.h"
#include "commands.h"
#include "kicker/env/world/config_error.h"
#include "kicker/env/world/config_overlay.h"

namespace {

struct Subcommand {
  const char* name;
  int (*run)(int, char**);
  const char* summary;
};

// the registry of subcommands
constexpr Subcommand kCommands[] = {
    {"sim", kicker::cli::cmd_sim, "play a short simulated game; write a video and PNGs"},
    {"render", kicker::cli::cmd_render, "render the table from a camera into a PNG"},
    {"mjcf", kicker::cli::cmd_mjcf, "generate assets/table.xml from configs/table.json"},
    {"play", kicker::cli::cmd_play, "play full MDP games (MdpEnv) against a scripted opponent"},
    {"train", kicker::cli::cmd_train, "pretrain the ADP agent's table in simulation against a scripted opponent"},
    {"eval", kicker::cli::cmd_eval, "evaluate a table or a baseline selector: goals per hour, time and kicks to score 10"},
    {"curve", kicker::cli::cmd_curve, "the pretraining curve: goal share after each amount of pretraining, with the baselines and 95% intervals"},
    {"table", kicker::cli::cmd_table, "show a table: counts, well-learned pairs, policy and utilities"},
    {"iterate", kicker::cli::cmd_iterate, "policy iteration on a table to convergence (Iterate Offline)"},
    {"compare", kicker::cli::cmd_compare, "eval results side by side: a table and a bar chart of goals per hour"},
    {"model-error", kicker::cli::cmd_model_error, "the planning tree's goal share against its model error (PNG)"},
    {"calibrate", kicker::cli::cmd_calibrate, "camera-to-table homography from frames of the ball on known marks"},
    {"smallgame", kicker::cli::cmd_smallgame, "the thesis's small game (attacker only): success over episodes, Fig. 7.8"},
    {"players", kicker::cli::cmd_players, "Dynamic vs Blocked weighting after a change of player: goal share per game after it"},
    {"run", kicker::cli::cmd_run, "play on the real table: camera in, CAN out, a pretrained table or a baseline"},
    {"virtual-table", kicker::cli::cmd_virtual_table, "the hardware runner through the simulated table (rendered camera, emulated drives)"},
    {"drives-emulator", kicker::cli::cmd_drives_emulator, "the eight CiA 402 drives emulated over UDP, for kicker run --can udp"},
    {"game", kicker::cli::cmd_game, "play an action game of thesis 6.2.2 and count its outcomes"},
    {"fidelity", kicker::cli::cmd_fidelity, "how closely the simulated table plays like the real one: targets met or missed"},
    {"fit", kicker::cli::cmd_fit, "fit the simulator to a table's recordings; write an overlay of configs"},
    {"mdp", kicker::cli::cmd_mdp, "describe the MDP: states, actions, modules, transition counts"},
};

void usage(FILE* out) {
  std::fprintf(out, "usage: kicker <command> [options]\n\ncommands:\n");
  for (const Subcommand& c : kCommands) std::fprintf(out, "  %-10s %s\n", c.name, c.summary);
  std::fprintf(out, "\n`kicker <command> --help` for the options of one command. Every command takes\n"
                    "--overlay FILE (repeatable): changes to the configs, as `kicker fit` writes them.\n");
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h")) {
    usage(argc < 2 ? stderr : stdout);
    return argc < 2 ? 2 : 0;
  }
  for (const Subcommand& c : kCommands) {
    if (std::strcmp(argv[1], c.name) != 0) continue;
    try {
      // --overlay FILE, taken by every command: applied to each config it loads
      std::vector<char*> rest;
      std::vector<kicker::ConfigOverlay> overlays;
      for (int i = 2; i < argc; ++i) {
        if (!std::strcmp(argv[i], "--overlay")) {
          if (i + 1 >= argc) throw kicker::cli::UsageError(std::string("kicker ") + c.name + ": --overlay needs a value");
          overlays.push_back(kicker::ConfigOverlay::load(argv[++i]));
        } else if (!std::strncmp(argv[i], "--overlay=", 10)) {
          overlays.push_back(kicker::ConfigOverlay::load(argv[i] + 10));
        } else {
          rest.push_back(argv[i]);
        }
      }
      kicker::set_active_overlays(std::move(overlays));
      return c.run(static_cast<int>(rest.size()), rest.data());
    } catch (const kicker::cli::UsageError& e) {
      std::fprintf(stderr, "%s\n", e.what());
      return 2;
    } catch (const kicker::ConfigError& e) {
      std::fprintf(stderr, "config error: %s\n", e.what());
      return 3;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "kicker %s: %s\n", c.name, e.what());
      return 1;
    }
  }
  std::fprintf(stderr, "kicker: unknown command '%s'\n\n", argv[1]);
  usage(stderr);
  return 2;
}
