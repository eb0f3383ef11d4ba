// console_info: what the console's page needs once to draw (GET /api/info):
// the table's geometry (field, goals, rods and figures, ball), every MDP
// state with a place on the field for the policy view (thesis Fig. 7.5:
// a state of a robot rod sits at that rod, in its band and y-region), the
// action names, the opponent models and the controls this command offers.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "kicker/env/mdp/mdp_model.h"
#include "kicker/env/world/table_config.h"

namespace kicker {

struct ConsoleFacts {
  std::string command;              // "virtual-table", "run", ...
  std::string player;               // the table file or the baseline
  std::vector<std::string> controls;  // the commands offered (console_request.h)
  bool has_truth = false;           // the true ball is shown (the virtual table)
};

nlohmann::json console_info(const TableConfig& table, const MdpModel& model, const ConsoleFacts& facts);

}  // namespace kicker
