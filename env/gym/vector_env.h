// VectorEnv: N copies of an environment stepped together on a pool of
// threads (EnvPool's idea, Gymnasium's next-step autoreset). Env i is reset
// with a seed derived from (seed, i) and, after each episode, from (seed,
// i, episode): results never depend on thread timing. The env is written
// once and pooled generically; Env needs
//   std::pair<Obs, Info> reset(std::uint64_t seed);
//   Result step(Action);   // Result has observation, reward, terminated,
//                          // truncated, info
// Next-step autoreset: the step after an episode ended ignores its action
// for that env, resets it and returns the reset observation with reward 0
// and `autoreset` set.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace kicker {

// splitmix64: independent seeds from (seed, index, episode)
inline std::uint64_t derive_seed(std::uint64_t seed, std::uint64_t index, std::uint64_t episode = 0) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ULL * (index + 1) + 0xBF58476D1CE4E5B9ULL * episode;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

// a fixed pool of threads running one job per index; the thread calling
// run() works too, and every thread claims the next index as it becomes
// free. The caller starting at once matters for short jobs (a RodEnv step
// is about 50 us, a thread's wake-up on these machines tens of us): a
// worker that wakes late finds the jobs taken and the caller never waits
// for it.
class ThreadPool {
 public:
  // threads: the threads running jobs in all, the caller of run() included
  // (1: run() runs every job itself)
  explicit ThreadPool(int threads);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;
  // runs job(i) for i in [0, n), returns when all are done; the first
  // exception thrown by a job is rethrown here (the jobs not yet started
  // on that thread are then skipped). Not reentrant: one run() at a time.
  void run(int n, const std::function<void(int)>& job);
  int threads() const { return static_cast<int>(workers_.size()) + 1; }

 private:
  void work();
  // runs jobs until none is left; the first error is kept in error_
  void claim(const std::function<void(int)>& job, int n);
  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable start_, done_;
  const std::function<void(int)>* job_ = nullptr;
  int n_ = 0;
  int active_ = 0;     // workers inside the current run's jobs
  bool open_ = false;  // the current run still takes workers
  std::uint64_t generation_ = 0;
  std::atomic<int> next_{0};
  bool stop_ = false;
  std::exception_ptr error_;
};

template <class Env, class Obs, class Info, class Result, class Action>
class VectorEnv {
 public:
  // make(i) builds env i
  VectorEnv(int n, int threads, const std::function<std::unique_ptr<Env>(int)>& make)
      : pool_(threads), done_(static_cast<std::size_t>(n), false), episodes_(static_cast<std::size_t>(n), 0) {
    for (int i = 0; i < n; ++i) envs_.push_back(make(i));
    results_.resize(static_cast<std::size_t>(n));
  }

  int size() const { return static_cast<int>(envs_.size()); }
  Env& env(int i) { return *envs_[static_cast<std::size_t>(i)]; }

  // resets every env: env i with derive_seed(seed, i)
  std::vector<std::pair<Obs, Info>> reset(std::uint64_t seed) {
    seed_ = seed;
    std::vector<std::pair<Obs, Info>> out(envs_.size());
    pool_.run(size(), [&](int i) {
      const auto k = static_cast<std::size_t>(i);
      episodes_[k] = 0;
      done_[k] = false;
      out[k] = envs_[k]->reset(derive_seed(seed_, k, 0));
    });
    return out;
  }

  struct StepResult {
    Result result;
    bool autoreset = false;  // this entry is a reset, not a step
  };

  // one step of every env (actions[i] for env i)
  const std::vector<StepResult>& step(const std::vector<Action>& actions) {
    pool_.run(size(), [&](int i) {
      const auto k = static_cast<std::size_t>(i);
      StepResult& r = results_[k];
      if (done_[k]) {
        auto [obs, info] = envs_[k]->reset(derive_seed(seed_, k, ++episodes_[k]));
        r.result = Result{};
        r.result.observation = obs;
        r.result.info = std::move(info);
        r.autoreset = true;
        done_[k] = false;
      } else {
        r.result = envs_[k]->step(actions[k]);
        r.autoreset = false;
        done_[k] = r.result.terminated || r.result.truncated;
      }
    });
    return results_;
  }

 private:
  ThreadPool pool_;
  std::vector<std::unique_ptr<Env>> envs_;
  // one byte per env (not vector<bool>'s shared words): threads write their
  // own envs' flags concurrently
  std::vector<char> done_;
  std::vector<std::uint64_t> episodes_;
  std::vector<StepResult> results_;
  std::uint64_t seed_ = 0;
};

}  // namespace kicker
