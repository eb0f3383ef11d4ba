// The end-of-run report of `kicker run` and `kicker virtual-table`: what
// the loop counted and how long its cycles took (median, p99, max work per
// cycle against the period), as text or JSON.
#pragma once

#include <nlohmann/json.hpp>

#include "kicker/hardware/runner/runner.h"

namespace kicker::cli {

nlohmann::ordered_json run_report(const Runner& runner);
void print_run_report(const nlohmann::ordered_json& report);

}  // namespace kicker::cli
