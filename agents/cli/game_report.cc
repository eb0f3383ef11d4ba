#include "game_report.h"

#include <cstdio>

#include "cli_args.h"

namespace kicker::cli {

RodRole rod_from_name(const std::string& s, const std::string& command) {
  for (int r = 0; r < kRodsPerTeam; ++r)
    if (s == rod_role_name(static_cast<RodRole>(r))) return static_cast<RodRole>(r);
  throw UsageError("kicker " + command + ": --rod must be goalkeeper, defender, midfield or attacker, not '" + s + "'");
}

void print_game_result(const GameResult& r, bool speed_classes) {
  const GameKind kind = r.options.kind;
  std::printf("%s on the %s: %d trials, %d successes (%.1f%%)", game_name(kind), rod_role_name(r.options.rod),
              r.trials, r.successes, 100 * r.rate());
  if (r.not_started) std::printf(", %d not started (no lock)", r.not_started);
  std::printf("\n");
  for (auto& [name, n] : r.outcomes) std::printf("  %-18s %d\n", name.c_str(), n);
  if (speed_classes || kind == GameKind::LockFast)
    for (const SpeedClassCount& s : r.speed_classes)
      std::printf("  %-14s %3d/%-3d %5.1f%%\n", s.label.c_str(), s.successes, s.trials,
                  s.trials ? 100.0 * s.successes / s.trials : 0.0);
  if (kind == GameKind::Touch)
    std::printf("  Touch %d success / %d failure; LockSlow %d success / %d failure, %d without a chance"
                " (thesis: 76/3, 29/11)\n",
                r.touch_success, r.touch_failure, r.lockslow_success, r.lockslow_failure, r.lockslow_no_chance);
  if (r.mean_kick_speed > 0) std::printf("  mean kick speed %.2f m/s\n", r.mean_kick_speed);
}

}  // namespace kicker::cli
