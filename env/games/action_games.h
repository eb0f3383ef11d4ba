// The action games of thesis §6.2.2 on a GameField (the simulated table,
// or the hardware runner's real or virtual table), counted as
// chapter 7.1 counts them. Each trial is one repetition of the game: the
// opponent rod passes (or the ball is set still), the robot's rod plays the
// game's actions through the world model (never simulator truth), and the
// outcome is read from what the robot observes, checked against the true
// ball where the thesis relied on seeing it (a lock must really be still).
//
//   lockfast         pass at a spread of speeds → LockFast; success = locked (Fig. 7.1)
//   passparallel     LockFast, PassParallel, figure lifted; reached/stay maps (Fig. 7.2)
//   passshortback    the same with PassShortBack (Fig. 7.3)
//   passlongback     the same with PassLongBack, from near the wall (Fig. 7.4)
//   touch            ball set still in the control range → Touch while still, LockSlow while moving (Table 7.1)
//   kickimmediately  pass → SoftBlock → KickFastForward as soon as kick-able
//   kickslow         LockFast → KickSlowRight/Left (ball left/right of the middle);
//                    outcomes also by the side aimed at (kick_left, kick_right)
//   kickfast         the same with KickFastRight/Left
//
// Diagnostics: with the environment variable KICKER_GAME_TRACE set, the pass
// games print the true ball, the acting figure and its angle every cycle to
// stderr (how the passes were examined; see docs/fidelity.md).
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "kicker/env/actions/pass_actions.h"
#include "kicker/env/games/game_field.h"
#include "kicker/env/games/game_table.h"
#include "kicker/env/games/plots.h"

namespace kicker {

enum class GameKind {
  LockFast, PassParallel, PassShortBack, PassLongBack, Touch, KickImmediately, KickSlow, KickFast
};
inline constexpr int kGameKinds = 8;
const char* game_name(GameKind g);  // "lockfast", ...
std::optional<GameKind> game_from_name(const std::string& name);

// configs/games.json
struct GameConfig {
  double pass_min_distance = 0.3;  // the passing opponent rod is at least this far ahead (m)
  double release_offset = 0.03;    // the ball leaves this far in front of its axis (m)
  double y_margin = 0.03;          // passes aim inside the rod's reach by this (m)
  double arrival_distance = 0.1;   // LockFast classes the ball by its speed this far from the rod (m)
  std::array<double, 2> lockfast_speeds{0.2, 2.0};  // LockFast game: uniform (m/s)
  std::vector<double> speed_classes{0.5, 0.9, 1.3};  // class bounds of Fig. 7.1 (m/s)
  std::array<double, 2> start_speeds{0.3, 0.7};     // the pass that starts the other games
  int start_attempts = 5;          // passes until a lock starts a pass or kick game
  double trial_seconds = 3.0;      // a LockFast trial ends after this (s)
  int lock_cycles = 5;             // locked and truly still this long → a lock
  double observe_seconds = 3.0;    // pass games: cycles counted after the pass starts (s)
  // pass games: after the pass the rod locks the ball again with LockSlow
  // (thesis 6.2.2), or turns its figures up and lets the ball roll
  enum class AfterPass { LockSlow, Roll } after_pass = AfterPass::Roll;
  int stay_short = 4, stay_long = 10;  // stay bins: 1..short, short+1..long−1, ≥ long cycles
  double touch_seconds = 8.0;      // a Touch game ends after this (s)
  double touch_band_margin = 0.005;// the still ball is set inside the control range by this (m)
  double lockslow_seconds = 2.0;   // a LockSlow that has not locked by then failed (s)
  double kick_seconds = 1.5;       // a kick counts if the ball leaves within this (s)
  double kick_speed_min = 0.5;     // leaving forwards at least this fast = kicked (m/s)
  double kick_forward_deg = 10;    // |direction| below this = forward (deg)
  // PassShortBack passes towards the middle unless the locking figure has
  // less travel left that way than this and more the other way (m)
  double shortback_travel = 0.05;
  // on the hardware runner ("runner"): the rods' time to reach a trial's
  // set-up, and how long the real table waits for the operator's ball (s)
  double settle_seconds = 0.6;
  double operator_seconds = 20.0;
  // where the pass games start (Fig. 7.2–7.4) and which way they pass
  Region parallel_start = Region::Left0, shortback_start = Region::Left0,
         longback_start = Region::Left1;
  // a rod whose figures cannot make the pass from there starts elsewhere
  // ("starts.rods": the attacker's figure holding a ball in Left0 has 30 mm
  // of travel left towards the middle)
  struct RodStarts {
    std::optional<Region> parallel, shortback, longback;
  };
  std::array<RodStarts, kRodsPerTeam> rod_starts{};
  // where game `kind` starts on `rod`
  Region start(GameKind kind, RodRole rod) const;

  static GameConfig load(const std::filesystem::path& file);
};

// which way a pass game passes a ball locked at ball_y by a rod at slide:
// towards the middle; PassShortBack the other way when the locking figure
// has less than shortback_travel left towards the middle and more the other
PassDirection pass_direction(const GameConfig& c, const TableConfig& t, GameKind kind, RodRole rod,
                             double ball_y, double slide);

struct GameOptions {
  GameKind kind = GameKind::LockFast;
  RodRole rod = RodRole::Defender;
  int trials = 20;
  std::uint64_t seed = 1;
  bool speed_classes = false;  // LockFast: report success by speed class
};

// per cell (rod × y-region × band): trials that reached it, and stays
struct CellCounts {
  RegionCell cell;
  int reached = 0, stay_short = 0, stay_mid = 0, stay_long = 0;
};

struct SpeedClassCount {
  std::string label;  // "< 0.5 m/s", ...
  double lo = 0, hi = 0;
  int trials = 0, successes = 0;
};

// kickslow, kickfast: where the kicks aimed to one side went (games 7, 8)
struct AimedKicks {
  int kicks = 0;       // trials that aimed to this side
  int intended = 0;    // left the rod towards the intended side
  int forward = 0;     // straight forward (|direction| ≤ kick_forward_deg)
  int wrong_side = 0;  // towards the other side
  int missed = 0;      // not kicked (no forward ball at kick_speed_min within kick_seconds)
  nlohmann::json to_json() const;
};

struct GameResult {
  GameOptions options;
  int trials = 0;        // trials played (pass/kick games: those that started with a lock)
  int successes = 0;     // counted as the thesis counts them (see the header comment)
  int not_started = 0;   // pass/kick games: no lock after start_attempts passes
  std::vector<std::pair<std::string, int>> outcomes;  // named outcome counts
  std::vector<SpeedClassCount> speed_classes;         // lockfast
  std::vector<CellCounts> cells;                      // pass games
  std::optional<RegionCell> start_cell;               // pass games (the most common start)
  // pass games whose configured start (games.json) no figure of the rod
  // reaches: that start, and the nearest region towards the middle that one
  // does, where the game's balls are then passed to be locked (the
  // goalkeeper's PassLongBack, meant to start at the wall, in Left1)
  struct MovedStart {
    Region wanted = Region::Middle, played = Region::Middle;
  };
  std::optional<MovedStart> moved_start;
  double reach_y = 0;  // pass games: the largest y a figure of the rod reaches (m)
  // touch: the two actions of Table 7.1
  // LockSlow: success = locked; failure = the ball lost, or pressed without a
  // lock in lockslow_seconds; no chance = the ball came to rest in the
  // kick-able band without a press (touched again, not counted as a trial)
  int touch_success = 0, touch_failure = 0, lockslow_success = 0, lockslow_failure = 0;
  int lockslow_no_chance = 0;
  AimedKicks kick_left, kick_right;  // kickslow, kickfast: KickLeft (+y) and KickRight (−y)
  double mean_kick_speed = 0;  // kick games: mean speed of kicked balls (m/s)
  double sim_seconds = 0;

  double rate() const { return trials > 0 ? static_cast<double>(successes) / trials : 0.0; }
  nlohmann::json to_json() const;
};

// plays options.trials trials on `table` (the simulated table, or the
// runner's: GameField), fewer if it is stopped; `progress(done)` after each
GameResult play_game(GameField& table, const GameConfig& config, const GameOptions& options,
                     const std::function<void(int)>& progress = {});
// the same, `watch(done, so_far)` after each trial with the counts so far
// (the console shows them)
GameResult play_game(GameField& table, const GameConfig& config, const GameOptions& options,
                     const std::function<void(int, const GameResult&)>& watch);
// draws the game's figure: a bar chart (lockfast by speed class, touch,
// kicks) or the four reached/stay maps (pass games), thesis values beside
void plot_game(const GameResult& result, const TableConfig& table,
               const std::filesystem::path& png);

}  // namespace kicker
