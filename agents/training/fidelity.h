// Fidelity: how closely the simulated table plays like the real StarKick
// table (`kicker fidelity`). Three parts, each figure beside its target
// (configs/fidelity.json) and the thesis's figure:
//   action games  the games of §6.2.2 on each rod, counted as §7.1 counts
//                 them (env/games/action_games.h)
//   ball height   the true ball watched every cycle in full play: random
//                 legal actions in MdpEnv against a scripted opponent
//                 (ball_height.h)
//   Table 7.3     time and kicks to score 10, in the thesis's setting: the
//                 ball passed from the opponent attacker to the robot's
//                 attacker, opponent rods still (score_ten.h)
// It only measures: nothing here changes how the table plays. Every part
// is seeded from one seed and spread over threads without depending on
// them: game (rod, g) has its own seed, env i of the ball-height run and
// selector k of Table 7.3 theirs.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "kicker/agents/adp/adp_config.h"
#include "kicker/agents/training/ball_height.h"
#include "kicker/agents/training/fidelity_config.h"
#include "kicker/agents/training/fidelity_targets.h"
#include "kicker/agents/training/play_stats.h"
#include "kicker/env/games/action_games.h"
#include "kicker/env/gym/mdp_env.h"

namespace kicker {

struct FidelityOptions {
  std::vector<RodRole> rods{RodRole::Goalkeeper, RodRole::Defender, RodRole::Midfield, RodRole::Attacker};
  int trials = 0;        // per action game and rod, LockFast's in each speed class (0: the config's)
  std::uint64_t seed = 1;
  double minutes = 600;  // ball height: simulated minutes of play (kicker fidelity: the config's height_minutes)
  int goals = 0;         // Table 7.3: goals to play for (0: the config's)
  int threads = 2;
  // Table 7.3's ADP tables: empty, a table learns from scratch while it plays
  std::filesystem::path combined_table, single_table;
};

// the configs the parts play with
struct FidelityInputs {
  MdpEnvConfig env;         // the table, world model, actions, Player (configs/mdp_env.json)
  GameConfig games;         // configs/games.json
  AdpConfig adp;            // the tables that learn from scratch
  FidelityConfig targets;   // configs/fidelity.json
};

// one selector's run of Table 7.3
struct Table73Run {
  std::string key;     // "decision_tree", "clear_model", "combined_dribble", "single_dribble"
  std::string name;    // "decision tree", ...
  std::string source;  // what played: the baseline, or which table and how
  FidelityConfig::Thesis thesis;
  PlayStats stats;
  nlohmann::json to_json() const;
};

enum class FidelityPart { ActionGames, BallHeight, Table73 };
const char* fidelity_part_name(FidelityPart p);  // "action games", "ball height", "table 7.3"
// progress of a part: done of total (trials, simulated seconds, goals);
// called from one thread at a time
using FidelityProgress = std::function<void(FidelityPart, double done, double total)>;

struct FidelityReport {
  FidelityOptions options;
  FidelityConfig config;           // the targets judged against
  int goals = 10;                  // Table 7.3's goals played for
  std::vector<GameResult> games;   // by rod (in options.rods' order), then GameKind
  BallHeightStats height;
  std::vector<Table73Run> table73;
  std::vector<FidelityRow> rows;   // every figure, judged, part by part

  TargetCount count() const;
};

// plays the three parts. Throws ConfigError when fidelity.json's LockFast
// bounds are not speed-class bounds of games.json, or a table file is bad
FidelityReport run_fidelity(const FidelityInputs& inputs, const FidelityOptions& options,
                            const FidelityProgress& progress = {});

// the judged rows of each part (pure)
std::vector<FidelityRow> action_game_rows(const GameResult& result, const FidelityConfig& c);
std::vector<FidelityRow> ball_height_rows(const BallHeightStats& stats, const FidelityConfig& c);
std::vector<FidelityRow> table73_rows(const Table73Run& run, const FidelityConfig& c);

// the trials a game plays for `trials` per game: LockFast plays that many in
// each of its speed classes, since Fig. 7.1 is one rate per class, and a rate
// of 15 balls moves 7 points with one ball
int action_game_trials(const GameConfig& games, GameKind kind, int trials);

// ConfigError naming fidelity.json's key unless slow_below and fast_above
// are bounds of games.json's speed classes
void check_speed_classes(const FidelityConfig& c, const GameConfig& games);

}  // namespace kicker
