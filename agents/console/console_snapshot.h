// ConsoleSnapshot: what the console's page shows of one control cycle, a
// fixed-size value the loop publishes without allocating (Latest<T>); the
// server thread turns it into JSON. Also PolicySnapshot (the learned
// utilities and the policy per state) and the well-learned fractions, copied
// every policy_every cycles.
#pragma once

#include <array>
#include <cstdint>

#include <nlohmann/json.hpp>

#include "kicker/env/mdp/mdp_model.h"
#include "kicker/env/mdp/mdp_module.h"
#include "kicker/env/mdp/mdp_state.h"
#include "kicker/env/world/observation.h"

namespace kicker {

// something that happened, for the page's event list
struct ConsoleEvent {
  enum class Kind : std::uint8_t { Goal, Safety, Decision, Control };
  Kind kind = Kind::Decision;
  double time = 0;  // s, the runner's clock
  int a = -1;       // Goal: 1 robot scored, 0 opponent; Safety: SafetyState from; Decision: state id
  int b = -1;       // Safety: SafetyState to; Decision: action id
  int c = -1;       // Safety: SafetyCause
};

inline constexpr int kConsoleEvents = 16;

// an action game on the runner (kicker run/virtual-table --game, or started
// from the console): its progress and the outcome counts so far
struct ConsoleGame {
  static constexpr int kMaxOutcomes = 6, kNameBytes = 24;
  bool active = false;         // playing now
  int kind = -1, rod = -1;     // GameKind, RodRole (−1: no game yet)
  int asked = 0, done = 0;     // trials asked for, and gone through
  int trials = 0, successes = 0, not_started = 0;  // as GameResult counts them
  int outcomes = 0;            // entries of name/count used
  std::array<std::array<char, kNameBytes>, kMaxOutcomes> name{};
  std::array<int, kMaxOutcomes> count{};
};

struct ConsoleSnapshot {
  std::uint64_t cycle = 0;   // cycles played
  double time = 0;           // s, the runner's clock
  bool playing = false;      // the drives are booted and play
  bool paused = false;       // stopped from the console (the virtual table waits)
  // the ball as the camera saw it (robot's world frame, m)
  bool ball_seen = false;
  double ball_x = 0, ball_y = 0;
  // the true ball and the opponent's rods (the virtual table only)
  bool has_truth = false;
  double true_ball_x = 0, true_ball_y = 0;
  RodStates rods{};            // the robot's rods (own frame)
  RodStates opponent_rods{};   // the opponent's (its own frame); with has_truth
  // the control program
  char mode[16] = {};          // Player::mode_name()
  int decision_state = -1;     // the last decision: state and action ids
  int decision_action = -1;
  int decision_module = -1;    // its module (Module)
  double decision_time = 0;
  // counts
  std::int64_t decisions = 0, transitions = 0, kicks = 0;
  std::int64_t goals_for = 0, goals_against = 0;          // as the Player saw them
  std::int64_t referee_for = -1, referee_against = -1;    // the virtual table's referee (−1: none)
  std::int64_t safety_events = 0;
  int safety_state = 0, safety_cause = 0;  // SafetyState, SafetyCause
  int opponent = -1;                       // index in opponent_names() (−1: not known)
  int dribble = -1;                        // the Dribble form playing (DribbleForm; −1: not known)
  ConsoleGame game{};
  // the newest events, a ring: event_total counts all, the newest is at (event_total − 1) % kConsoleEvents
  std::int64_t event_total = 0;
  std::array<ConsoleEvent, kConsoleEvents> events{};

  void add(const ConsoleEvent& e) { events[static_cast<std::size_t>(event_total++ % kConsoleEvents)] = e; }
};

struct PolicySnapshot {
  std::uint64_t cycle = 0;
  bool has_table = false;
  int dribble = -1;  // the form of the table's model (DribbleForm), which names its actions
  std::array<float, kNumMdpStates> utility{};
  std::array<std::int16_t, kNumMdpStates> action{};  // the policy's action id (−1: none)
  std::array<std::int64_t, kNumModules> module_transitions{};
  std::array<float, kNumModules> well_learned{};     // fraction of the module's pairs well learned
};

// the page's JSON; names through `model`
nlohmann::json to_json(const ConsoleSnapshot& s, const MdpModel& model);
nlohmann::json to_json(const PolicySnapshot& p, const MdpModel& model);

}  // namespace kicker

namespace kicker {

// one state's actions as the loop copies them for the page (GET /api/state):
// numbers only, no allocation; the server thread names them (state_json)
struct StateInspection {
  static constexpr int kMaxRows = 64, kMaxEnds = 64;
  struct Row {
    int action = -1;
    double q = 0;
    std::int64_t total = 0;
    bool allowed = false, well_learned = false;
    int ends = 0;                                 // entries of next/count used
    std::array<std::int16_t, kMaxEnds> next{};    // end states with a count
    std::array<std::int64_t, kMaxEnds> count{};
  };
  int state = -1;
  bool has_table = false;
  int dribble = -1;  // the form of the table's model (DribbleForm)
  double utility = 0;
  int policy = -1;  // action id (−1: none)
  int rows = 0;
  bool truncated = false;  // more rows or ends than fit
  std::array<Row, kMaxRows> row{};
};

nlohmann::json to_json(const StateInspection& s, const MdpModel& model);

}  // namespace kicker
