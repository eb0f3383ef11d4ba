// Where Kicker's data (configs/, assets/) lives: $KICKER_DATA_DIR if set,
// else the working directory if it holds configs/, else the source tree of
// this build, else the installed share/kicker.
#pragma once

#include <filesystem>

namespace kicker {

std::filesystem::path data_dir();
// a path under data_dir() unless `p` is absolute or exists as given
std::filesystem::path data_path(const std::filesystem::path& p);

}  // namespace kicker
