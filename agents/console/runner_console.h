// RunnerConsole: the console's side of the hardware runner's loop. Called
// once per cycle at the cycle boundary (Runner::run's `between`), it copies
// what the page shows into a fixed-size snapshot and publishes it without
// waiting (the loop never waits for the console), copies the policy every
// policy_every cycles, and carries out the control requests queued by the
// server. Iterate Offline runs on a copy of the agent in its own thread, off
// the loop; the loop adopts the result at a later boundary, replaying the
// transitions it learned meanwhile.
//
//   DecisionWatch watch(player.selector());      // the Runner's selector
//   Runner runner(config, model, master, camera, clock, watch, agent, log);
//   RunnerConsole console(server, runner, watch, agent, hooks);
//   runner.run(stop, seconds, [&] { table.advance(); console.after_cycle(); });
#pragma once

#include <atomic>
#include <filesystem>
#include <functional>
#include <optional>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "kicker/agents/adp/adp_agent.h"
#include "kicker/env/mdp/selector.h"
#include "kicker/agents/console/console_server.h"
#include "kicker/env/games/action_games.h"
#include "kicker/hardware/runner/runner.h"

namespace kicker {

// the Runner's Selector, watched: forwards to `inner` and keeps the last
// decision; while recording, keeps the transitions observed (Iterate Offline)
class DecisionWatch final : public Selector {
 public:
  explicit DecisionWatch(Selector& inner, std::size_t record_capacity = 4096);
  // another selector from now on (another Dribble form's)
  void set_inner(Selector& inner) { inner_ = &inner; }
  MdpAction choose(MdpState state, const ActionMask& mask) override;
  void observe(const Transition& t) override;

  MdpState last_state() const { return state_; }
  MdpAction last_action() const { return action_; }
  std::int64_t decisions() const { return decisions_; }
  // recording the transitions observed, without allocating (capacity fixed);
  // overflowed() once more came than fit
  void start_recording();
  void stop_recording();
  const std::vector<Transition>& recorded() const { return recorded_; }
  bool overflowed() const { return overflowed_; }

 private:
  Selector* inner_;
  MdpState state_{-1};
  MdpAction action_{-1};
  std::int64_t decisions_ = 0;
  bool recording_ = false, overflowed_ = false;
  std::vector<Transition> recorded_;
};

// what the command running the loop adds (each may be empty: not offered)
struct ConsoleHooks {
  // the virtual table: the true ball and the opponent's rods, the referee
  std::function<void(ConsoleSnapshot&)> truth;
  // the virtual table's scripted opponent (throws std::invalid_argument)
  std::function<void(const std::string&)> set_opponent;
  int opponent = -1;  // the opponent playing at the start (index in opponent_names())
  // saves the table atomically to `file` (empty: the run's own file); returns the file written
  std::function<std::filesystem::path(const std::filesystem::path&)> save_table;
  // ends the run (as Ctrl-C does)
  std::function<void()> stop;
  // the loop may wait while paused (the virtual table: its world waits too)
  bool can_pause = false;
  // starts an action game from the next cycle boundary on (throws
  // std::logic_error saying why not now)
  std::function<void(GameKind, RodRole, int trials)> start_game;
  // the game's progress and counts, into the snapshot
  std::function<void(ConsoleGame&)> game;
  // plays the other Dribble form from the next cycle on; returns the agent
  // now playing (null: a baseline); throws std::logic_error saying why not
  std::function<AdpAgent*(DribbleForm)> set_dribble;
  int dribble = -1;  // the form playing at the start
};

class RunnerConsole {
 public:
  // `agent` may be null (a baseline plays)
  RunnerConsole(ConsoleServer& server, Runner& runner, DecisionWatch& watch, AdpAgent* agent, ConsoleHooks hooks,
                int policy_every);
  ~RunnerConsole();  // joins an Iterate Offline still running (its result dropped)
  RunnerConsole(const RunnerConsole&) = delete;
  RunnerConsole& operator=(const RunnerConsole&) = delete;

  // at every cycle boundary; while paused, waits here (serving requests)
  // until resumed or stopped
  void after_cycle();
  // the snapshot as published last (tests)
  const ConsoleSnapshot& snapshot() const { return snap_; }

 private:
  void fill_snapshot();
  void publish_policy();
  void handle(const ConsoleRequest& r);
  void finish_offline();
  // true once published and answered (false: a reader held the slot, try next cycle)
  bool inspect(const ConsoleRequest& r);

  ConsoleServer& server_;
  Runner& runner_;
  DecisionWatch& watch_;
  AdpAgent* agent_;
  ConsoleHooks hooks_;
  int policy_every_;
  ConsoleSnapshot snap_{};
  PolicySnapshot policy_{};
  StateInspection inspection_{};
  std::optional<ConsoleRequest> held_;  // an Inspect waiting for the slot
  std::int64_t last_decisions_ = 0, last_goals_for_ = 0, last_goals_against_ = 0;
  int last_safety_ = 0;
  bool paused_ = false;
  // Iterate Offline
  std::unique_ptr<AdpAgent> offline_;
  std::thread offline_thread_;
  std::atomic<bool> offline_done_{false};
  SolveStats offline_stats_{};
  std::uint64_t offline_request_ = 0;
};

}  // namespace kicker
