#include "kicker/agents/training/round_envs.h"

#include <chrono>
#include <ctime>

#include "kicker/env/opponents/scripted_opponent.h"

namespace kicker {
namespace {

void own(ActionMask& mask, std::vector<std::uint64_t>& store) {
  store.assign(mask.words().begin(), mask.words().end());
  mask = ActionMask(store, mask.size());
}

void repoint(ActionMask& mask, const std::vector<std::uint64_t>& store) { mask = ActionMask(store, mask.size()); }

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

double process_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

namespace {

// one exchange of the local envs since (wall t0, CPU c0): all of it is work
void account(RoundEnvCosts& costs, double t0, double c0) {
  const double dt = now() - t0, cpu = process_cpu_seconds() - c0;
  ++costs.exchanges;
  costs.exchange_seconds += dt;
  costs.slowest_seconds += dt;
  costs.work_seconds += dt;
  costs.slowest_cpu_seconds += cpu;
  costs.work_cpu_seconds += cpu;
}

}  // namespace

void EnvReport::own_masks() {
  own(step.info.action_mask, step_mask);
  own(info.action_mask, served_mask);
}

void EnvReport::repoint_masks() {
  repoint(step.info.action_mask, step_mask);
  repoint(info.action_mask, served_mask);
}

RoundEnv::RoundEnv(const MdpEnvConfig& env, const RoundSpec& spec, int index)
    : env_config_(&env), spec_(spec), index_(index) {}

void RoundEnv::serve(EnvReport& out) {
  if (spec_.players > 0)
    if (auto* scripted = dynamic_cast<ScriptedOpponent*>(&env_->opponent()))
      scripted->set_player(static_cast<int>((static_cast<std::int64_t>(round_) * spec_.envs + index_) % spec_.players));
  auto [obs, info] = env_->reset(derive_seed(round_seed_, static_cast<std::uint64_t>(index_), static_cast<std::uint64_t>(episode_)));
  ++episode_;
  out.served = true;
  out.state = obs;
  out.info = std::move(info);
}

void RoundEnv::begin(int round, std::uint64_t round_seed, EnvReport& out) {
  // a fresh env: an opponent remembers across episodes (Dynamic, and what
  // it perceives at a reset), so a round must not depend on earlier ones
  env_ = std::make_unique<MdpEnv>(*env_config_);
  round_ = round;
  round_seed_ = round_seed;
  episode_ = 0;
  played_ = 0;
  out = EnvReport{};
  serve(out);
  out.own_masks();
}

void RoundEnv::step(int action, EnvReport& out) {
  out.over = false;
  out.served = false;
  out.step = env_->step(action);
  const MdpStepResult& r = out.step;
  if (played_ + r.info.sim_seconds >= spec_.round_seconds) {
    // the round's time is up: what is in flight is dropped
    out.over = true;
    return;
  }
  own(out.step.info.action_mask, out.step_mask);  // before a new episode replaces it
  if (r.terminated || r.truncated) {
    played_ += r.info.sim_seconds;
    serve(out);
    own(out.info.action_mask, out.served_mask);
  }
}

const MdpEnvConfig& env_config_of(const MdpEnvConfig& shared, const std::vector<MdpEnvConfig>& own, int k) {
  return own.empty() ? shared : own[static_cast<std::size_t>(k) % own.size()];
}

LocalRoundEnvs::LocalRoundEnvs(const MdpEnvConfig& env, const RoundSpec& spec, int threads, std::vector<MdpEnvConfig> own)
    : env_config_(env), own_(std::move(own)), pool_(std::min(threads, spec.envs)) {
  for (int k = 0; k < spec.envs; ++k) envs_.emplace_back(env_config_of(env_config_, own_, k), spec, k);
  reports_.resize(static_cast<std::size_t>(spec.envs));
}

const std::vector<EnvReport>& LocalRoundEnvs::begin(int round, std::uint64_t round_seed) {
  const double t0 = now(), c0 = process_cpu_seconds();
  pool_.run(size(), [&](int k) { envs_[static_cast<std::size_t>(k)].begin(round, round_seed, reports_[static_cast<std::size_t>(k)]); });
  account(costs_, t0, c0);
  return reports_;
}

const std::vector<EnvReport>& LocalRoundEnvs::step(std::span<const int> envs, std::span<const int> actions) {
  const double t0 = now(), c0 = process_cpu_seconds();
  pool_.run(static_cast<int>(envs.size()), [&](int j) {
    const auto k = static_cast<std::size_t>(envs[static_cast<std::size_t>(j)]);
    envs_[k].step(actions[static_cast<std::size_t>(j)], reports_[k]);
  });
  account(costs_, t0, c0);
  return reports_;
}

}  // namespace kicker
