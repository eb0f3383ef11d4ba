// CalibrationConfig: how `kicker fit` cuts a recording into the segments each
// fit uses (configs/calibration.json): free ball rolls, slide speed-ups,
// hinge turns, and the simulated roll that maps a deceleration to the
// table's rolling friction.
#pragma once

#include <filesystem>
#include <cstdint>
#include <string>
#include <vector>

#include "kicker/agents/calibration/randomize.h"

namespace kicker {

struct CalibrationConfig {
  struct Ball {
    int window_frames = 25;        // frames per free-roll window
    double min_speed = 0.25;       // m/s
    double max_speed = 2.0;        // m/s
    double wall_margin = 0.06;     // m from the side walls (their raised strip)
    double end_margin = 0.1;       // m from the end walls (the corner ramps)
    double residual_factor = 1.6;  // × the median window rms: a contact in the window
    double max_gap_factor = 1.5;   // × the period: frames further apart end a window
    double up_tolerance = 0.15;    // rad: frames count only with every robot figure this near horizontal
  } ball;
  struct Axis {
    int min_cycles = 4;
    double min_distance = 0.04;    // m or rad from the target when the command is given
    double brake_margin = 0.01;    // m or rad beyond the braking distance
    double target_tolerance = 0.002;  // m or rad: a target that moves more ends the run
    double loss_scale = 0.02;      // m/s or rad/s: the Huber loss's scale
    int min_cruise_cycles = 3;     // cycles at the top speed it needs to be identified
  } slide, hinge;
  struct Wall {
    int frames = 5;                 // frames on each side of a bounce
    double impact_margin = 0.012;   // m: frames this close to the wall's contact are the impact's
    double min_normal_speed = 0.25; // m/s towards the wall
    double end_margin = 0.1;        // m from the end walls
    double residual_factor = 2.0;   // × the median line rms: not a clean bounce
    double max_gap_factor = 1.5;    // × the period: frames further apart are not consecutive
    double up_tolerance = 0.15;     // rad: frames count only with every robot figure this near horizontal
    double max_contact = 0.05;      // s between the two sides' touching the wall
    int min_bounces = 3;
  } wall;
  struct WallReference {
    double y0 = 0.15;         // m from the wall the simulated ball starts
    double seconds = 0.8;     // s simulated
    double step = 0.05;       // the damping ratio's relative step of the numeric derivative
    int bounces = 24;         // measured bounces simulated at most
    int phases = 4;           // starts per bounce, spread over one frame's travel
  } wall_reference;
  struct Latency {
    int rod = 0;                       // RodRole of the kicking rod
    int rest_frames = 8;               // frames the ball lies still before a kick
    double rest_tolerance = 0.004;     // m from their mean
    double box[2] = {0.0, 0.08};       // m: where it lies ahead of the rod's axis
    int kick_frames = 4;               // frames of the struck ball's straight track
    double min_kick_speed = 0.8;       // m/s
    double max_latency = 0.2;          // s: the contact searched this far before the start
    int min_kicks = 3;
  } latency;
  struct Randomize {
    RandomizeAcross across = RandomizeAcross::Tables;  // how wide each value is drawn (randomize.h)
    double cut_sigmas = 2.0;  // draws cut at this many σ
    double floor = 0.1;       // a positive value stays at least this fraction of itself
    int attempts = 100;       // tables drawn for one env before a refused draw is an error
  } randomize;
  // the action-level fit (kicker fit --games): contact parameters matched to
  // the action games' recorded rates
  struct ContactParam {
    std::string name;      // "ball-figure friction"
    std::string file;      // the config it goes to ("table.json")
    std::string key;       // dotted key in it
    int index = -1;        // the element, when the key's value is an array
    double lo = 0, hi = 0; // bounds
  };
  struct Contacts {
    std::vector<std::string> games{};  // game names (action_games.h), in the order played
    int trials = 40;                   // trials of each game per evaluation
    std::uint64_t seed = 7001;         // game k seeded seed + k
    std::string algorithm = "GN_DIRECT_L";  // NLopt's name
    int max_evaluations = 60;
    double initial_step = 0.25;        // of each bounds' range
    double xtol = 0.01;                // of each bounds' range
    double sensitivity_step = 0.15;    // of each bounds' range: the central differences
    std::vector<ContactParam> params{};
  } contacts;
  struct Roll {
    double speed = 1.0, x0 = -0.45, y = 0.15, seconds = 0.8;
  } roll;

  static CalibrationConfig load(const std::filesystem::path& file);
};

}  // namespace kicker
