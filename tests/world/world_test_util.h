// Helpers shared by the tests in tests/world: a scratch directory that
// cleans up after itself, a working-directory guard, JSON file round trips,
// and a way to capture the message of the ConfigError a call throws.
#pragma once

#include <gtest/gtest.h>

#include <exception>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>

#include <nlohmann/json.hpp>

#include "kicker/env/world/config_error.h"

namespace kicker::test {

namespace fs = std::filesystem;

inline fs::path source_dir() { return fs::path(KICKER_SOURCE_DIR); }
inline fs::path config_path(std::string_view name) { return source_dir() / "configs" / name; }

// a fresh, uniquely named directory under the system temp directory,
// removed with everything in it when the object goes out of scope
class ScratchDir {
 public:
  ScratchDir() {
    const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string stem = "kicker_world_test";
    if (info) stem += std::string("_") + info->test_suite_name() + "_" + info->name();
    std::random_device rd;
    for (int attempt = 0; attempt < 100; ++attempt) {
      fs::path candidate = fs::temp_directory_path() / (stem + "_" + std::to_string(rd()));
      std::error_code ec;
      if (fs::create_directory(candidate, ec)) {
        path_ = candidate;
        return;
      }
    }
    throw std::runtime_error("cannot create a scratch directory");
  }
  ~ScratchDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;

  const fs::path& path() const { return path_; }
  fs::path operator/(const fs::path& p) const { return path_ / p; }

 private:
  fs::path path_;
};

// changes the working directory for the lifetime of the object
class CwdGuard {
 public:
  explicit CwdGuard(const fs::path& dir) : saved_(fs::current_path()) { fs::current_path(dir); }
  ~CwdGuard() {
    std::error_code ec;
    fs::current_path(saved_, ec);
  }
  CwdGuard(const CwdGuard&) = delete;
  CwdGuard& operator=(const CwdGuard&) = delete;

 private:
  fs::path saved_;
};

inline void write_text(const fs::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary);
  ASSERT_TRUE(out) << "cannot write " << file;
  out << text;
}

inline nlohmann::json read_json(const fs::path& file) {
  std::ifstream in(file);
  EXPECT_TRUE(in) << "cannot read " << file;
  return nlohmann::json::parse(in);
}

inline void write_json(const fs::path& file, const nlohmann::json& j) { write_text(file, j.dump(2)); }

// runs f and returns the message of the ConfigError it throws; records a
// test failure (and returns "") when it throws anything else or nothing
template <class F>
std::string config_error_of(F&& f) {
  try {
    std::forward<F>(f)();
  } catch (const ConfigError& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected a ConfigError, got another exception: " << e.what();
    return "";
  } catch (...) {
    ADD_FAILURE() << "expected a ConfigError, got a non-standard exception";
    return "";
  }
  ADD_FAILURE() << "expected a ConfigError, nothing was thrown";
  return "";
}

// for EXPECT_PRED_FORMAT2: the message contains the needle
inline ::testing::AssertionResult contains(const char* msg_expr, const char* needle_expr,
                                           const std::string& msg, const std::string& needle) {
  if (msg.find(needle) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << msg_expr << " does not contain " << needle_expr
                                       << "\n  message: \"" << msg << "\"\n  wanted:  \"" << needle
                                       << "\"";
}

// "key 'a.b'" as the loaders write it
inline std::string key_of(std::string_view dotted) { return "key '" + std::string(dotted) + "'"; }

}  // namespace kicker::test

#define EXPECT_CONTAINS(msg, needle) EXPECT_PRED_FORMAT2(::kicker::test::contains, msg, needle)
