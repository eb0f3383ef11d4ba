// Table files: what the robot has learned, on disk (thesis Appendix B's
// MdpData*.txt; SPEC §6). One readable, versioned text format that the
// trainer writes and the hardware runner loads:
//
//   kicker-mdp-table 1
//   dribble single                        the MDP's dribble form
//   [info]      key value                 provenance (opponent, seed, sim hours, ...)
//   [config]    key value                 AdpConfig, dotted keys, JSON values
//   [rewards]   key value
//   [player]    key value                 the transient rules (PlayerConfig)
//   [counts]    state action next count   N(s, a, s') > 0, by name
//   [recent]    state action next...      a recent list, oldest first
//   [policy]    state action utility      for reading only: recomputed on load
//   [end]
//
// '#' starts a comment line. Saving is atomic (write_file_atomic). Loading
// validates everything against the model of the file's dribble form and
// rejects a malformed, truncated (no [end]) or mismatched file (unknown
// state or action names, another dribble form than expected, impossible
// transitions, negative or duplicate counts, recent lists longer than the
// config keeps or naming uncounted transitions) with a ConfigError naming
// the file and line.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "kicker/agents/adp/adp_agent.h"
#include "kicker/env/mdp/player_config.h"

namespace kicker {

inline constexpr int kTableFormatVersion = 1;

// everything a table file holds besides the policy
struct TableData {
  DribbleForm form = DribbleForm::Combined;
  std::map<std::string, std::string> info;
  AdpConfig config;
  Rewards rewards;
  PlayerConfig player;
  struct Count { MdpState state; MdpAction action; MdpState next; std::int64_t n; };
  struct Recent { MdpState state; MdpAction action; std::vector<MdpState> next; };  // oldest first
  std::vector<Count> counts;
  std::vector<Recent> recent;

  // copies the counts and recent lists of an agent's table
  static TableData from_agent(const AdpAgent& agent, const PlayerConfig& player,
                              std::map<std::string, std::string> info = {});
  // puts the counts and recent lists into an agent of the same form
  void apply_to(AdpAgent& agent) const;
  // an agent of this table's config and rewards holding its counts; model:
  // of the table's form, outlives the agent
  AdpAgent make_agent(const MdpModel& model, std::uint64_t seed) const;
};

// the file's text (the agent's policy and utilities are written for reading)
std::string format_table(const TableData& data, const AdpAgent* agent = nullptr);
// writes atomically; throws std::runtime_error naming the file on failure
void save_table(const std::filesystem::path& file, const TableData& data, const AdpAgent* agent = nullptr);
// reads and validates; `expected`: reject another dribble form
TableData parse_table(const std::string& text, const std::filesystem::path& file,
                      std::optional<DribbleForm> expected = std::nullopt);
TableData load_table(const std::filesystem::path& file, std::optional<DribbleForm> expected = std::nullopt);

}  // namespace kicker
