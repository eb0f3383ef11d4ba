#include "kicker/agents/training/trainer.h"

#include <chrono>
#include <stdexcept>
#include <string>

namespace kicker {

Rewards rewards_of(const MdpEnvConfig& env) {
  return Rewards{env.goal_reward, env.own_goal_reward, env.step_reward};
}

RoundSpec round_spec(const TrainOptions& o) { return RoundSpec{o.envs, o.round_seconds, o.players}; }

Trainer::Trainer(const MdpEnvConfig& env, const AdpConfig& adp, const TrainOptions& options,
                 std::unique_ptr<RoundEnvs> envs)
    : env_config_(env), options_(options), model_(env.dribble), envs_(std::move(envs)) {
  if (options.envs < 1 || options.threads < 1) throw std::invalid_argument("envs and threads must be at least 1");
  if (!(options.round_seconds > 0)) throw std::invalid_argument("round_seconds must be positive");
  agent_ = std::make_unique<AdpAgent>(model_, adp, rewards_of(env), options.seed);
  if (!envs_) envs_ = std::make_unique<LocalRoundEnvs>(env_config_, round_spec(options), options.threads, options.env_configs);
  if (envs_->size() != options.envs) throw std::invalid_argument("the round's envs are not options.envs");
}

Trainer::~Trainer() = default;

void Trainer::resume(const TableData& c) {
  auto need = [&](const std::string& key, const std::string& want) {
    auto it = c.info.find(key);
    std::string have = it == c.info.end() ? "(none)" : it->second;
    if (have != want)
      throw std::invalid_argument("the checkpoint was trained with " + key + " = " + have + ", not " + want);
  };
  need("trainer.opponent", env_config_.opponent);
  need("trainer.seed", std::to_string(options_.seed));
  need("trainer.envs", std::to_string(options_.envs));
  need("trainer.round_seconds", std::to_string(options_.round_seconds));
  need("trainer.players", std::to_string(options_.players));
  if (c.form != model_.form()) throw std::invalid_argument("the checkpoint has another dribble form");
  agent_ = std::make_unique<AdpAgent>(c.make_agent(model_, options_.seed));
  rounds_ = std::stoi(c.info.at("trainer.rounds"));
  stats_ = PlayStats::from_info(c.info, "stats.");
  curve_ = parse_curve(c.info.count("curve.dribble") ? c.info.at("curve.dribble") : "[]");
  carried_.clear();
  for (const auto& [k, v] : c.info)
    if (k.rfind("sweep.", 0) == 0) carried_[k] = v;
}

bool Trainer::done() const {
  if (options_.transitions > 0 && stats_.total_transitions() >= options_.transitions) return true;
  if (options_.sim_hours > 0 && stats_.hours() >= options_.sim_hours) return true;
  return options_.transitions <= 0 && options_.sim_hours <= 0;
}

void Trainer::run(const std::function<bool(const Trainer&)>& on_round) {
  while (!done()) {
    play_round();
    if (on_round && !on_round(*this)) return;
  }
}

void Trainer::play_round() {
  using clock = std::chrono::steady_clock;
  const int n = options_.envs;
  const std::uint64_t round_seed = derive_seed(options_.seed, static_cast<std::uint64_t>(rounds_), 1);
  agent_->reset_planner();
  agent_->reseed(derive_seed(round_seed, 0, 2));

  struct Slot {
    int state = 0;
    MdpInfo info;
    std::vector<std::uint64_t> mask;  // what info.action_mask views
    bool active = true;
  };
  std::vector<Slot> slots(static_cast<std::size_t>(n));
  auto take = [](Slot& s, int state, MdpInfo&& info) {
    s.state = state;
    s.info = std::move(info);
    s.mask.assign(s.info.action_mask.words().begin(), s.info.action_mask.words().end());
    s.info.action_mask = ActionMask(s.mask, s.info.action_mask.size());
  };
  // fresh envs, their first episodes served
  {
    std::vector<EnvReport> first = envs_->begin(rounds_, round_seed);
    for (int k = 0; k < n; ++k) {
      EnvReport& e = first[static_cast<std::size_t>(k)];
      e.repoint_masks();
      take(slots[static_cast<std::size_t>(k)], e.state, std::move(e.info));
    }
  }

  PlayStats round;
  std::vector<int> active, actions;
  for (;;) {
    const clock::time_point t0 = clock::now();
    active.clear();
    actions.clear();
    for (int k = 0; k < n; ++k)
      if (slots[static_cast<std::size_t>(k)].active) active.push_back(k);
    if (active.empty()) break;
    // decisions, in env order
    for (int k : active) {
      Slot& s = slots[static_cast<std::size_t>(k)];
      actions.push_back(agent_->choose(MdpState{s.state}, s.info.action_mask).id);
    }
    agent_seconds_ += std::chrono::duration<double>(clock::now() - t0).count();
    // play, wherever the envs are
    const std::vector<EnvReport>& reports = envs_->step(active, actions);
    const clock::time_point t1 = clock::now();
    // learning, in env order
    for (int k : active) {
      Slot& s = slots[static_cast<std::size_t>(k)];
      EnvReport e = reports[static_cast<std::size_t>(k)];
      if (e.over) {
        // the round's time is up: what is in flight is dropped
        s.active = false;
        continue;
      }
      e.repoint_masks();
      MdpStepResult& r = e.step;
      for (const Transition& t : r.info.transitions) agent_->observe(t);
      round.add_step(r);
      if (r.terminated || r.truncated) {
        round.add_episode(r.info, r.truncated);
        take(s, e.state, std::move(e.info));  // the next episode
      } else {
        take(s, r.observation, std::move(r.info));
      }
    }
    agent_seconds_ += std::chrono::duration<double>(clock::now() - t1).count();
  }
  // the round's time, counted whole: every env played round_seconds
  round.sim_seconds = options_.round_seconds * n;
  stats_.merge(round);
  ++rounds_;
  const TransitionTable& t = agent_->table();
  const int pairs = t.module_rows(Module::Dribble);
  curve_.push_back({t.module_total(Module::Dribble),
                    pairs > 0 ? static_cast<double>(t.well_learned_rows(Module::Dribble, agent_->config().threshold(Module::Dribble))) / pairs : 0.0});
}

std::vector<Trainer::CurvePoint> parse_curve(const std::string& text) {
  nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_array()) throw std::invalid_argument("curve.dribble is not a JSON array");
  std::vector<Trainer::CurvePoint> out;
  for (const auto& p : j) {
    if (!p.is_array() || p.size() != 2 || !p[0].is_number_integer() || !p[1].is_number())
      throw std::invalid_argument("curve.dribble: expected [dribbles, fraction] pairs");
    out.push_back({p[0].get<std::int64_t>(), p[1].get<double>()});
  }
  return out;
}

std::string format_curve(const std::vector<Trainer::CurvePoint>& curve) {
  nlohmann::json j = nlohmann::json::array();
  for (const auto& p : curve) j.push_back({p.dribbles, p.well_learned});
  return j.dump();
}

TableData Trainer::table() const {
  std::map<std::string, std::string> info = stats_.to_info("stats.");
  info["trainer.opponent"] = env_config_.opponent;
  info["trainer.seed"] = std::to_string(options_.seed);
  info["trainer.envs"] = std::to_string(options_.envs);
  info["trainer.round_seconds"] = std::to_string(options_.round_seconds);
  info["trainer.players"] = std::to_string(options_.players);
  info["trainer.rounds"] = std::to_string(rounds_);
  info["curve.dribble"] = format_curve(curve_);
  for (const auto& [k, v] : carried_) info[k] = v;
  return TableData::from_agent(*agent_, env_config_.player, std::move(info));
}

}  // namespace kicker
