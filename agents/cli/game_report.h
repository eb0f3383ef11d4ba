// What `kicker game` and the runner's games (kicker run/virtual-table
// --game) print and parse alike: the rod's name, and the counts as text (the
// JSON is GameResult::to_json, the same on both).
#pragma once

#include <string>

#include "kicker/env/games/action_games.h"

namespace kicker::cli {

// --rod NAME; a UsageError naming `command` otherwise
RodRole rod_from_name(const std::string& name, const std::string& command);
// the counts and rates, one outcome a line (stdout)
void print_game_result(const GameResult& r, bool speed_classes);

}  // namespace kicker::cli
