// PlayerConfig: the Player's timing and its transient rules (thesis §6.3.3:
// fast ball → SoftBlock; medium ball → LockFast on the rod it rolls to; slow
// controlled ball → LockSlow). The rules are data, loaded from
// configs/player.json and saved with the learned tables.
#pragma once

#include <filesystem>

#include <nlohmann/json.hpp>

#include "kicker/env/mdp/possession.h"
#include "kicker/env/world/json_config.h"

namespace kicker {

struct PlayerConfig {
  int settle_cycles = 3;         // a state counts once it held this many cycles
  double kick_timeout = 2.0;     // a kick module with no end state by then is abandoned (s)
  double dribble_timeout = 6.0;  // a Dribble macro action is abandoned after this (s)
  double module_timeout = 8.0;   // Opponent and DoNothing modules are abandoned after this (s)
  double pass_timeout = 2.0;     // one pass inside a dribble (s)
  // Combined: a pass that moved the ball along the rod by less than the
  // actions' motion.aligned is tried again this many times in a row; once
  // more and the dribble has failed (a figure at its travel limit)
  int dribble_retries = 2;
  struct Transient {
    bool soft_block_fast = true;   // a fast ball: SoftBlock on every rod
    bool lock_fast_medium = true;  // a medium ball: LockFast on the rod it rolls to
    bool lock_slow_slow = true;    // a slow controlled ball: LockSlow on that rod
    bool clear_ahead = true;       // a ball moving towards the opponent: the rods ahead turn up
    bool tap_dead_balls = true;    // a ball at rest ahead of a rod, outside its bands but in reach: tapped on
  } transient;
  // the time-of-possession rule the robot plays by (possession.h)
  PossessionRule possession;

  static PlayerConfig load(const std::filesystem::path& file);
  static PlayerConfig read(const JsonConfig::Node& node);
  nlohmann::json to_json() const;  // the same keys, for saving with a table
};

}  // namespace kicker
