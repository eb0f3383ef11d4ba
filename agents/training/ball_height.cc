#include "kicker/agents/training/ball_height.h"

#include <algorithm>
#include <cstdlib>
#include <cstdio>
#include <cmath>
#include <mutex>
#include <stdexcept>

#include "kicker/env/mdp/selector.h"

namespace kicker {

std::int64_t count_excursions(const std::vector<double>& heights, double threshold) {
  ExcursionCounter c;
  for (double z : heights) c.add(z > threshold);
  return c.count();
}

double BallHeightStats::low_fraction() const {
  return cycles > 0 ? static_cast<double>(cycles_above_low) / static_cast<double>(cycles) : 0;
}

double BallHeightStats::flights_per_minute() const {
  return seconds > 0 ? static_cast<double>(flights) / (seconds / 60) : 0;
}

double BallHeightStats::high_or_out_per_hour() const {
  return seconds > 0 ? static_cast<double>(high_or_out) / (seconds / 3600) : 0;
}

double BallHeightStats::overruled_share() const {
  const std::int64_t n = perceived_goals();
  return n > 0 ? static_cast<double>(play.goals_overruled) / static_cast<double>(n) : 0;
}

void BallHeightStats::merge(const BallHeightStats& o) {
  cycles += o.cycles;
  seconds += o.seconds;
  cycles_above_low += o.cycles_above_low;
  flights += o.flights;
  high_or_out += o.high_or_out;
  max_height = std::max(max_height, o.max_height);
  play.merge(o.play);
}

nlohmann::json BallHeightStats::to_json() const {
  return {{"cycles", cycles},
          {"sim_seconds", seconds},
          {"cycles_above_low", cycles_above_low},
          {"low_fraction", low_fraction()},
          {"flights", flights},
          {"flights_per_minute", flights_per_minute()},
          {"high_or_out", high_or_out},
          {"high_or_out_per_hour", high_or_out_per_hour()},
          {"max_height", max_height},
          {"perceived_goals", perceived_goals()},
          {"goals_overruled", play.goals_overruled},
          {"overruled_share", overruled_share()},
          {"play", play.to_json()}};
}

BallHeightWatch::BallHeightWatch(const BallHeightOptions& o, double control_period)
    : low_(o.low_height), flight_(o.flight_height), high_(o.high_height), period_(control_period) {
  const char* t = std::getenv("KICKER_HEIGHT_TRACE");
  trace_ = t && *t && *t != '0';
}

void BallHeightWatch::observe(const SimTable& sim) {
  const BallState ball = sim.ball();
  const double z = ball.position.z;
  ++stats_.cycles;
  stats_.seconds += period_;
  stats_.cycles_above_low += z > low_;
  stats_.max_height = std::max(stats_.max_height, z);
  stats_.flights += flights_.add(z > flight_);
  const bool started = events_.add(z > high_ || sim.ball_out_of_play());
  stats_.high_or_out += started;
  if (!trace_) return;
  recent_[static_cast<std::size_t>(seen_++ % static_cast<std::int64_t>(recent_.size()))] = ball;
  if (started) {
    std::fprintf(stderr, "[height %.2f] ball above %.2f m or out of play; the cycles before:\n", sim.time(), high_);
    for (std::int64_t k = std::max<std::int64_t>(0, seen_ - static_cast<std::int64_t>(recent_.size())); k < seen_; ++k) {
      const BallState& b = recent_[static_cast<std::size_t>(k % static_cast<std::int64_t>(recent_.size()))];
      std::fprintf(stderr, "  p (%.3f, %.3f, %.3f) v (%.2f, %.2f, %.2f)\n", b.position.x, b.position.y, b.position.z,
                   b.velocity.x, b.velocity.y, b.velocity.z);
    }
  }
}

BallHeightStats measure_ball_height(const MdpEnvConfig& env, const BallHeightOptions& o,
                                    const std::function<void(double)>& progress) {
  if (o.envs < 1 || o.threads < 1) throw std::invalid_argument("ball height: envs and threads must be at least 1");
  const double period = env.sim.control_period;
  const std::int64_t total = static_cast<std::int64_t>(std::ceil(o.minutes * 60 / period));
  const std::int64_t quota = (total + o.envs - 1) / o.envs;  // cycles per env
  std::vector<BallHeightStats> per_env(static_cast<std::size_t>(o.envs));
  std::mutex mutex;
  std::int64_t done = 0;  // cycles of every env, under the mutex
  ThreadPool pool(std::min(o.threads, o.envs));
  pool.run(o.envs, [&](int i) {
    MdpEnv e(env);
    BallHeightWatch watch(o, period);
    e.set_cycle_observer([&](const SimTable& sim) { watch.observe(sim); });
    const auto index = static_cast<std::uint64_t>(i);
    RandomSelector selector(derive_seed(o.seed, index, 0));
    std::int64_t reported = 0;
    auto report = [&] {
      if (!progress) return;
      std::lock_guard<std::mutex> lock(mutex);
      done += watch.stats().cycles - reported;
      reported = watch.stats().cycles;
      progress(static_cast<double>(done) * period);
    };
    for (std::uint64_t episode = 1; watch.stats().cycles < quota; ++episode) {
      auto [state, info] = e.reset(derive_seed(o.seed, index, episode));
      for (;;) {
        MdpAction a = selector.choose(MdpState{state}, info.action_mask);
        MdpStepResult r = e.step(a.id);
        watch.stats().play.add_step(r);
        state = r.observation;
        info = std::move(r.info);
        const bool over = r.terminated || r.truncated;
        if (over || watch.stats().cycles >= quota) {
          // an episode cut off at the quota counts as truncated
          watch.stats().play.add_episode(info, !r.terminated);
          report();
          break;
        }
        report();
      }
    }
    per_env[static_cast<std::size_t>(i)] = watch.stats();
  });
  BallHeightStats total_stats;
  for (const BallHeightStats& s : per_env) total_stats.merge(s);
  return total_stats;
}

}  // namespace kicker
