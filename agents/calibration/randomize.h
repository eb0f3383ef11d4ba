// Domain randomization for `kicker train --randomize F`: the overlay kicker
// fit wrote holds, under "_fit", each fitted value with its uncertainty and
// the default it was fitted from; every env of the training draws its own
// table from them (a normal distribution per value, cut at `cut` σ, and a
// positive value kept at least `floor` times itself), so that a pretrained
// table does not overfit one guess of the real table.
//
// How wide a value is drawn (RandomizeAcross):
//   Fit     its fitted σ only: the fitted table itself, as uncertain as the
//           recording leaves it;
//   Tables  also another table's difference: σ² = σ_fit² + (value −
//           default)². A table is assumed to differ from the fitted one as
//           much as the fitted one differed from the defaults (the
//           literature's values): the one table-to-table difference the fit
//           has measured, so a pretrained table also serves a table it was
//           not fitted to.
#pragma once

#include <cstdint>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "kicker/env/world/config_overlay.h"

namespace kicker {

enum class RandomizeAcross { Fit, Tables };

// "fit" | "tables"; std::invalid_argument otherwise
RandomizeAcross parse_randomize_across(const std::string& name);

struct RandomizedParam {
  std::string file, key;  // "table.json", "rods.defender.slide_speed"
  int index = -1;         // element of an array value
  bool integer = false;
  double value = 0;
  double sigma = 0;       // the σ drawn with (RandomizeAcross)
};

// the "_fit" notes of a fit's overlay, each σ as `across` says; ConfigError
// naming the overlay's file and key when they are missing or malformed (a
// note without "default" under Tables), or name a key the overlay does not
// set
std::vector<RandomizedParam> randomized_params(const ConfigOverlay& fit, RandomizeAcross across);
// one draw: the fit's overlay with every parameter drawn
ConfigOverlay draw_overlay(const ConfigOverlay& fit, const std::vector<RandomizedParam>& params, std::mt19937_64& rng,
                           double cut, double floor);
// draws until `accept` takes a draw: it throws ConfigError for a table the
// configs refuse (a value drawn below a key's range), so the draws follow
// the normal distributions cut to the tables the configs accept. After
// `attempts` refusals the last ConfigError is thrown, saying how many.
void draw_accepted(const ConfigOverlay& fit, const std::vector<RandomizedParam>& params, std::mt19937_64& rng,
                   double cut, double floor, int attempts, const std::function<void(const ConfigOverlay&)>& accept);

}  // namespace kicker
