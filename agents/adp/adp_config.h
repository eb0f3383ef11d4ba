// AdpConfig: the numbers of the ADP agent (thesis §4.2, §5.3, §7.2; SPEC §6),
// loaded from configs/adp.json and saved with every table: the discount γ,
// the well-learned thresholds N_e of the exploration function per module,
// which opponent model weights the counts (Blocked: plain counts; Dynamic:
// recent transitions weigh more), and the planner's tolerances.
#pragma once

#include <array>
#include <filesystem>
#include <optional>
#include <string_view>

#include <nlohmann/json.hpp>

#include "kicker/env/mdp/mdp_module.h"
#include "kicker/env/world/json_config.h"

namespace kicker {

enum class Weighting : std::uint8_t { Blocked, Dynamic };
// what a pair below its well-learned threshold is assumed to do
//   Optimistic — the thesis's exploration function: it scores or reaches
//                its target (normalized_model.h)
//   Statistics — its own counts, filled up to the threshold with the
//                pooled outcomes of the same action from the rod's other
//                states (the thesis's §8.2: initialize from the
//                statistics of what is known); optimistic only while the
//                pool itself is below the threshold
enum class Untried : std::uint8_t { Optimistic, Statistics };
const char* untried_name(Untried u);  // "optimistic", "statistics"
std::optional<Untried> untried_from_name(std::string_view name);
const char* weighting_name(Weighting w);  // "blocked", "dynamic"
std::optional<Weighting> weighting_from_name(std::string_view name);

struct AdpConfig {
  double gamma = 0.95;
  // N_e per module, indexed by Module
  std::array<int, kNumModules> well_learned{20, 10, 5, 3};
  Weighting weighting = Weighting::Blocked;
  Untried untried = Untried::Optimistic;
  struct Dynamic {
    int opponent_recent = 10;            // Opponent module: the last n transitions of a start state...
    double opponent_recent_mass = 0.3;   // ...share this much of its probability mass
    std::array<double, 3> kick_recent_mass{0.15, 0.10, 0.05};  // kick modules: newest, second, third
    int curiosity_kicks = 4;             // kick actions tried on a stranger, in Blocked-utility order
  } dynamic;
  struct Planner {
    bool exact_evaluation = true;  // "exact": LU of the policy's system; "sweeps": Gauss–Seidel
    double tolerance = 1e-9;  // sweeps converged: largest utility change below this
    int max_sweeps = 2000;    // per evaluation
    int max_iterations = 200; // evaluation + improvement rounds per solve
  } planner;
  double epsilon = 0;  // ε-exploration (§8.2): a random applicable action with this probability

  int threshold(Module m) const { return well_learned[static_cast<int>(m)]; }
  // how many recent transitions a row of module m keeps (0: none)
  int recent_capacity(Module m) const;

  static AdpConfig load(const std::filesystem::path& file);
  static AdpConfig read(const JsonConfig::Node& node);
  nlohmann::json to_json() const;  // the same keys as the file
};

}  // namespace kicker
