// Hand: the person beside the virtual table during the calibration routine
// (kicker virtual-table --hand, configs/hand.json): the opponent's figures
// lifted (LiftedOpponent), the ball rolled by hand from a side wall across
// the field whenever the robot's figures are all up — the free rolls and
// wall bounces `kicker fit` needs — and laid still in front of the kicking
// rod whenever that rod waits wound up (the others up) — the kicks that
// time the camera — as an operator does on a real table. Seeded; it acts on
// the simulated table only, after each period.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <random>

#include "kicker/env/sim/sim_table.h"
#include "kicker/env/world/opponent_policy.h"

namespace kicker {

struct HandConfig {
  double up_tolerance = 0.15;  // rad from horizontal
  double settle = 0.3;         // s the figures are up before a roll
  double interval = 2.5;       // s between rolls
  double min_interval = 1.0;   // s: a still ball is rolled again after this
  double still_speed = 0.02;   // m/s
  double edge_gap = 0.003;     // m inside the side wall's raised strip
  std::array<double, 2> x_range{-0.45, 0.45};      // m
  double angle_spread = 0.5;                       // rad from straight across
  std::array<double, 2> speed_range{0.6, 1.6};     // m/s
  struct Place {
    RodRole rod = RodRole::Goalkeeper;  // the kicking rod
    double wound_angle = -1.2;          // rad: its posture when it waits (mod 2π)
    double tolerance = 0.15;            // rad
    double wait = 0.4;                  // s in that posture before the ball is laid
    double interval = 1.5;              // s between two balls laid
    double dx = 0.04;                   // m ahead of the rod's axis
    double y_margin = 0.01;             // m inside the figures' reach
  } place;

  // ConfigError naming the file and key
  static HandConfig load(const std::filesystem::path& file);
};

// the opponent's figures held horizontal, its rods centred
class LiftedOpponent final : public OpponentPolicy {
 public:
  void reset(std::uint64_t) override {}
  void act(const Observation&, RodCommands& commands) override;
};

class Hand {
 public:
  Hand(const HandConfig& config, std::uint64_t seed);
  // after every control period of `sim`: a roll when it is time
  void after_period(SimTable& sim);
  int rolls() const { return rolls_; }
  int laid() const { return laid_; }

 private:
  HandConfig config_;
  std::mt19937_64 rng_;
  void roll(SimTable& sim);
  void lay(SimTable& sim);
  double up_since_ = -1;    // s: every robot figure up since (−1: not up)
  double wound_since_ = -1; // s: the kicking rod waiting since
  double last_lay_ = -1e9;
  double last_roll_ = -1e9;
  int rolls_ = 0, laid_ = 0;
};

}  // namespace kicker
