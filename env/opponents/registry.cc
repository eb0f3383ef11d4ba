#include "kicker/env/opponents/registry.h"

#include <stdexcept>

#include "kicker/env/opponents/opponent_models.h"
#include "kicker/env/opponents/tracker.h"

namespace kicker {

const std::vector<std::string>& opponent_names() {
  static const std::vector<std::string> names{"clear", "centered", "blocked", "dynamic", "tracker"};
  return names;
}

bool is_scripted_opponent(const std::string& name) {
  return name == "clear" || name == "centered" || name == "blocked" || name == "dynamic";
}

namespace {
[[noreturn]] void unknown(const std::string& name) {
  std::string known;
  for (const std::string& n : opponent_names()) known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown opponent '" + name + "' (known: " + known + ")");
}
}  // namespace

std::unique_ptr<ScriptedOpponent> make_scripted_opponent(const std::string& name,
                                                         const OpponentProfile& profile,
                                                         const TableConfig& table,
                                                         const WorldModelConfig& world,
                                                         const ActionConfig& actions,
                                                         std::uint64_t player_seed) {
  if (name == "clear") return std::make_unique<ClearOpponent>(table, world, actions, profile, player_seed);
  if (name == "centered")
    return std::make_unique<CenteredOpponent>(table, world, actions, profile, player_seed);
  if (name == "blocked")
    return std::make_unique<BlockedOpponent>(table, world, actions, profile, player_seed);
  if (name == "dynamic")
    return std::make_unique<DynamicOpponent>(table, world, actions, profile, player_seed);
  unknown(name);
}

std::unique_ptr<OpponentPolicy> make_opponent(const std::string& name, const OpponentProfile& profile,
                                              const TableConfig& table, const WorldModelConfig& world,
                                              const ActionConfig& actions, std::uint64_t player_seed) {
  if (name == "tracker") return std::make_unique<Tracker>(table);
  return make_scripted_opponent(name, profile, table, world, actions, player_seed);
}

std::filesystem::path opponent_profile_path(const std::string& name,
                                            const std::filesystem::path& config_dir) {
  return config_dir / "opponents" / (name + ".json");
}

OpponentConfigs OpponentConfigs::load(const std::string& name, const std::filesystem::path& config_dir) {
  if (name != "tracker" && !is_scripted_opponent(name)) unknown(name);
  OpponentConfigs c{TableConfig::load(config_dir / "table.json"),
                    WorldModelConfig::load(config_dir / "world.json"),
                    ActionConfig::load(config_dir / "actions.json"), OpponentProfile{}};
  if (is_scripted_opponent(name)) c.profile = OpponentProfile::load(opponent_profile_path(name, config_dir));
  return c;
}

std::unique_ptr<ScriptedOpponent> make_scripted_opponent(const std::string& name,
                                                         const std::filesystem::path& config_dir,
                                                         std::uint64_t player_seed) {
  if (!is_scripted_opponent(name)) unknown(name);
  OpponentConfigs c = OpponentConfigs::load(name, config_dir);
  return make_scripted_opponent(name, c.profile, c.table, c.world, c.actions, player_seed);
}

std::unique_ptr<OpponentPolicy> make_opponent(const std::string& name,
                                              const std::filesystem::path& config_dir,
                                              std::uint64_t player_seed) {
  OpponentConfigs c = OpponentConfigs::load(name, config_dir);
  return make_opponent(name, c.profile, c.table, c.world, c.actions, player_seed);
}

}  // namespace kicker
