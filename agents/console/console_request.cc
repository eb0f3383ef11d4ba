#include "kicker/agents/console/console_request.h"

#include <algorithm>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "kicker/env/games/action_games.h"
#include "kicker/env/mdp/mdp_action.h"
#include "kicker/env/opponents/registry.h"

namespace kicker {

const char* console_request_name(ConsoleRequest::Kind k) {
  switch (k) {
    case ConsoleRequest::Kind::Opponent: return "opponent";
    case ConsoleRequest::Kind::Pause: return "pause";
    case ConsoleRequest::Kind::Resume: return "resume";
    case ConsoleRequest::Kind::Stop: return "stop";
    case ConsoleRequest::Kind::IterateOffline: return "iterate_offline";
    case ConsoleRequest::Kind::SaveTable: return "save_table";
    case ConsoleRequest::Kind::Game: return "game";
    case ConsoleRequest::Kind::Dribble: return "dribble";
    case ConsoleRequest::Kind::Inspect: return "inspect";
  }
  return "?";
}

namespace {
std::string joined_opponents() {
  std::string s;
  for (const std::string& n : opponent_names()) s += (s.empty() ? "" : ", ") + n;
  return s;
}

// only the keys a command takes
void only_keys(const nlohmann::json& j, std::initializer_list<const char*> keys) {
  for (auto it = j.begin(); it != j.end(); ++it) {
    const bool known = it.key() == "command" || std::any_of(keys.begin(), keys.end(), [&](const char* k) { return it.key() == k; });
    if (!known) throw RequestError("unknown key '" + it.key() + "' for command '" + j["command"].get<std::string>() + "'");
  }
}

std::string string_field(const nlohmann::json& j, const char* key) {
  if (!j.contains(key)) throw RequestError(std::string("missing '") + key + "'");
  if (!j[key].is_string()) throw RequestError(std::string("'") + key + "' must be a string");
  return j[key].get<std::string>();
}

std::string joined_games() {
  std::string s;
  for (int g = 0; g < kGameKinds; ++g) s += std::string(g ? ", " : "") + game_name(static_cast<GameKind>(g));
  return s;
}

std::string joined_rods() {
  std::string s;
  for (int r = 0; r < kRodsPerTeam; ++r) s += std::string(r ? ", " : "") + rod_role_name(static_cast<RodRole>(r));
  return s;
}

// a table file below the working directory: relative, no "..", ends in .table
void check_table_file(const std::string& f) {
  if (f.empty()) return;
  if (f.size() >= sizeof(ConsoleRequest{}.file)) throw RequestError("'file' is too long");
  if (f.find('\0') != std::string::npos) throw RequestError("'file' contains a NUL byte");
  const std::filesystem::path p(f);
  if (p.is_absolute()) throw RequestError("'file' must be relative to the working directory");
  for (const auto& part : p)
    if (part == "..") throw RequestError("'file' must not leave the working directory ('..')");
  if (p.extension() != ".table") throw RequestError("'file' must end in .table");
}
}  // namespace

ConsoleRequest parse_console_request(std::string_view body) {
  nlohmann::json j = nlohmann::json::parse(body, nullptr, false);
  if (j.is_discarded()) throw RequestError("the body is not JSON");
  if (!j.is_object()) throw RequestError("the body must be a JSON object with a 'command'");
  const std::string command = string_field(j, "command");
  ConsoleRequest r;
  if (command == "opponent") {
    only_keys(j, {"opponent"});
    const std::string name = string_field(j, "opponent");
    const auto& names = opponent_names();
    const auto it = std::find(names.begin(), names.end(), name);
    if (it == names.end()) throw RequestError("'" + name + "' is no opponent model (" + joined_opponents() + ")");
    r.kind = ConsoleRequest::Kind::Opponent;
    r.opponent = static_cast<int>(it - names.begin());
  } else if (command == "pause" || command == "resume" || command == "stop" || command == "iterate_offline") {
    only_keys(j, {});
    r.kind = command == "pause"    ? ConsoleRequest::Kind::Pause
             : command == "resume" ? ConsoleRequest::Kind::Resume
             : command == "stop"   ? ConsoleRequest::Kind::Stop
                                   : ConsoleRequest::Kind::IterateOffline;
  } else if (command == "save_table") {
    only_keys(j, {"file"});
    const std::string f = j.contains("file") ? string_field(j, "file") : "";
    check_table_file(f);
    r.kind = ConsoleRequest::Kind::SaveTable;
    std::copy(f.begin(), f.end(), r.file.begin());
  } else if (command == "game") {
    only_keys(j, {"game", "rod", "trials"});
    const std::string game = string_field(j, "game");
    const std::optional<GameKind> kind = game_from_name(game);
    if (!kind) throw RequestError("'" + game + "' is no action game (" + joined_games() + ")");
    const std::string rod = string_field(j, "rod");
    int role = -1;
    for (int i = 0; i < kRodsPerTeam; ++i)
      if (rod == rod_role_name(static_cast<RodRole>(i))) role = i;
    if (role < 0) throw RequestError("'" + rod + "' is no rod (" + joined_rods() + ")");
    if (!j.contains("trials")) throw RequestError("missing 'trials'");
    const nlohmann::json& t = j["trials"];
    if (!t.is_number_integer() || t.get<std::int64_t>() < 1 || t.get<std::int64_t>() > kMaxGameTrials)
      throw RequestError("'trials' must be a whole number in 1.." + std::to_string(kMaxGameTrials));
    r.kind = ConsoleRequest::Kind::Game;
    r.game = static_cast<int>(*kind);
    r.rod = role;
    r.trials = static_cast<int>(t.get<std::int64_t>());
  } else if (command == "dribble") {
    only_keys(j, {"form"});
    const std::string form = string_field(j, "form");
    const std::optional<DribbleForm> f = dribble_form_from_name(form);
    // the thesis's two forms (Fig. 6.7's switch); TargetList is a table's form, not switched to
    if (!f || *f == DribbleForm::TargetList)
      throw RequestError("'" + form + "' is no Dribble form to switch to (combined, single)");
    r.kind = ConsoleRequest::Kind::Dribble;
    r.dribble = static_cast<int>(*f);
  } else {
    throw RequestError("unknown command '" + command +
                       "' (opponent, pause, resume, stop, iterate_offline, save_table, game, dribble)");
  }
  return r;
}

}  // namespace kicker
