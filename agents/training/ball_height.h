// The ball's height in full play: how often, how high and how long the true
// ball leaves the playing surface while MdpEnv plays random legal actions
// against a scripted opponent, watched every 20 ms control cycle through
// MdpEnv's cycle observer. A real ball rolls on the field; the simulated
// one must not be lifted by kicks (docs/fidelity.md). Heights are of the
// ball's centre (m); it rests at its radius.
#pragma once

#include <array>

#include <cstdint>
#include <functional>
#include <vector>

#include <nlohmann/json.hpp>

#include "kicker/agents/training/play_stats.h"
#include "kicker/env/gym/mdp_env.h"

namespace kicker {

// counts excursions of a condition: one starts at a sample where it holds
// after one where it did not, and lasts until a sample where it does not
class ExcursionCounter {
 public:
  // true when this sample starts an excursion
  bool add(bool holds) {
    const bool starts = holds && !inside_;
    inside_ = holds;
    count_ += starts;
    return starts;
  }
  std::int64_t count() const { return count_; }
  bool inside() const { return inside_; }

 private:
  bool inside_ = false;
  std::int64_t count_ = 0;
};

// excursions above `threshold` in a series of heights (a height equal to the
// threshold is not above it)
std::int64_t count_excursions(const std::vector<double>& heights, double threshold);

struct BallHeightOptions {
  double minutes = 20;  // simulated minutes of play, at least (shared by the envs)
  std::uint64_t seed = 1;
  int envs = 4;         // env i plays its share seeded from (seed, i): results do not depend on threads
  int threads = 2;
  double low_height = 0.03;     // cycles above this are counted (m)
  double flight_height = 0.05;  // excursions above this are flights (m)
  double high_height = 0.12;    // excursions above this, or out of play, are events (m)
};

struct BallHeightStats {
  std::int64_t cycles = 0;            // control cycles watched
  double seconds = 0;                 // their simulated time
  std::int64_t cycles_above_low = 0;  // ball centre above low_height
  std::int64_t flights = 0;           // excursions above flight_height
  std::int64_t high_or_out = 0;       // excursions above high_height or out of play
  double max_height = 0;              // highest ball centre seen (m)
  PlayStats play;                     // the games: goals, overruled goals, kicks

  double low_fraction() const;
  double flights_per_minute() const;
  double high_or_out_per_hour() const;
  // perceived goals (confirmed or overruled) and the share overruled (0 if none)
  std::int64_t perceived_goals() const { return play.goals_for + play.goals_against + play.goals_overruled; }
  double overruled_share() const;
  void merge(const BallHeightStats& o);
  nlohmann::json to_json() const;
};

// watches one env's cycles (MdpEnv::set_cycle_observer)
class BallHeightWatch {
 public:
  BallHeightWatch(const BallHeightOptions& options, double control_period);
  void observe(const SimTable& sim);
  BallHeightStats& stats() { return stats_; }

 private:
  double low_, flight_, high_, period_;
  ExcursionCounter flights_, events_;
  BallHeightStats stats_;
  // KICKER_HEIGHT_TRACE=1: each high or out event is printed with the
  // cycles before it
  bool trace_ = false;
  std::array<BallState, 40> recent_{};
  std::int64_t seen_ = 0;
};

// plays options.minutes of random legal actions on `env` (its opponent as
// configured) over options.envs envs and threads; `progress(seconds)` with
// the simulated seconds played so far, from one thread at a time
BallHeightStats measure_ball_height(const MdpEnvConfig& env, const BallHeightOptions& options,
                                    const std::function<void(double)>& progress = {});

}  // namespace kicker
