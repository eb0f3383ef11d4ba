// Estimate: one fitted value with its standard uncertainty (1 σ) and how
// many data went into it, as `kicker fit` reports each parameter.
#pragma once

#include <string>

namespace kicker {

struct Estimate {
  double value = 0;
  double sigma = 0;   // standard uncertainty, same unit as value
  int samples = 0;    // data used (frames, cycles, events)
  std::string data;   // what they were, for the report ("412 free-roll windows, 10300 frames")
  bool ok() const { return samples > 0; }
};

}  // namespace kicker
