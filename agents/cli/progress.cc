#include "progress.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace kicker::cli {

Progress::Progress(std::string label, double total, std::string unit)
    : label_(std::move(label)), unit_(std::move(unit)), total_(total), tty_(isatty(2) != 0) {
  start_ = last_ = std::chrono::steady_clock::now();
}

void Progress::update(double done) {
  done_ = done;
  auto now = std::chrono::steady_clock::now();
  double since = std::chrono::duration<double>(now - last_).count();
  if (since < (tty_ ? 0.2 : 5.0)) return;
  last_ = now;
  draw(false);
}

void Progress::finish() { draw(true); }

void Progress::draw(bool final) {
  double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  double rate = elapsed > 0 ? done_ / elapsed : 0;
  double frac = total_ > 0 ? std::clamp(done_ / total_, 0.0, 1.0) : 1.0;
  double eta = rate > 0 ? (total_ - done_) / rate : 0;
  const int width = 30;
  int filled = static_cast<int>(frac * width);
  std::string bar(filled, '#');
  bar += std::string(width - filled, '.');
  std::fprintf(stderr, "%s%s [%s] %5.1f%% %.4g/%.4g %s, %.3g %s/s, ETA %.0f s%s%s%s", tty_ ? "\r" : "",
               label_.c_str(), bar.c_str(), 100 * frac, done_, total_, unit_.c_str(), rate, unit_.c_str(), eta,
               note_.empty() ? "" : ", ", note_.c_str(), final || !tty_ ? "\n" : "");
  std::fflush(stderr);
}

}  // namespace kicker::cli
