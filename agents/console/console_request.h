// ConsoleRequest: one control request from the console's page, validated in
// the server thread (parse_console_request) and queued for the control loop
// to carry out at a cycle boundary (ControlQueue). A fixed-size value: the
// loop takes it without allocating. The body is JSON:
//   {"command": "opponent", "opponent": "clear|centered|blocked|dynamic"}
//   {"command": "pause"} | {"command": "resume"} | {"command": "stop"}
//   {"command": "iterate_offline"}
//   {"command": "save_table", "file": "relative/name.table"}   (file optional)
//   {"command": "game", "game": "lockfast|...|kickfast", "rod": "goalkeeper|...", "trials": N}
//   {"command": "dribble", "form": "combined|single"}            (the thesis's two Dribble forms)
#pragma once

#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

namespace kicker {

struct ConsoleRequest {
  // Inspect is the page's read of one state's actions (GET /api/state), not a control
  enum class Kind : std::uint8_t { Opponent, Pause, Resume, Stop, IterateOffline, SaveTable, Game, Dribble, Inspect };
  Kind kind = Kind::Pause;
  int opponent = -1;              // Opponent: index in opponent_names()
  int state = -1;                 // Inspect: the state id
  int game = -1;                  // Game: GameKind
  int rod = -1;                   // Game: RodRole
  int trials = 0;                 // Game: repetitions, 1..kMaxGameTrials
  int dribble = -1;               // Dribble: DribbleForm
  std::array<char, 256> file{};   // SaveTable: a relative path, or empty (the run's own table file)
  std::uint64_t id = 0;           // set by the queue
};

inline constexpr int kMaxGameTrials = 10000;

const char* console_request_name(ConsoleRequest::Kind k);

// a request the page got wrong: the message says what and how to fix it
struct RequestError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// throws RequestError for anything but a well-formed request
ConsoleRequest parse_console_request(std::string_view body);

}  // namespace kicker
