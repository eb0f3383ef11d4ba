// A foreign table for the recovery tests: the virtual table run with
// physics the test chooses (an overlay of the world's configs only), the
// hardware runner running the calibration routine on it as the robot would
// (a simulated person rolling and laying the ball), recorded with --record,
// then `kicker fit` on the recording. Everything is the real command line:
// kicker virtual-table --selector calibration --hand --world-overlay F
// --record DIR, kicker fit.
#pragma once

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "kicker/env/world/config_overlay.h"

namespace kicker::test {

namespace fs = std::filesystem;

inline fs::path scratch(const std::string& name) {
  fs::path p = fs::temp_directory_path() / ("kicker_calibration_" + name + "_" + std::to_string(std::random_device{}()));
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

// runs a kicker subcommand with `args` (argv after the subcommand's name)
inline int run_command(int (*cmd)(int, char**), std::vector<std::string> args) {
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  return cmd(static_cast<int>(argv.size()), argv.data());
}

inline void write_json(const fs::path& f, const nlohmann::json& j) { std::ofstream(f) << j.dump(2); }

inline nlohmann::json read_json(const fs::path& f) {
  std::ifstream in(f);
  return nlohmann::json::parse(in);
}

// records `minutes` of the calibration routine (kicker run --selector
// calibration, configs/calibration_routine.json changed by the overlay
// `routine` when it is not empty) on the virtual table changed by `world`,
// a simulated person beside it (--hand), into dir/recording
inline fs::path record_foreign(const fs::path& dir, const nlohmann::json& world, double minutes, int seed,
                               const nlohmann::json& routine = nlohmann::json::object()) {
  write_json(dir / "foreign.json", world);
  const fs::path rec = dir / "recording";
  std::vector<std::string> args = {"--selector", "calibration", "--hand", "--minutes", std::to_string(minutes),
                                   "--seed", std::to_string(seed), "--world-overlay",
                                   (dir / "foreign.json").string(), "--record", rec.string(), "--json"};
  // as `kicker --overlay` would apply it
  std::vector<ConfigOverlay> overlays;
  if (!routine.empty())
    overlays.push_back(ConfigOverlay::parse(nlohmann::json{{"calibration_routine.json", routine}}.dump(), "routine.json"));
  ScopedOverlays scope(std::move(overlays));
  const int rc = run_command(cli::cmd_virtual_table, args);
  EXPECT_EQ(rc, 0);
  return rec;
}

// the value kicker fit put at `key` of `file` ("_fit" notes), or NaN
inline double fitted(const nlohmann::json& overlay, const std::string& file, const std::string& key) {
  if (!overlay.contains("_fit") || !overlay["_fit"].contains(file) || !overlay["_fit"][file].contains(key))
    return std::nan("");
  return overlay["_fit"][file][key]["value"].get<double>();
}

// what a fit of the calibration routine must recover of the foreign table
// `foreign`: each value within 10 % (the walls' only when `walls`: half a
// minute has too few bounces), the slide speeds this table's travels cannot
// show left unfitted, the camera latency in cycles exactly
inline void expect_recovered(const nlohmann::json& fit, const nlohmann::json& foreign, bool walls) {
  const nlohmann::json& t = foreign["table.json"];
  auto expect_within = [&](const std::string& key, double truth) {
    const double v = fitted(fit, "table.json", key);
    EXPECT_NEAR(v, truth, 0.1 * truth) << key << " fitted " << v << ", the foreign table's " << truth;
  };
  expect_within("contacts.ball_field.friction[2]", t["contacts"]["ball_field"]["friction"][2].get<double>());
  if (walls) expect_within("contacts.ball_wall.solref[1]", t["contacts"]["ball_wall"]["solref"][1].get<double>());
  for (const char* rod : {"goalkeeper", "defender", "midfield", "attacker"})
    expect_within(std::string("rods.") + rod + ".slide_accel", t["rods"][rod]["slide_accel"].get<double>());
  expect_within("rods.defender.slide_speed", t["rods"]["defender"]["slide_speed"].get<double>());
  for (const char* rod : {"goalkeeper", "midfield", "attacker"})
    EXPECT_TRUE(std::isnan(fitted(fit, "table.json", std::string("rods.") + rod + ".slide_speed"))) << rod;
  expect_within("rotary.speed", t["rotary"]["speed"].get<double>());
  EXPECT_EQ(fitted(fit, "sim.json", "camera.latency_cycles"), foreign["sim.json"]["camera"]["latency_cycles"].get<double>());
}

}  // namespace kicker::test
