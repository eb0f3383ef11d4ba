// What the action-level fit's tests share: the eight games played on a
// foreign table in simulation (as `kicker game NAME --json` writes them) or
// on the foreign virtual table through the hardware runner (`kicker
// virtual-table --game NAME --json`), `kicker fit --games` run under
// overlays, and the games' summed rate mismatch against the foreign table
// on fresh seeds, before and after the fit.
#pragma once

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "foreign_table.h"
#include "kicker/agents/calibration/action_fit.h"
#include "kicker/agents/calibration/calibration_config.h"
#include "kicker/env/games/game_table.h"
#include "kicker/env/world/config_overlay.h"
#include "kicker/env/world/paths.h"

namespace kicker::test {

inline ConfigOverlay overlay_of(const nlohmann::json& j, const std::string& name) {
  return ConfigOverlay::parse(j.dump(), name);
}

// the configured games (configs/calibration.json "contacts.games"), the defender's
inline std::vector<RecordedGame> defender_games() {
  std::vector<RecordedGame> out;
  for (const std::string& name : CalibrationConfig::load(data_path("configs/calibration.json")).contacts.games) {
    RecordedGame g;
    g.kind = *game_from_name(name);
    g.rod = RodRole::Defender;
    out.push_back(g);
  }
  return out;
}

// the games played in simulation on `world` (env/games), `trials` each,
// game k seeded seed + k, each written as dir/NAME.json
inline void play_foreign_games(const fs::path& dir, const nlohmann::json& world, int trials, std::uint64_t seed) {
  fs::create_directories(dir);
  GameTableConfig tc;
  GameConfig gc;
  {
    ScopedOverlays scope({overlay_of(world, "foreign.json")});
    tc.sim = SimConfig::load(data_path("configs/sim.json"));
    tc.world = WorldModelConfig::load(data_path("configs/world.json"));
    tc.actions = ActionConfig::load(data_path("configs/actions.json"));
    gc = GameConfig::load(data_path("configs/games.json"));
  }
  const std::vector<RecordedGame> games = defender_games();
  for (std::size_t k = 0; k < games.size(); ++k) {
    GameTable table(tc);
    GameOptions o;
    o.kind = games[k].kind;
    o.rod = RodRole::Defender;
    o.trials = trials;
    o.seed = seed + k;
    std::ofstream(dir / (std::string(game_name(o.kind)) + ".json")) << play_game(table, gc, o).to_json().dump(2);
  }
}

// the games recorded on the virtual table changed by `world`, through the
// hardware runner: kicker virtual-table --selector decision-tree --game NAME --rod defender --trials
// N --seed S+k --world-overlay F --json, each into dir/NAME.json
inline void record_foreign_games(const fs::path& dir, const nlohmann::json& world, int trials, std::uint64_t seed) {
  fs::create_directories(dir);
  write_json(dir.parent_path() / "games_world.json", world);
  const std::vector<RecordedGame> games = defender_games();
  for (std::size_t k = 0; k < games.size(); ++k) {
    const std::string name = game_name(games[k].kind);
    std::stringstream captured;
    std::streambuf* saved = std::cout.rdbuf(captured.rdbuf());
    const int rc = run_command(cli::cmd_virtual_table,
                               {"--selector", "decision-tree", "--game", name, "--rod", "defender", "--trials", std::to_string(trials), "--seed",
                                std::to_string(seed + k), "--world-overlay",
                                (dir.parent_path() / "games_world.json").string(), "--json"});
    std::cout.rdbuf(saved);
    ASSERT_EQ(rc, 0) << name;
    std::ofstream(dir / (name + ".json")) << captured.str();
  }
}

// kicker fit `args` --out dir/fit.json with the active overlays `base` and
// the calibration config changed by `calibration`; the fitted overlay
inline nlohmann::json fit_contacts_cli(const fs::path& dir, std::vector<std::string> args,
                                       const nlohmann::json& calibration,
                                       const nlohmann::json& base = nlohmann::json::object()) {
  std::vector<ConfigOverlay> overlays;
  if (!base.empty()) overlays.push_back(overlay_of(base, "base.json"));
  if (!calibration.empty()) overlays.push_back(overlay_of({{"calibration.json", calibration}}, "calibration.json"));
  ScopedOverlays scope(std::move(overlays));
  args.push_back("--out");
  args.push_back((dir / "fit.json").string());
  EXPECT_EQ(run_command(cli::cmd_fit, args), 0);
  return read_json(dir / "fit.json");
}

// the "_fit" note of the contact parameter called `name`
inline nlohmann::json fitted_contact(const nlohmann::json& fit, const std::string& name) {
  for (auto& [file, keys] : fit["_fit"].items())
    for (auto& [key, note] : keys.items())
      if (note.contains("name") && note["name"] == name) return note;
  return nullptr;
}

// the configured games' rates in simulation under `overlays`, `trials`
// each, game k seeded seed + k
inline std::vector<double> rates_under(std::vector<ConfigOverlay> overlays, int trials, std::uint64_t seed) {
  ScopedOverlays scope(std::move(overlays));
  const CalibrationConfig c = CalibrationConfig::load(data_path("configs/calibration.json"));
  const ActionGameSim sim(data_path("configs"), {}, c.contacts.params);
  return sim.rates(sim.defaults(), defender_games(), trials, seed);
}

struct Mismatch {
  double defaults = 0, fitted = 0;
};

inline double summed_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0;
  for (std::size_t k = 0; k < a.size(); ++k) s += std::abs(a[k] - b[k]);
  return s;
}

// the games' summed rate mismatch against `world` on fresh seeds: with the
// overlay `base` alone (the defaults of the contact parameters) and with
// `fit` on top
inline Mismatch fresh_mismatch(const nlohmann::json& fit, const nlohmann::json& world, int trials, std::uint64_t seed,
                               const nlohmann::json& base = nlohmann::json::object()) {
  const std::vector<double> truth = rates_under({overlay_of(world, "foreign.json")}, trials, seed);
  std::vector<ConfigOverlay> before;
  if (!base.empty()) before.push_back(overlay_of(base, "base.json"));
  std::vector<ConfigOverlay> after = before;
  after.push_back(overlay_of(fit, "fit.json"));
  const std::vector<double> d = rates_under(before, trials, seed), f = rates_under(after, trials, seed);
  for (std::size_t k = 0; k < truth.size(); ++k)
    std::printf("  %-16s foreign %.3f, defaults %.3f, fitted %.3f\n", game_name(defender_games()[k].kind), truth[k],
                d[k], f[k]);
  return {summed_difference(d, truth), summed_difference(f, truth)};
}

}  // namespace kicker::test
