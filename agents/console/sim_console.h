// SimConsole: the console on simulated play (kicker play, kicker train).
// kicker play shows the game live (the simulated table each cycle, the
// Player's decisions); both show progress (transitions, simulated hours,
// goals, rate, ETA) and the table's utilities and well-learned fractions.
// Requests are served where the command calls serve() (after a game, after
// a training round): a state's actions, and "stop", which ends the command
// as Ctrl-C does; the other controls are refused with the reason.
#pragma once

#include <chrono>
#include <memory>
#include <string>

#include "kicker/agents/adp/adp_agent.h"
#include "kicker/agents/console/console_server.h"
#include "kicker/env/mdp/player.h"
#include "kicker/env/sim/sim_table.h"

namespace kicker {

class SimConsole {
 public:
  // `phase`: "play", "train", ...; the simulated time or the transitions asked for (0: not known)
  SimConsole(ConsoleServer& server, const char* phase, double target_seconds, std::int64_t target_transitions = 0);

  // one control cycle of a game: the live table
  void cycle(const SimTable& sim, const Player& player);
  void decided(MdpState s, MdpAction a, Module m, double t);
  // progress; with `agent`, its policy and well-learned fractions too
  void progress(std::int64_t transitions, double sim_seconds, std::int64_t goals_for, std::int64_t goals_against,
                std::int64_t games, const AdpAgent* agent);
  void set_phase(const char* phase);
  // answers the requests waiting; false once "stop" was asked
  bool serve(const AdpAgent* agent);

 private:
  ConsoleServer& server_;
  ConsoleSnapshot snap_{};
  TrainingSnapshot training_{};
  PolicySnapshot policy_{};
  std::unique_ptr<StateInspection> inspection_ = std::make_unique<StateInspection>();
  std::chrono::steady_clock::time_point start_;
  bool stop_ = false;
};

}  // namespace kicker
