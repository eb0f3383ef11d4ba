// PlayStats: what happened in a run of MdpEnv games (training or
// evaluation): goals, time, kicks and transitions, with the thesis's
// measures — goals per simulated hour and Table 7.3's time and kicks to
// score 10.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include "kicker/env/gym/mdp_env.h"

namespace kicker {

struct PlayStats {
  std::int64_t games = 0;        // episodes finished (a goal or the time limit)
  std::int64_t goals_for = 0, goals_against = 0, truncated = 0;
  std::int64_t goals_overruled = 0;  // perceived goals the simulation did not confirm (MdpEnv)
  std::int64_t decisions = 0, kicks = 0;
  double sim_seconds = 0;
  double dead_seconds = 0;  // of sim_seconds: dead balls waiting for their serve (MdpEnv)
  // the time-of-possession rule (MdpEnv's referee): the robot's violations,
  // the opponent's, and the longest the robot kept the ball in one zone (s)
  std::int64_t possession_lost = 0, possession_won = 0;
  double longest_possession = 0;
  std::array<std::int64_t, kNumModules> transitions{};  // by module, credited ones included
  std::int64_t credited = 0;
  std::array<std::int64_t, kNumMdpStates> visits{};     // states entered

  // one step's transitions and its end (terminated/truncated) into the totals
  void add_step(const MdpStepResult& r);
  // an episode that ended (or was cut off) with the info of its last step
  void add_episode(const MdpInfo& info, bool truncated_episode);
  void merge(const PlayStats& o);

  std::int64_t total_transitions() const;
  double hours() const { return sim_seconds / 3600.0; }
  double goals_for_per_hour() const { return hours() > 0 ? static_cast<double>(goals_for) / hours() : 0; }
  double goals_against_per_hour() const { return hours() > 0 ? static_cast<double>(goals_against) / hours() : 0; }
  // Table 7.3: seconds of live play and kicks per 10 goals scored (0 if
  // none). A dead ball's wait for its serve is left out: on the real table
  // a person passes a ball nobody can play at once, while MdpEnv waits
  // stall_seconds to be sure it is dead
  double live_seconds() const { return sim_seconds - dead_seconds; }
  double seconds_to_score_10() const;
  double kicks_to_score_10() const;

  nlohmann::json to_json() const;
  // as flat string pairs for a table's [info] section, and back
  std::map<std::string, std::string> to_info(const std::string& prefix) const;
  static PlayStats from_info(const std::map<std::string, std::string>& info, const std::string& prefix);
};

}  // namespace kicker
