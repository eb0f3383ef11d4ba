// How `kicker fidelity` shows its report: a table grouped by part (group,
// figure, measured, target, thesis, met?) ending in "N of M targets met";
// the same as JSON, with every part's raw counts; and a compact chart of
// measured against target (one panel per rod, one for the ball height, one
// for Table 7.3), drawn with the action games' bar charts.
#pragma once

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "kicker/agents/training/fidelity.h"

namespace kicker {

std::string fidelity_text(const FidelityReport& report);
nlohmann::json fidelity_json(const FidelityReport& report);
// writes the chart as a PNG; throws std::runtime_error naming the file when
// it cannot be written
void plot_fidelity(const FidelityReport& report, const std::filesystem::path& png);

}  // namespace kicker
