#include "kicker/agents/adp/table_file.h"

#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>
#include <tuple>

#include "kicker/env/world/atomic_file.h"
#include "kicker/env/world/config_error.h"

namespace kicker {
namespace {

// ---- writing -----------------------------------------------------------------

// a JSON object as dotted "key value" lines (arrays stay JSON values)
void flatten(const nlohmann::json& j, const std::string& prefix, std::ostringstream& out) {
  for (auto it = j.begin(); it != j.end(); ++it) {
    std::string key = prefix.empty() ? it.key() : prefix + "." + it.key();
    if (it->is_object())
      flatten(*it, key, out);
    else
      out << key << ' ' << it->dump() << '\n';
  }
}

nlohmann::json rewards_json(const Rewards& r) {
  return {{"opponent_goal", r.opponent_goal}, {"own_goal", r.own_goal}, {"step", r.step}};
}

// ---- reading -----------------------------------------------------------------

struct Line {
  int number;
  std::vector<std::string> tokens;
};

class Parser {
 public:
  Parser(const std::string& text, std::filesystem::path file) : file_(std::move(file)) {
    std::istringstream in(text);
    std::string s;
    int n = 0;
    while (std::getline(in, s)) {
      ++n;
      if (!s.empty() && s.back() == '\r') s.pop_back();
      std::istringstream words(s);
      Line line{n, {}};
      std::string w;
      while (words >> w) line.tokens.push_back(w);
      if (line.tokens.empty() || line.tokens[0][0] == '#') continue;
      lines_.push_back(std::move(line));
    }
    last_line_ = n;
  }

  [[noreturn]] void fail(int line, const std::string& what) const {
    throw ConfigError(file_.string() + ":" + std::to_string(line) + ": " + what);
  }
  const std::vector<Line>& lines() const { return lines_; }
  int last_line() const { return last_line_; }
  const std::filesystem::path& file() const { return file_; }

 private:
  std::filesystem::path file_;
  std::vector<Line> lines_;
  int last_line_ = 0;
};

std::int64_t parse_count(const Parser& p, const Line& l, const std::string& s) {
  std::int64_t v = 0;
  std::size_t used = 0;
  try {
    v = std::stoll(s, &used);
  } catch (const std::exception&) {
    p.fail(l.number, "count '" + s + "' is not an integer");
  }
  if (used != s.size()) p.fail(l.number, "count '" + s + "' is not an integer");
  if (v <= 0) p.fail(l.number, "count " + s + " must be positive (zero counts are not written)");
  return v;
}

// the value of a 'key value' line: everything after the key
std::string value_of(const Parser& p, const Line& l) {
  if (l.tokens.size() < 2) p.fail(l.number, "expected 'key value'");
  std::string value = l.tokens[1];
  for (std::size_t i = 2; i < l.tokens.size(); ++i) value += " " + l.tokens[i];
  return value;
}

// the key-value lines of one section → a JSON object (dotted keys nested)
nlohmann::json unflatten(const Parser& p, const std::vector<const Line*>& lines,
                         std::map<std::string, int>& key_line) {
  nlohmann::json out = nlohmann::json::object();
  for (const Line* l : lines) {
    std::string value = value_of(p, *l);
    nlohmann::json v = nlohmann::json::parse(value, nullptr, false);
    if (v.is_discarded()) p.fail(l->number, "value of '" + l->tokens[0] + "' is not valid JSON: " + value);
    nlohmann::json* node = &out;
    std::string key = l->tokens[0];
    std::size_t start = 0;
    for (;;) {
      std::size_t dot = key.find('.', start);
      std::string part = key.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
      if (part.empty()) p.fail(l->number, "malformed key '" + key + "'");
      if (dot == std::string::npos) {
        if (node->contains(part)) p.fail(l->number, "duplicate key '" + key + "'");
        (*node)[part] = v;
        break;
      }
      node = &(*node)[part];
      if (!node->is_object() && !node->is_null()) p.fail(l->number, "key '" + key + "' conflicts with a value");
      start = dot + 1;
    }
    key_line[key] = l->number;
  }
  return out;
}

// reads a section through its JSON reader; errors point at the line of the key
template <class Read>
auto read_section(const Parser& p, const std::string& name, int header_line, const std::vector<const Line*>& lines,
                  Read read) {
  std::map<std::string, int> key_line;
  nlohmann::json j = unflatten(p, lines, key_line);
  try {
    JsonConfig doc = JsonConfig::parse(j.dump(), p.file());
    auto value = read(doc.root());
    doc.finish();
    return value;
  } catch (const ConfigError& e) {
    std::string msg = e.what();
    int line = header_line;
    for (const auto& [key, n] : key_line)
      if (msg.find("'" + key + "'") != std::string::npos) line = n;
    // the reader names the key; drop its "file: " prefix
    std::string prefix = p.file().string() + ": ";
    if (msg.rfind(prefix, 0) == 0) msg = msg.substr(prefix.size());
    p.fail(line, "[" + name + "] " + msg);
  }
}

}  // namespace

// ---- TableData -------------------------------------------------------------------

TableData TableData::from_agent(const AdpAgent& agent, const PlayerConfig& player,
                                std::map<std::string, std::string> info) {
  TableData d;
  d.form = agent.model().form();
  d.info = std::move(info);
  d.config = agent.config();
  d.rewards = agent.rewards();
  d.player = player;
  const TransitionTable& t = agent.table();
  const MdpModel& m = agent.model();
  for (int row = 0; row < t.num_rows(); ++row) {
    MdpState s = t.row_state(row);
    MdpAction a = t.row_action(row);
    std::span<const MdpState> ends = m.row_end_states(row);
    std::span<const std::int64_t> counts = t.row_counts(row);
    for (std::size_t k = 0; k < ends.size(); ++k)
      if (counts[k] > 0) d.counts.push_back({s, a, ends[k], counts[k]});
    if (t.recent_size(row) > 0) {
      Recent r{s, a, {}};
      for (int i = t.recent_size(row) - 1; i >= 0; --i) r.next.push_back(t.recent(row, i));
      d.recent.push_back(std::move(r));
    }
  }
  return d;
}

void TableData::apply_to(AdpAgent& agent) const {
  if (agent.model().form() != form) throw std::invalid_argument("table and agent have different dribble forms");
  TransitionTable& t = agent.mutable_table();
  for (const Count& c : counts)
    if (!t.set_count(c.state, c.action, c.next, c.n)) throw std::invalid_argument("impossible count");
  for (const Recent& r : recent)
    for (MdpState n : r.next)
      if (!t.push_recent(r.state, r.action, n)) throw std::invalid_argument("impossible recent transition");
}

AdpAgent TableData::make_agent(const MdpModel& model, std::uint64_t seed) const {
  AdpAgent agent(model, config, rewards, seed);
  apply_to(agent);
  return agent;
}

// ---- format ------------------------------------------------------------------------

std::string format_table(const TableData& d, const AdpAgent* agent) {
  MdpModel local(d.form);
  const MdpModel& m = agent ? agent->model() : local;
  std::ostringstream out;
  out << "kicker-mdp-table " << kTableFormatVersion << '\n';
  out << "# Kicker: a learned StarKick MDP table (agents/adp/table_file.h; thesis Appendix B)\n";
  out << "dribble " << dribble_form_name(d.form) << '\n';
  out << "[info]\n";
  for (const auto& [k, v] : d.info) out << k << ' ' << nlohmann::json(v).dump() << '\n';
  out << "[config]\n";
  flatten(d.config.to_json(), "", out);
  out << "[rewards]\n";
  flatten(rewards_json(d.rewards), "", out);
  out << "[player]\n";
  flatten(d.player.to_json(), "", out);
  out << "[counts]\n# state action next count\n";
  for (const TableData::Count& c : d.counts)
    out << state_name(c.state) << ' ' << m.action_name(c.action) << ' ' << state_name(c.next) << ' ' << c.n << '\n';
  out << "[recent]\n# state action next states, oldest first\n";
  for (const TableData::Recent& r : d.recent) {
    out << state_name(r.state) << ' ' << m.action_name(r.action);
    for (MdpState n : r.next) out << ' ' << state_name(n);
    out << '\n';
  }
  out << "[policy]\n# state action utility: for reading; recomputed when the table is loaded\n";
  if (agent)
    for (MdpState s : all_states()) {
      std::optional<MdpAction> a = agent->policy(s);
      char u[32];
      std::snprintf(u, sizeof u, "%.6f", agent->utility(s));
      out << state_name(s) << ' ' << (a ? std::string(m.action_name(*a)) : std::string("-")) << ' ' << u << '\n';
    }
  out << "[end]\n";
  return out.str();
}

void save_table(const std::filesystem::path& file, const TableData& data, const AdpAgent* agent) {
  write_file_atomic(file, format_table(data, agent));
}

TableData parse_table(const std::string& text, const std::filesystem::path& file,
                      std::optional<DribbleForm> expected) {
  Parser p(text, file);
  const std::vector<Line>& lines = p.lines();
  if (lines.empty()) p.fail(1, "empty file: not a kicker MDP table");
  // header
  const Line& magic = lines[0];
  if (magic.tokens[0] != "kicker-mdp-table" || magic.tokens.size() != 2)
    p.fail(magic.number, "not a kicker MDP table (expected 'kicker-mdp-table " + std::to_string(kTableFormatVersion) + "')");
  if (magic.tokens[1] != std::to_string(kTableFormatVersion))
    p.fail(magic.number, "table format version " + magic.tokens[1] + " is not supported (this build reads " +
                             std::to_string(kTableFormatVersion) + ")");
  if (lines.size() < 2 || lines[1].tokens[0] != "dribble" || lines[1].tokens.size() != 2)
    p.fail(lines.size() < 2 ? p.last_line() : lines[1].number, "expected 'dribble combined|single|targetlist'");
  TableData d;
  std::optional<DribbleForm> form = dribble_form_from_name(lines[1].tokens[1]);
  if (!form) p.fail(lines[1].number, "unknown dribble form '" + lines[1].tokens[1] + "'");
  if (expected && *form != *expected)
    p.fail(lines[1].number, std::string("the table is for the ") + dribble_form_name(*form) + " dribble form, not " +
                                dribble_form_name(*expected));
  d.form = *form;
  const MdpModel model(d.form);

  // sections, in order
  const std::vector<std::string> order = {"[info]", "[config]", "[rewards]", "[player]", "[counts]",
                                          "[recent]", "[policy]", "[end]"};
  std::map<std::string, std::vector<const Line*>> body;
  std::map<std::string, int> header;
  std::size_t next = 0;
  std::string current;
  for (std::size_t i = 2; i < lines.size(); ++i) {
    const Line& l = lines[i];
    if (l.tokens[0].front() == '[') {
      if (l.tokens.size() != 1) p.fail(l.number, "a section header stands alone");
      std::size_t k = next;
      while (k < order.size() && order[k] != l.tokens[0]) ++k;
      if (k == order.size())
        p.fail(l.number, "unexpected section " + l.tokens[0] + (current.empty() ? "" : " after " + current));
      if (k != next) p.fail(l.number, "section " + order[next] + " is missing before " + l.tokens[0]);
      current = l.tokens[0];
      header[current] = l.number;
      next = k + 1;
      if (current == "[end]" && i + 1 != lines.size()) p.fail(lines[i + 1].number, "text after [end]");
      continue;
    }
    if (current.empty()) p.fail(l.number, "text before the first section");
    body[current].push_back(&l);
  }
  if (header.count("[end]") == 0)
    p.fail(p.last_line(), "truncated table: no [end] line" +
                              (next < order.size() ? " (" + order[next] + " missing)" : std::string()));

  // key-value sections
  for (const Line* l : body["[info]"]) {
    nlohmann::json v = nlohmann::json::parse(value_of(p, *l), nullptr, false);
    if (v.is_discarded() || !v.is_string()) p.fail(l->number, "info value must be a JSON string");
    d.info[l->tokens[0]] = v.get<std::string>();
  }
  d.config = read_section(p, "config", header["[config]"], body["[config]"],
                          [](const JsonConfig::Node& n) { return AdpConfig::read(n); });
  d.rewards = read_section(p, "rewards", header["[rewards]"], body["[rewards]"], [](const JsonConfig::Node& n) {
    Rewards r;
    r.opponent_goal = n.number("opponent_goal", -1e6, 1e6);
    r.own_goal = n.number("own_goal", -1e6, 1e6);
    r.step = n.number("step", -1e6, 1e6);
    return r;
  });
  d.player = read_section(p, "player", header["[player]"], body["[player]"],
                          [](const JsonConfig::Node& n) { return PlayerConfig::read(n); });

  auto state = [&](const Line& l, const std::string& s) {
    std::optional<MdpState> st = state_from_name(s);
    if (!st) p.fail(l.number, "unknown state '" + s + "'");
    return *st;
  };
  auto action = [&](const Line& l, const std::string& a) {
    std::optional<MdpAction> ac = model.action_from_name(a);
    if (!ac) p.fail(l.number, "'" + a + "' is not an action of the " + dribble_form_name(d.form) + " dribble form");
    return *ac;
  };
  auto applies = [&](const Line& l, MdpState s, MdpAction a) {
    if (!model.row(s, a))
      p.fail(l.number, std::string(model.action_name(a)) + " does not apply in " + std::string(state_name(s)));
  };
  auto possible = [&](const Line& l, MdpState s, MdpAction a, MdpState n) {
    applies(l, s, a);
    if (!model.possible(s, a, n))
      p.fail(l.number, std::string(state_name(s)) + " --" + std::string(model.action_name(a)) + "--> " +
                           std::string(state_name(n)) + " is not a possible transition");
  };

  // counts
  std::set<std::tuple<int, int, int>> seen;
  for (const Line* l : body["[counts]"]) {
    if (l->tokens.size() != 4) p.fail(l->number, "expected 'state action next count'");
    MdpState s = state(*l, l->tokens[0]);
    MdpAction a = action(*l, l->tokens[1]);
    MdpState n = state(*l, l->tokens[2]);
    possible(*l, s, a, n);
    if (!seen.insert({s.id, a.id, n.id}).second) p.fail(l->number, "duplicate count");
    d.counts.push_back({s, a, n, parse_count(p, *l, l->tokens[3])});
  }
  // recent lists
  std::set<std::pair<int, int>> seen_rows;
  TransitionTable capacity(model, d.config);
  for (const Line* l : body["[recent]"]) {
    if (l->tokens.size() < 3) p.fail(l->number, "expected 'state action next...'");
    MdpState s = state(*l, l->tokens[0]);
    MdpAction a = action(*l, l->tokens[1]);
    applies(*l, s, a);
    if (!seen_rows.insert({s.id, a.id}).second) p.fail(l->number, "duplicate recent list");
    const int cap = capacity.recent_capacity(*model.row(s, a));
    if (static_cast<int>(l->tokens.size()) - 2 > cap)
      p.fail(l->number, "recent list of " + std::to_string(l->tokens.size() - 2) + " transitions; this row keeps " +
                            std::to_string(cap));
    TableData::Recent r{s, a, {}};
    for (std::size_t i = 2; i < l->tokens.size(); ++i) {
      MdpState n = state(*l, l->tokens[i]);
      possible(*l, s, a, n);
      if (!seen.count({s.id, a.id, n.id}))
        p.fail(l->number, "recent transition to " + l->tokens[i] + " was never counted");
      r.next.push_back(n);
    }
    d.recent.push_back(std::move(r));
  }
  // policy: names are checked, values are recomputed
  for (const Line* l : body["[policy]"]) {
    if (l->tokens.size() != 3) p.fail(l->number, "expected 'state action utility'");
    MdpState s = state(*l, l->tokens[0]);
    if (l->tokens[1] != "-") applies(*l, s, action(*l, l->tokens[1]));
  }
  return d;
}

TableData load_table(const std::filesystem::path& file, std::optional<DribbleForm> expected) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw ConfigError(file.string() + ": cannot open the table file");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_table(text.str(), file, expected);
}

}  // namespace kicker
