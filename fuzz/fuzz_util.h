// Helpers shared by the fuzz targets of fuzz/: a private copy of configs/
// (so that a fuzzed config can name the files beside it), writing an input
// to a file there, and the one rule every loader must keep: bad input ends
// in a ConfigError that names the file, anything else is a crash.
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "kicker/env/world/config_error.h"

namespace kicker::fuzz {

// a copy of the source tree's configs/ in a directory of this process,
// made on the first call (the fuzzed file is written beside them)
// (in memory where there is /dev/shm: rewriting a file on ext4 flushes it
// to disk on close, 30 ms per input on a busy disk)
inline std::filesystem::path scratch_root() {
  std::error_code ec;
  const std::filesystem::path base =
      std::filesystem::is_directory("/dev/shm", ec) ? std::filesystem::path("/dev/shm") : std::filesystem::temp_directory_path();
  return base / ("kicker-fuzz-" + std::to_string(::getpid()));
}

inline const std::filesystem::path& config_dir() {
  static const std::filesystem::path dir = [] {
    const std::filesystem::path d = scratch_root() / "configs";
    std::filesystem::create_directories(d);
    std::filesystem::copy(std::filesystem::path(KICKER_SOURCE_DIR) / "configs", d,
                          std::filesystem::copy_options::recursive | std::filesystem::copy_options::overwrite_existing);
    std::atexit([] {
      std::error_code ec;
      std::filesystem::remove_all(scratch_root(), ec);
    });
    return d;
  }();
  return dir;
}

// writes `bytes` to config_dir()/name and returns its path
inline std::filesystem::path write_input(const std::string& name, const std::uint8_t* data, std::size_t size) {
  const std::filesystem::path p = config_dir() / name;
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return p;
}

// runs `load`; a ConfigError must name `file` or, for a file it names that
// cannot be read (hardware.json → "table": "x.json"), that file beside it;
// any other exception escapes (libFuzzer reports it as a crash)
template <class F>
void expect_clean(const std::string& file, F&& load) {
  try {
    load();
  } catch (const ConfigError& e) {
    const std::string dir = std::filesystem::path(file).parent_path().string() + "/";
    if (std::strstr(e.what(), file.c_str()) == nullptr && std::strncmp(e.what(), dir.c_str(), dir.size()) != 0) {
      std::fprintf(stderr, "ConfigError without the file name '%s': %s\n", file.c_str(), e.what());
      std::abort();
    }
  }
}

}  // namespace kicker::fuzz
