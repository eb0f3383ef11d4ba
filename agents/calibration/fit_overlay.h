// FittedParam and the overlay `kicker fit` writes: each fitted value placed
// at its config key (as a ConfigOverlay: only values the defaults have), and
// under "_fit" the value's uncertainty, what was measured and the data it
// came from — what `kicker train --randomize` draws from.
//
//   "_fit": {"table.json": {"rods.defender.slide_speed": {"value": 0.78, "sigma": 0.01, ...}}}
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace kicker {

struct FittedParam {
  std::string name;        // what was fitted ("rolling deceleration")
  std::string file;        // the config it goes to ("table.json")
  std::string key;         // dotted key in it ("contacts.ball_field.friction")
  int index = -1;          // the element, when the key's value is an array
  bool integer = false;    // an integer key (rounded)
  double value = 0;        // in the config's unit
  double sigma = 0;
  double default_value = 0;
  std::string measured;    // the measurement behind it, with its unit ("0.131 ± 0.004 m/s² deceleration")
  std::string data;        // what it came from
};

// the overlay of `params`; `config_dir` holds the defaults the arrays are
// completed from
nlohmann::ordered_json fit_overlay(const std::vector<FittedParam>& params, const std::filesystem::path& config_dir);

// the value at `key` (and `index`) in a parsed config; throws naming the key
double config_value(const nlohmann::json& config, const std::string& key, int index);

}  // namespace kicker
