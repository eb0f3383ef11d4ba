#include "sweep_progress.h"

#include <cstdio>

#include "progress.h"

namespace kicker::cli {

Sweep make_sweep(const MdpEnvConfig& env, const AdpConfig& adp, const std::filesystem::path& sweep_config,
                 const TrainOptions& o) {
  SweepOptions so;
  so.envs = o.envs;
  so.threads = o.threads;
  so.seed = o.seed;
  return Sweep(env, adp, SweepConfig::load(sweep_config, env.sim.table), so);
}

void run_sweep_with_progress(Sweep& sweep, const std::string& opponent, const std::function<bool()>& go_on) {
  Progress bar("sweep vs " + opponent, sweep.reachable_rows(), "pairs");
  auto report = [&](const Sweep& s) {
    const PlayStats& st = s.stats();
    char note[160];
    std::snprintf(note, sizeof note, "%.2f sim h, %lld transitions", st.hours(),
                  static_cast<long long>(st.total_transitions()));
    bar.set_note(note);
    bar.set_total(s.reachable_rows());
    bar.update(s.well_learned_rows());
  };
  report(sweep);
  sweep.run([&](const Sweep& s) {
    report(s);
    return !go_on || go_on();
  });
  report(sweep);
  bar.finish();
}

}  // namespace kicker::cli
