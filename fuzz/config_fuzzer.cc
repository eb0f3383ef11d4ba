// Fuzz target: every JSON config loader. The first byte picks the loader,
// the rest is the file, written beside a copy of configs/ so that a config
// naming another file (hardware.json → table.json) finds it. Bad input must
// end in a ConfigError naming the file (fuzz_util.h).
#include <cstdint>
#include <functional>
#include <string>
#include <utility>

#include "fuzz_util.h"
#include "kicker/agents/adp/adp_config.h"
#include "kicker/agents/training/fidelity_config.h"
#include "kicker/agents/training/sweep.h"
#include "kicker/env/actions/action_config.h"
#include "kicker/env/games/action_games.h"
#include "kicker/env/gym/mdp_env.h"
#include "kicker/env/gym/rod_env.h"
#include "kicker/env/mdp/player_config.h"
#include "kicker/env/opponents/opponent_profile.h"
#include "kicker/env/sim/sim_config.h"
#include "kicker/env/world/json_config.h"
#include "kicker/env/world/table_config.h"
#include "kicker/env/world/world_model.h"
#include "kicker/hardware/camera/camera_config.h"
#include "kicker/hardware/can/can_config.h"
#include "kicker/hardware/drives/drive_config.h"
#include "kicker/hardware/runner/runner_config.h"
#include "kicker/hardware/virtual_table/virtual_table.h"

namespace {

using Path = std::filesystem::path;

const kicker::TableConfig& shipped_table() {
  static const kicker::TableConfig t = kicker::TableConfig::load(kicker::fuzz::config_dir() / "table.json");
  return t;
}

// the loaders, in the order of the first byte (seeds: fuzz/corpus/config/)
const std::pair<const char*, std::function<void(const Path&)>> kLoaders[] = {
    {"table", [](const Path& f) { (void)kicker::TableConfig::load(f); }},
    {"sim", [](const Path& f) { (void)kicker::SimConfig::load(f); }},
    {"rod_env", [](const Path& f) { (void)kicker::RodEnvConfig::load(f); }},
    {"world", [](const Path& f) { (void)kicker::WorldModelConfig::load(f); }},
    {"actions", [](const Path& f) { (void)kicker::ActionConfig::load(f); }},
    {"games", [](const Path& f) { (void)kicker::GameConfig::load(f); }},
    {"player", [](const Path& f) { (void)kicker::PlayerConfig::load(f); }},
    {"mdp_env", [](const Path& f) { (void)kicker::MdpEnvConfig::load(f); }},
    {"opponent", [](const Path& f) { (void)kicker::OpponentProfile::load(f); }},
    {"adp", [](const Path& f) { (void)kicker::AdpConfig::load(f); }},
    {"fidelity", [](const Path& f) { (void)kicker::FidelityConfig::load(f); }},
    {"sweep", [](const Path& f) { (void)kicker::SweepConfig::load(f, shipped_table()); }},
    {"runner", [](const Path& f) { (void)kicker::RunnerConfig::load(f); }},
    {"can", [](const Path& f) { (void)kicker::CanConfig::load(f); }},
    {"drives", [](const Path& f) { (void)kicker::DrivesConfig::load(f); }},
    {"virtual_table", [](const Path& f) { (void)kicker::VirtualTableConfig::load(f); }},
    {"camera", [](const Path& f) { (void)kicker::CameraConfig::load(f); }},
    {"json", [](const Path& f) { kicker::JsonConfig::load(f).finish(); }},
};
constexpr std::size_t kCount = sizeof kLoaders / sizeof kLoaders[0];

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  (void)shipped_table();
  const auto& load = kLoaders[data[0] % kCount].second;
  const Path file = kicker::fuzz::write_input("fuzzed.json", data + 1, size - 1);
  kicker::fuzz::expect_clean(file.string(), [&] { load(file); });
  return 0;
}
