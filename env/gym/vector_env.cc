#include "kicker/env/gym/vector_env.h"

namespace kicker {

ThreadPool::ThreadPool(int threads) {
  for (int i = 1; i < threads; ++i) workers_.emplace_back([this] { work(); });
}

ThreadPool::~ThreadPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  start_.notify_all();
  for (std::thread& t : workers_) t.join();
}

void ThreadPool::run(int n, const std::function<void(int)>& job) {
  if (n <= 0) return;
  if (workers_.empty() || n == 1) {
    for (int i = 0; i < n; ++i) job(i);
    return;
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    job_ = &job;
    n_ = n;
    next_ = 0;
    error_ = nullptr;
    open_ = true;
    ++generation_;
  }
  start_.notify_all();
  claim(job, n);
  std::unique_lock<std::mutex> lock(mutex_);
  // the jobs are all taken: a worker not yet awake stays out of this run
  open_ = false;
  done_.wait(lock, [this] { return active_ == 0; });
  job_ = nullptr;
  if (error_) std::rethrow_exception(error_);
}

void ThreadPool::claim(const std::function<void(int)>& job, int n) {
  // each job touches only its own index's state, so results do not depend
  // on which thread ran it
  std::exception_ptr error;
  for (int i = next_.fetch_add(1); i < n; i = next_.fetch_add(1)) {
    try {
      job(i);
    } catch (...) {
      error = std::current_exception();
      break;
    }
  }
  if (error) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!error_) error_ = error;
  }
}

void ThreadPool::work() {
  std::uint64_t seen = 0;
  for (;;) {
    const std::function<void(int)>* job;
    int n;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      start_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
      if (!open_) continue;
      ++active_;
      job = job_;
      n = n_;
    }
    claim(*job, n);
    std::lock_guard<std::mutex> lock(mutex_);
    if (--active_ == 0) done_.notify_one();
  }
}

}  // namespace kicker
