// The opponent registry: scripted opponents by name, as the command line and
// the environments choose them ("--opponent blocked").
//   clear, centered, blocked, dynamic  the models of SPEC §7 (opponent_models.h),
//                                      profiles in configs/opponents/<name>.json
//   tracker                            the simple reactive player (tracker.h)
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "kicker/env/actions/action_config.h"
#include "kicker/env/opponents/opponent_profile.h"
#include "kicker/env/opponents/scripted_opponent.h"
#include "kicker/env/world/opponent_policy.h"
#include "kicker/env/world/world_model.h"

namespace kicker {

// every name make_opponent knows, the four models first
const std::vector<std::string>& opponent_names();
// the four models of SPEC §7 (not the tracker)
bool is_scripted_opponent(const std::string& name);

// one of the four models, from its parts; player_seed seeds the skills of
// the players set_player(k) brings. Unknown name → std::invalid_argument;
// a profile the model cannot use (dynamic without memory/skills) → ConfigError
std::unique_ptr<ScriptedOpponent> make_scripted_opponent(const std::string& name,
                                                         const OpponentProfile& profile,
                                                         const TableConfig& table,
                                                         const WorldModelConfig& world,
                                                         const ActionConfig& actions,
                                                         std::uint64_t player_seed = 0);
// any opponent by name, from its parts (the tracker ignores the profile)
std::unique_ptr<OpponentPolicy> make_opponent(const std::string& name, const OpponentProfile& profile,
                                              const TableConfig& table, const WorldModelConfig& world,
                                              const ActionConfig& actions,
                                              std::uint64_t player_seed = 0);

// the configs an opponent is built from, loaded from a configs directory:
// table.json, world.json, actions.json and opponents/<name>.json
struct OpponentConfigs {
  TableConfig table;
  WorldModelConfig world;
  ActionConfig actions;
  OpponentProfile profile;  // default-constructed for the tracker
  static OpponentConfigs load(const std::string& name, const std::filesystem::path& config_dir);
};
// the profile file of a model: config_dir/opponents/<name>.json
std::filesystem::path opponent_profile_path(const std::string& name, const std::filesystem::path& config_dir);

std::unique_ptr<ScriptedOpponent> make_scripted_opponent(const std::string& name,
                                                         const std::filesystem::path& config_dir,
                                                         std::uint64_t player_seed = 0);
std::unique_ptr<OpponentPolicy> make_opponent(const std::string& name,
                                              const std::filesystem::path& config_dir,
                                              std::uint64_t player_seed = 0);

}  // namespace kicker
