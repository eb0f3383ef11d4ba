#include "run_report.h"

#include <algorithm>
#include <cstdio>
#include <vector>

namespace kicker::cli {

namespace {
double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
}
}  // namespace

nlohmann::ordered_json run_report(const Runner& runner) {
  const RunnerStats& s = runner.stats();
  const double hours = s.played_seconds / 3600.0;
  nlohmann::ordered_json j;
  j["played_seconds"] = s.played_seconds;
  j["cycles"] = s.cycles;
  j["boot_cycles"] = s.boot_cycles;
  j["goals_for"] = s.goals_for;
  j["goals_against"] = s.goals_against;
  j["goals_for_per_hour"] = hours > 0 ? static_cast<double>(s.goals_for) / hours : 0.0;
  j["goals_against_per_hour"] = hours > 0 ? static_cast<double>(s.goals_against) / hours : 0.0;
  j["decisions"] = s.decisions;
  j["transitions"] = s.transitions;
  j["kicks"] = s.kicks;
  j["policy_changes"] = s.policy_changes;
  j["safety_events"] = s.safety_events;
  j["safety_state"] = safety_state_name(runner.supervisor().state());
  j["player_errors"] = s.player_errors;
  j["period_s"] = runner.config().period;
  j["cycle_work_median_s"] = quantile(s.cycle_seconds, 0.5);
  j["cycle_work_p99_s"] = quantile(s.cycle_seconds, 0.99);
  j["cycle_work_max_s"] = quantile(s.cycle_seconds, 1.0);
  j["overruns"] = s.overruns;
  if (!s.period_seconds.empty()) {
    j["period_median_s"] = quantile(s.period_seconds, 0.5);
    j["period_p99_s"] = quantile(s.period_seconds, 0.99);
    j["period_max_s"] = quantile(s.period_seconds, 1.0);
  }
  return j;
}

void print_run_report(const nlohmann::ordered_json& j) {
  std::printf("played %.1f s (%lld cycles, boot %lld cycles)\n", j["played_seconds"].get<double>(),
              j["cycles"].get<long long>(), j["boot_cycles"].get<long long>());
  std::printf("goals %lld : %lld  (%.1f : %.1f per hour)\n", j["goals_for"].get<long long>(),
              j["goals_against"].get<long long>(), j["goals_for_per_hour"].get<double>(),
              j["goals_against_per_hour"].get<double>());
  std::printf("decisions %lld, transitions %lld, kicks %lld, policy changes %lld\n", j["decisions"].get<long long>(),
              j["transitions"].get<long long>(), j["kicks"].get<long long>(), j["policy_changes"].get<long long>());
  std::printf("safety events %lld (now %s), player errors %lld\n", j["safety_events"].get<long long>(),
              j["safety_state"].get<std::string>().c_str(), j["player_errors"].get<long long>());
  std::printf("cycle work: median %.2f ms, p99 %.2f ms, max %.2f ms of a %.0f ms period; %lld overruns\n",
              1e3 * j["cycle_work_median_s"].get<double>(), 1e3 * j["cycle_work_p99_s"].get<double>(),
              1e3 * j["cycle_work_max_s"].get<double>(), 1e3 * j["period_s"].get<double>(),
              j["overruns"].get<long long>());
  if (j.contains("period_median_s"))
    std::printf("period kept: median %.2f ms, p99 %.2f ms, max %.2f ms\n", 1e3 * j["period_median_s"].get<double>(),
                1e3 * j["period_p99_s"].get<double>(), 1e3 * j["period_max_s"].get<double>());
}

}  // namespace kicker::cli
