// The action-level fit of `kicker fit --games`: contact parameters (the
// ball–figure and ball–field friction, the figures' restitution, the rotary
// drives' torque scale; configs/calibration.json "contacts") chosen so that
// the action games of thesis §6.2.2, played in simulation (env/games, in
// process, with the candidate values as an overlay on top of the other
// fitted values), reproduce the outcome rates recorded on a table (kicker
// run|virtual-table --game NAME --json, or kicker game --json: the same
// JSON). The objective, the summed absolute difference of the games' main
// rates (successes / trials), is noisy in the parameters (each rate a count
// of trials): it is made deterministic with common random numbers (the same
// seeds at every evaluation) and minimised by a derivative-free optimizer
// (NLopt). Each value's uncertainty comes from the rates' sensitivity to it
// (central differences, the same seeds) and their binomial variances.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "kicker/agents/calibration/calibration_config.h"
#include "kicker/agents/calibration/estimate.h"
#include "kicker/agents/calibration/fit_overlay.h"
#include "kicker/env/games/action_games.h"

namespace kicker {

// one game as recorded: its kind and rod, and the counts of its JSON
struct RecordedGame {
  GameKind kind = GameKind::LockFast;
  RodRole rod = RodRole::Defender;
  int trials = 0, successes = 0;
  std::uint64_t seed = 0;
  std::string file;
  double rate() const { return trials > 0 ? static_cast<double>(successes) / trials : 0.0; }
};

// the games' JSON outputs: files, or directories whose every *.json is one;
// ConfigError naming the file for one that is not a game's output
std::vector<RecordedGame> load_recorded_games(const std::vector<std::filesystem::path>& paths);
// `recorded` in the order of `games` (names), one each; ConfigError naming
// what is missing or repeated
std::vector<RecordedGame> games_in_order(const std::vector<RecordedGame>& recorded,
                                         const std::vector<std::string>& games);

// the action games in simulation with candidate contact parameters: the
// configs of `config_dir` under the active overlays and `base` (the other
// values already fitted), then the candidate's values
class ActionGameSim {
 public:
  ActionGameSim(std::filesystem::path config_dir, std::vector<FittedParam> base,
                std::vector<CalibrationConfig::ContactParam> params);
  // the main rate of each of `games` (kind and rod; counts ignored), `trials`
  // trials each, game k seeded seed + k, with params[i] at values[i]
  std::vector<double> rates(const std::vector<double>& values, const std::vector<RecordedGame>& games, int trials,
                            std::uint64_t seed) const;
  // the overlay of base and `values` (what the fit writes)
  std::vector<FittedParam> with(const std::vector<double>& values) const;
  // the params' values under the active overlays and base (the start)
  std::vector<double> defaults() const;

 private:
  std::filesystem::path config_dir_;
  std::vector<FittedParam> base_;
  std::vector<CalibrationConfig::ContactParam> params_;
};

// Σ |simulated − recorded rate|
double rate_mismatch(const std::vector<double>& simulated, const std::vector<RecordedGame>& recorded);

struct ContactFit {
  std::vector<Estimate> values;            // by params, in their units
  std::vector<double> start;               // the values the fit started from
  std::vector<double> rates_start, rates_fitted;  // the fit's own seeds
  double mismatch_start = 0, mismatch_fitted = 0;
  int evaluations = 0;
  std::string stop;                        // NLopt's result
};

// minimises the rates' mismatch; `progress(evaluation, mismatch, best)` after each evaluation
ContactFit fit_contacts(const ActionGameSim& sim, const std::vector<RecordedGame>& recorded,
                        const CalibrationConfig::Contacts& config,
                        const std::function<void(int, double, double)>& progress = {});

}  // namespace kicker
