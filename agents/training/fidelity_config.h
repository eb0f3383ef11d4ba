// FidelityConfig: the targets of `kicker fidelity` (configs/fidelity.json),
// by which the simulated table is judged to play like the real one, and the
// thesis's figures they are set against (chapter 7): the action games of
// §7.1, the ball's height in full play, and Table 7.3. Loaded and validated
// like every config: errors name the file and the key.
#pragma once

#include <array>
#include <filesystem>
#include <map>
#include <string>

#include "kicker/env/gym/mdp_env.h"

namespace kicker {

struct FidelityConfig {
  std::filesystem::path file;  // where it was loaded from (for errors found later)

  // ---- action games (thesis §6.2.2, §7.1)
  double defender_tolerance = 0.10;    // within-targets on the defender: ± this (fraction)
  double other_rods_tolerance = 0.15;  // on the other rods, against the defender's figures
  double lockfast_slow_below = 0.5;    // m/s: the slow classes of Fig. 7.1...
  double lockfast_slow_min = 0.95;     // ...lock at least this often
  double lockfast_slow_thesis = 1.0;
  double lockfast_fast_above = 1.3;    // m/s: the fast class...
  double lockfast_fast_max = 0.20;     // ...locks at most this often (the thesis: "rare")
  double passparallel_thesis = 0.90, passshortback_thesis = 0.60, passlongback_thesis = 0.40;
  std::array<int, 2> touch_thesis{76, 3}, lockslow_thesis{29, 11};  // Table 7.1: success, failure
  double aimed_kick_min = 0.60;  // KickLeft / KickRight towards the intended side
  int trials = 240;  // per game and rod (LockFast: per speed class)
  // pass games whose thesis figure a rod's place on the table rules out,
  // "game/rod" → the measured reason (never the defender, the thesis's rod)
  std::map<std::string, std::string> ruled_out;

  // ---- the ball's height in full play
  std::string height_opponent = "blocked";
  int height_envs = 4;  // envs sharing the simulated minutes (results do not depend on threads)
  double height_minutes = 600;  // simulated minutes of full play
  double low_height = 0.03, low_max_fraction = 0.01;        // m; fraction of cycles above
  double flight_height = 0.05, flights_max_per_minute = 0.5;  // m; excursions per simulated minute
  double high_height = 0.12, high_or_out_max_per_hour = 1.0;  // m; events per simulated hour
  double max_overruled_share = 0.02;  // perceived goals overruled by the referee

  // ---- Table 7.3
  std::string table73_opponent = "clear";
  // the ADP tables that play it, learning on (the thesis's had learned in
  // the earlier experiments); a path under the data directory, or empty: a
  // table learning from scratch
  std::string table73_combined_table, table73_single_table;
  // the actions those tables may choose: the whole game's, or the small
  // game's (thesis §7.2: KickImmediately fixed to DoNothing, the
  // DribbleKick module's only kick KickFastForward, no PassLongBack), the
  // setting in which the thesis's Dribble modules had learned
  bool table73_small_game = true;
  ServeMode table73_serve = ServeMode::PassToAttacker;
  int goals = 10;                // games are played until the robot scores this many
  double max_sim_seconds = 10800;  // ...or this much play has passed (s)
  double factor = 2.0;           // measured within thesis / factor ... thesis × factor
  struct Thesis {
    double seconds = 0, kicks = 0;  // to score 10
  };
  Thesis decision_tree{172, 67}, clear_model{286, 11}, combined_dribble{272, 10}, single_dribble{339, 11};

  static FidelityConfig load(const std::filesystem::path& file);
};

}  // namespace kicker
