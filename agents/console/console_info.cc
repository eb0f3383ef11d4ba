#include "kicker/agents/console/console_info.h"

#include "kicker/env/games/action_games.h"

#include <map>
#include <tuple>

#include "kicker/env/opponents/registry.h"
#include "kicker/env/world/geometry.h"

namespace kicker {

namespace {
// where a state is drawn (world frame, m); `slot` separates states drawn at
// the same place
struct Place {
  double x = 0, y = 0;
  int slot = 0;
};

double band_offset(const TableConfig& t, Band b) {
  const double lock = 0.5 * (t.bands.kickable + t.bands.lock_outer);
  if (b == Band::NegativeLock) return -lock;
  if (b == Band::PositiveLock) return lock;
  return 0;
}
}  // namespace

nlohmann::json console_info(const TableConfig& table, const MdpModel& model, const ConsoleFacts& facts) {
  nlohmann::json rods = nlohmann::json::array();
  for (int r = 0; r < kRodsPerTeam; ++r) {
    const RodTypeConfig& c = table.rods[static_cast<std::size_t>(r)];
    rods.push_back({{"name", rod_role_name(static_cast<RodRole>(r))},
                    {"x", c.x},
                    {"figures", c.figures},
                    {"spacing", c.spacing},
                    {"travel", c.travel}});
  }
  nlohmann::json geometry = {{"length", table.field.length},
                             {"width", table.field.width},
                             {"goal_width", table.field.goal_width},
                             {"goal_depth", table.field.goal_depth},
                             {"ball_radius", table.ball.radius},
                             {"figure_thickness", table.figure.thickness},
                             {"figure_width", table.figure.width},
                             {"rods", std::move(rods)},
                             {"region_width", table.regions.width},
                             {"kickable", table.bands.kickable},
                             {"lock_outer", table.bands.lock_outer}};

  std::map<std::tuple<long, long>, int> used;  // places taken, by mm
  nlohmann::json states = nlohmann::json::array();
  for (int id = 0; id < kNumMdpStates; ++id) {
    const MdpState s{id};
    const StateInfo& i = state_info(s);
    Place p;
    if (i.team == Team::Robot && i.rod) {
      p.x = rod_x(table, Team::Robot, *i.rod) + band_offset(table, i.band);
      p.y = i.region ? (static_cast<int>(*i.region) - 2) * table.regions.width : 0;
    } else if (i.team == Team::Opponent && i.rod) {
      p.x = rod_x(table, Team::Opponent, *i.rod);
    } else {
      p.x = (s == kOpponentGoal ? 0.5 : -0.5) * table.field.length;
    }
    p.slot = used[{std::lround(p.x * 1000), std::lround(p.y * 1000)}]++;
    states.push_back({{"name", std::string(state_name(s))},
                      {"set", state_set_name(state_set(s))},
                      {"kind", state_kind_name(i.kind)},
                      {"x", p.x},
                      {"y", p.y},
                      {"slot", p.slot}});
  }
  nlohmann::json actions = nlohmann::json::array();
  for (int a = 0; a < model.num_actions(); ++a) actions.push_back(std::string(model.action_name(MdpAction{a})));
  nlohmann::json games = nlohmann::json::array(), rod_names = nlohmann::json::array();
  for (int g = 0; g < kGameKinds; ++g) games.push_back(game_name(static_cast<GameKind>(g)));
  for (int r = 0; r < kRodsPerTeam; ++r) rod_names.push_back(rod_role_name(static_cast<RodRole>(r)));
  return {{"command", facts.command},
          {"player", facts.player},
          {"controls", facts.controls},
          {"has_truth", facts.has_truth},
          {"opponents", opponent_names()},
          {"dribble_form", dribble_form_name(model.form())},
          {"dribble_forms", {dribble_form_name(DribbleForm::Combined), dribble_form_name(DribbleForm::Single)}},
          {"games", std::move(games)},
          {"rods", std::move(rod_names)},
          {"table", std::move(geometry)},
          {"states", std::move(states)},
          {"actions", std::move(actions)}};
}

}  // namespace kicker
