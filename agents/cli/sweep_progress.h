// The sweep (agents/training/sweep.h) of `kicker train --sweep` and
// `kicker curve --sweep`, run with its progress bar: pairs well learned of
// those reachable, simulated hours and transitions.
#pragma once

#include <functional>

#include "kicker/agents/training/sweep.h"

namespace kicker::cli {

// a Sweep for the Trainer options' envs, threads and seed, with the
// configs named by --adp and --sweep-config
Sweep make_sweep(const MdpEnvConfig& env, const AdpConfig& adp, const std::filesystem::path& sweep_config,
                 const TrainOptions& o);

// runs `sweep` to its end, or until `go_on` returns false after a round
void run_sweep_with_progress(Sweep& sweep, const std::string& opponent, const std::function<bool()>& go_on = {});

}  // namespace kicker::cli
