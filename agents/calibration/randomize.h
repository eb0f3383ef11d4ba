// Domain randomization for `kicker train --randomize F`: the overlay kicker
// fit wrote holds, under "_fit", each fitted value with its uncertainty;
// every env of the training draws its own table from them (a normal
// distribution per value, cut at `cut` σ, and a positive value kept at
// least `floor` times itself), so that a
// pretrained table does not overfit one guess of the real table.
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "kicker/env/world/config_overlay.h"

namespace kicker {

struct RandomizedParam {
  std::string file, key;  // "table.json", "rods.defender.slide_speed"
  int index = -1;         // element of an array value
  bool integer = false;
  double value = 0, sigma = 0;
};

// the "_fit" notes of a fit's overlay; ConfigError naming the overlay's file
// and key when they are missing or malformed, or name a key the overlay
// does not set
std::vector<RandomizedParam> randomized_params(const ConfigOverlay& fit);
// one draw: the fit's overlay with every parameter drawn
ConfigOverlay draw_overlay(const ConfigOverlay& fit, const std::vector<RandomizedParam>& params, std::mt19937_64& rng,
                           double cut, double floor);

}  // namespace kicker
