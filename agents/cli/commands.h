// The `kicker` subcommands: one function each, one registry (kicker_main.cc).
#pragma once

namespace kicker::cli {

// each takes the arguments after the subcommand name and returns the exit code
int cmd_mjcf(int argc, char** argv);
int cmd_sim(int argc, char** argv);
int cmd_render(int argc, char** argv);
int cmd_mdp(int argc, char** argv);
int cmd_game(int argc, char** argv);
int cmd_fidelity(int argc, char** argv);
int cmd_play(int argc, char** argv);
int cmd_train(int argc, char** argv);
int cmd_eval(int argc, char** argv);
int cmd_table(int argc, char** argv);
int cmd_iterate(int argc, char** argv);
int cmd_compare(int argc, char** argv);
int cmd_model_error(int argc, char** argv);
int cmd_calibrate(int argc, char** argv);
int cmd_smallgame(int argc, char** argv);
int cmd_curve(int argc, char** argv);
int cmd_players(int argc, char** argv);
int cmd_run(int argc, char** argv);
int cmd_virtual_table(int argc, char** argv);
int cmd_drives_emulator(int argc, char** argv);
int cmd_fit(int argc, char** argv);

}  // namespace kicker::cli
