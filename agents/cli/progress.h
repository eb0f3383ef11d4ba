// Progress: a one-line progress bar on stderr with rate and ETA, redrawn at
// most every 0.2 s; plain lines instead when stderr is not a terminal.
#pragma once

#include <chrono>
#include <string>

namespace kicker::cli {

class Progress {
 public:
  Progress(std::string label, double total, std::string unit);
  void update(double done);
  // a short text shown after the ETA (goals, hours, ...)
  void set_note(std::string note) { note_ = std::move(note); }
  // the total may change as the work is found (the sweep's reachable pairs)
  void set_total(double total) { total_ = total; }
  void finish();

 private:
  void draw(bool final);
  std::string label_, unit_, note_;
  double total_, done_ = 0;
  bool tty_;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace kicker::cli
