// ConfigError: what every loader throws for bad input. The message names the
// file and, where there is one, the key (or line) at fault.
#pragma once

#include <stdexcept>
#include <string>

namespace kicker {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace kicker
