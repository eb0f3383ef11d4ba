// Helpers for the tests in tests/hardware/can: frames from byte lists, the
// message of a thrown ConfigError, and a scratch config file.
#pragma once

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <string>

#include "kicker/env/world/config_error.h"
#include "kicker/hardware/can/can_transport.h"

namespace kicker::test {

inline std::filesystem::path source_config(const std::string& name) {
  return std::filesystem::path(KICKER_SOURCE_DIR) / "configs" / name;
}

// the message of the ConfigError `f` throws ("" and a test failure if none)
inline std::string config_error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected a ConfigError";
  return "";
}

// a file in the temp directory holding `text`, removed with the object
class TempFile {
 public:
  explicit TempFile(const std::string& text, const std::string& name = "hardware.json") {
    std::random_device rd;
    dir_ = std::filesystem::temp_directory_path() / ("kicker_hw_test_" + std::to_string(rd()));
    std::filesystem::create_directories(dir_);
    path_ = dir_ / name;
    std::ofstream(path_) << text;
  }
  ~TempFile() {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
  const std::filesystem::path& path() const { return path_; }
  const std::filesystem::path& dir() const { return dir_; }

 private:
  std::filesystem::path dir_, path_;
};

// the next frame from `t` (fails the test if there is none or a state event)
inline CanFrame next_frame(CanTransport& t, double timeout = 0) {
  CanEvent e = t.receive(timeout);
  EXPECT_EQ(e.kind, CanEvent::Kind::Frame);
  return e.frame;
}

}  // namespace kicker::test
