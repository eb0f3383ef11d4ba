#include "kicker/agents/training/sweep.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "kicker/agents/training/trainer.h"
#include "kicker/env/world/json_config.h"

namespace kicker {

SweepConfig SweepConfig::load(const std::filesystem::path& file, const TableConfig& table) {
  JsonConfig doc = JsonConfig::load(file);
  JsonConfig::Node n = doc.root();
  SweepConfig c;
  c.placement = BallPlacementConfig::read(n.at("placement"), table);
  c.placement_attempts = n.integer("placement_attempts", 1, 1000000);
  c.placements_per_reach = n.integer("placements_per_reach", 1, 1000000);
  c.choice_attempts = n.integer("choice_attempts", 1, 1000000);
  c.choices_per_count = n.integer("choices_per_count", 1, 1000000);
  c.follow_seconds = n.positive("follow_seconds");
  c.episode_seconds = n.positive("episode_seconds");
  if (c.follow_seconds > c.episode_seconds) n.fail("follow_seconds", "must not exceed episode_seconds");
  c.max_sim_hours = n.positive("max_sim_hours");
  doc.finish();
  return c;
}

// ---- the report --------------------------------------------------------------

int SweepReport::reachable() const {
  int n = 0;
  for (const ModuleRows& m : modules) n += m.rows - m.unreachable;
  return n;
}

int SweepReport::well_learned() const {
  int n = 0;
  for (const ModuleRows& m : modules) n += m.well_learned;
  return n;
}

std::map<std::string, std::string> SweepReport::to_info(const MdpModel& model) const {
  std::map<std::string, std::string> info = stats.to_info("sweep.stats.");
  info["sweep.complete"] = complete ? "1" : "0";
  info["sweep.placements"] = std::to_string(placements);
  info["sweep.decisions"] = std::to_string(decisions);
  for (int m = 0; m < kNumModules; ++m) {
    const std::string key = std::string("sweep.") + module_name(static_cast<Module>(m));
    info[key + ".rows"] = std::to_string(modules[m].rows);
    info[key + ".well_learned"] = std::to_string(modules[m].well_learned);
    info[key + ".unreachable"] = std::to_string(modules[m].unreachable);
  }
  for (const UnreachablePair& u : unreachable)
    info["sweep.unreachable." + std::string(state_name(u.state)) + "." + std::string(model.action_name(u.action))] =
        u.reason;
  return info;
}

MdpAction least_counted(const TransitionTable& table, MdpState state, const ActionMask& mask,
                        const std::vector<std::uint8_t>& open) {
  const int first = table.first_row(state), n = table.row_count(state);
  int best = -1;
  bool best_open = false;
  for (int row = first; row < first + n; ++row) {
    if (!mask.test(table.row_action(row))) continue;
    const bool is_open = open.empty() || open[static_cast<std::size_t>(row)] != 0;
    // rows are in action id order: the first of the least counted wins
    if (best < 0 || (is_open && !best_open) ||
        (is_open == best_open && table.row_total(row) < table.row_total(best))) {
      best = row;
      best_open = is_open;
    }
  }
  if (best < 0) throw std::invalid_argument("least_counted: no applicable action in " + std::string(state_name(state)));
  return table.row_action(best);
}

// ---- the sweep ---------------------------------------------------------------

struct Sweep::Slot {
  bool place = true;      // next: a placement (else a decision)
  bool active = false;    // plays this round
  std::optional<MdpState> target;
  std::optional<BallPlacement> placement;
  std::uint64_t reset_seed = 0;
  int state = 0;
  MdpInfo info;
  int row = -1;
  MdpAction action;
  std::pair<int, MdpInfo> reset_result;
  MdpStepResult result;
};

namespace {

void add_transitions(PlayStats& s, const std::vector<Transition>& ts) {
  for (const Transition& t : ts) {
    ++s.transitions[static_cast<int>(t.module)];
    if (t.credited) ++s.credited;
    else ++s.visits[t.next.id];
  }
}

}  // namespace

Sweep::Sweep(const MdpEnvConfig& env, const AdpConfig& adp, const SweepConfig& config, const SweepOptions& options)
    : env_config_(env), config_(config), options_(options), model_(env.dribble) {
  if (options.envs < 1 || options.threads < 1) throw std::invalid_argument("envs and threads must be at least 1");
  agent_ = std::make_unique<AdpAgent>(model_, adp, rewards_of(env), options.seed);
  // an episode from a placement is cut short after episode_seconds
  env_config_.episode_seconds = std::min(env_config_.episode_seconds, config_.episode_seconds);
  envs_.resize(static_cast<std::size_t>(options.envs));
  pool_ = std::make_unique<ThreadPool>(std::min(options.threads, options.envs));
  pool_->run(options.envs, [&](int k) { envs_[static_cast<std::size_t>(k)] = std::make_unique<MdpEnv>(env_config_); });
  slots_.resize(static_cast<std::size_t>(options.envs));
  given_up_.assign(static_cast<std::size_t>(model_.num_rows()), 0);
  reason_.assign(static_cast<std::size_t>(model_.num_rows()), "");
  chosen_.assign(static_cast<std::size_t>(model_.num_rows()), 0);
  cut_off_.assign(static_cast<std::size_t>(model_.num_rows()), 0);
  missed_into_.assign(static_cast<std::size_t>(kNumMdpStates * kNumMdpStates), 0);
  // start states no placement can start (a region outside its rod's reach)
  // are known before any play
  for (MdpState s : all_states()) {
    if (is_terminal(s)) continue;
    std::mt19937_64 rng(0);
    std::string why;
    if (!place_ball_for(s, env_config_.sim.table, config_.placement, rng, &why)) give_up_state(s, "no placement: " + why);
  }
}

Sweep::~Sweep() = default;

bool Sweep::row_open(int row) const {
  const TransitionTable& t = agent_->table();
  return given_up_[static_cast<std::size_t>(row)] == 0 &&
         t.row_total(row) < agent_->config().threshold(t.row_module(row));
}

bool Sweep::state_open(MdpState s) const {
  const TransitionTable& t = agent_->table();
  for (int row = t.first_row(s); row < t.first_row(s) + t.row_count(s); ++row)
    if (row_open(row)) return true;
  return false;
}

void Sweep::give_up_row(int row, const std::string& reason) {
  if (!row_open(row)) return;
  given_up_[static_cast<std::size_t>(row)] = 1;
  reason_[static_cast<std::size_t>(row)] = reason;
}

void Sweep::give_up_state(MdpState s, const std::string& reason) {
  const TransitionTable& t = agent_->table();
  for (int row = t.first_row(s); row < t.first_row(s) + t.row_count(s); ++row) give_up_row(row, reason);
}

// a row given up counts as unreachable while below N_e (credited counts
// may still bring it there)
bool Sweep::unreachable(int row) const {
  const TransitionTable& t = agent_->table();
  return given_up_[static_cast<std::size_t>(row)] != 0 &&
         t.row_total(row) < agent_->config().threshold(t.row_module(row));
}

int Sweep::reachable_rows() const {
  int n = 0;
  for (int row = 0; row < model_.num_rows(); ++row) n += !unreachable(row);
  return n;
}

int Sweep::well_learned_rows() const {
  const TransitionTable& t = agent_->table();
  int n = 0;
  for (int row = 0; row < model_.num_rows(); ++row)
    n += t.row_total(row) >= agent_->config().threshold(t.row_module(row));
  return n;
}

bool Sweep::done() const {
  for (int row = 0; row < model_.num_rows(); ++row)
    if (row_open(row)) return false;
  return true;
}

// the next start state with an open row, round robin in id order
std::optional<MdpState> Sweep::next_target() {
  for (int k = 0; k < kNumMdpStates; ++k) {
    MdpState s{(cursor_ + k) % kNumMdpStates};
    if (is_terminal(s) || !state_open(s)) continue;
    cursor_ = (s.id + 1) % kNumMdpStates;
    return s;
  }
  return std::nullopt;
}

// a start state placed often and reached too rarely is given up
void Sweep::review_state(MdpState s) {
  const std::int64_t placed = placed_[s.id], reached = reached_[s.id];
  if (placed < config_.placement_attempts || placed <= config_.placements_per_reach * reached) return;
  std::string reason;
  if (reached == 0) {
    // where its placements went instead
    int most = -1, times = 0;
    for (int k = 0; k < kNumMdpStates; ++k) {
      const int n = missed_into_[static_cast<std::size_t>(s.id * kNumMdpStates + k)];
      if (n > times) {
        times = n;
        most = k;
      }
    }
    reason = "placement never started in it (" + std::to_string(placed) + " placements";
    if (most >= 0) reason += "; first decision mostly " + std::string(state_name(MdpState{most})) + ", " +
                             std::to_string(times) + " times";
    reason += ")";
  } else {
    reason = "placement started in it " + std::to_string(reached) + " of " + std::to_string(placed) +
             " times (below 1 in " + std::to_string(config_.placements_per_reach) + ")";
  }
  give_up_state(s, reason);
}

// a pair chosen often and counted too rarely is given up
void Sweep::review_row(int row) {
  const std::int64_t chosen = chosen_[static_cast<std::size_t>(row)];
  const std::int64_t n = agent_->table().row_total(row);
  if (chosen < config_.choice_attempts || n * config_.choices_per_count >= chosen) return;
  give_up_row(row, n == 0 ? "chosen " + std::to_string(chosen) +
                                " times, never ended in a transition (the Player abandoned it every time: a "
                                "module timeout, or the ball served again)"
                          : "counted " + std::to_string(n) + " times in " + std::to_string(chosen) +
                                " choices (below 1 in " + std::to_string(config_.choices_per_count) + ")");
}

void Sweep::count(const std::vector<Transition>& ts) {
  for (const Transition& t : ts) agent_->observe(t);
  for (const Transition& t : ts)
    if (!t.credited && t.module == Module::Opponent) ++reached_[t.state.id];
}

void Sweep::play_round() {
  const TableConfig& table = env_config_.sim.table;
  // placements and decisions, in env order
  for (std::size_t k = 0; k < slots_.size(); ++k) {
    Slot& s = slots_[k];
    s.active = false;
    if (s.place) {
      for (;;) {
        std::optional<MdpState> target = next_target();
        if (!target) break;
        const auto index = static_cast<std::uint64_t>(report_.placements);
        std::mt19937_64 rng(derive_seed(options_.seed, index, 3));
        std::string why;
        std::optional<BallPlacement> p = place_ball_for(*target, table, config_.placement, rng, &why);
        if (!p) {
          give_up_state(*target, "no placement: " + why);
          continue;
        }
        ++report_.placements;
        ++placed_[target->id];
        s.target = target;
        s.placement = std::move(p);
        s.reset_seed = derive_seed(options_.seed, index, 4);
        s.active = true;
        break;
      }
    } else {
      const MdpAction a = least_counted(agent_->table(), MdpState{s.state}, s.info.action_mask, [&] {
        std::vector<std::uint8_t> open(static_cast<std::size_t>(model_.num_rows()), 0);
        const TransitionTable& t = agent_->table();
        for (int row = t.first_row(MdpState{s.state}); row < t.first_row(MdpState{s.state}) + t.row_count(MdpState{s.state}); ++row)
          open[static_cast<std::size_t>(row)] = row_open(row) ? 1 : 0;
        return open;
      }());
      s.action = a;
      s.row = *model_.row(MdpState{s.state}, a);
      ++chosen_[static_cast<std::size_t>(s.row)];
      ++report_.decisions;
      s.active = true;
    }
  }
  std::vector<int> active;
  for (std::size_t k = 0; k < slots_.size(); ++k)
    if (slots_[k].active) active.push_back(static_cast<int>(k));
  if (active.empty()) return;
  // play, in parallel
  pool_->run(static_cast<int>(active.size()), [&](int j) {
    const auto k = static_cast<std::size_t>(active[static_cast<std::size_t>(j)]);
    Slot& s = slots_[k];
    MdpEnv& env = *envs_[k];
    if (s.place) s.reset_result = env.reset(s.reset_seed, *s.placement);
    else s.result = env.step(s.action.id);
  });
  // counting and bookkeeping, in env order
  for (int k : active) {
    Slot& s = slots_[static_cast<std::size_t>(k)];
    bool next_place = false;
    if (s.place) {
      auto& [obs, info] = s.reset_result;
      count(info.transitions);
      add_transitions(report_.stats, info.transitions);
      const MdpState target = *s.target;
      bool hit = obs == target.id;
      for (const Transition& t : info.transitions) hit |= !t.credited && t.state == target;
      if (!hit) ++missed_into_[static_cast<std::size_t>(target.id * kNumMdpStates + obs)];
      s.state = obs;
      s.info = std::move(info);
    } else {
      MdpStepResult& r = s.result;
      count(r.info.transitions);
      report_.stats.add_step(r);
      --report_.stats.decisions;  // counted in report_.decisions
      if (r.truncated) {
        // the sweep's own cut-off: not the action's failure, unless it keeps happening
        --chosen_[static_cast<std::size_t>(s.row)];
        if (++cut_off_[static_cast<std::size_t>(s.row)] >= config_.choice_attempts)
          give_up_row(s.row, "cut off by the sweep's episode_seconds " +
                                 std::to_string(cut_off_[static_cast<std::size_t>(s.row)]) + " times");
      }
      review_row(s.row);
      s.state = r.observation;
      s.info = std::move(r.info);
      if (r.terminated || r.truncated) {
        report_.stats.add_episode(s.info, r.truncated);
        next_place = true;
      }
    }
    if (!next_place) {
      ++reached_[s.state];
      // play on while this decision still has pairs to learn, and time to learn them
      if (!state_open(MdpState{s.state}) || s.info.sim_seconds >= config_.follow_seconds) {
        report_.stats.add_episode(s.info, false);
        next_place = true;
      }
    }
    // a placement's start state, once this one is counted
    if (s.place) review_state(*s.target);
    s.place = next_place;
  }
  if (report_.stats.hours() + 0 >= config_.max_sim_hours) {
    for (int row = 0; row < model_.num_rows(); ++row)
      give_up_row(row, "the sweep's time limit (max_sim_hours) came first");
  }
}

void Sweep::run(const std::function<bool(const Sweep&)>& on_round) {
  while (!done()) {
    play_round();
    if (on_round && !on_round(*this)) return;
  }
  // the episodes in flight end here
  for (Slot& s : slots_)
    if (!s.place) {
      report_.stats.add_episode(s.info, false);
      s.place = true;
    }
}

SweepReport Sweep::report() const {
  SweepReport r = report_;
  r.complete = done();
  const TransitionTable& t = agent_->table();
  for (int row = 0; row < model_.num_rows(); ++row) {
    SweepReport::ModuleRows& m = r.modules[static_cast<int>(t.row_module(row))];
    ++m.rows;
    if (t.row_total(row) >= agent_->config().threshold(t.row_module(row))) ++m.well_learned;
    if (unreachable(row)) {
      ++m.unreachable;
      r.unreachable.push_back({t.row_state(row), t.row_action(row), reason_[static_cast<std::size_t>(row)]});
    }
  }
  return r;
}

TableData Sweep::table(const TrainOptions& o) const {
  std::map<std::string, std::string> info = PlayStats{}.to_info("stats.");
  for (auto& [k, v] : report().to_info(model_)) info[k] = v;
  info["sweep.seed"] = std::to_string(options_.seed);
  info["sweep.envs"] = std::to_string(options_.envs);
  info["trainer.opponent"] = env_config_.opponent;
  info["trainer.seed"] = std::to_string(o.seed);
  info["trainer.envs"] = std::to_string(o.envs);
  info["trainer.round_seconds"] = std::to_string(o.round_seconds);
  info["trainer.players"] = std::to_string(o.players);
  info["trainer.rounds"] = "0";
  info["curve.dribble"] = "[]";
  return TableData::from_agent(*agent_, env_config_.player, std::move(info));
}

}  // namespace kicker
