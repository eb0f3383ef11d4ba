#include "kicker/env/world/paths.h"

#include <cstdlib>

namespace kicker {

std::filesystem::path data_dir() {
  namespace fs = std::filesystem;
  if (const char* env = std::getenv("KICKER_DATA_DIR"); env && *env) return env;
  std::error_code ec;
  if (fs::is_directory("configs", ec)) return fs::current_path();
  if (fs::is_directory(fs::path(KICKER_SOURCE_DATA_DIR) / "configs", ec)) return KICKER_SOURCE_DATA_DIR;
  return KICKER_INSTALL_DATA_DIR;
}

std::filesystem::path data_path(const std::filesystem::path& p) {
  std::error_code ec;
  if (p.is_absolute() || std::filesystem::exists(p, ec)) return p;
  return data_dir() / p;
}

}  // namespace kicker
