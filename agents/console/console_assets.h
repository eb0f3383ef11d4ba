// console_assets: the page's static files (agents/console/web/), embedded
// in the binary at build time (embed_assets.cmake), so the console needs no
// files beside the program on the robot's PC.
#pragma once

#include <span>
#include <string_view>

namespace kicker {

struct ConsoleAsset {
  std::string_view path;  // "/index.html", "/console.js", ...
  std::string_view mime;
  std::string_view data;
};

std::span<const ConsoleAsset> console_assets();
// nullptr when there is no such file
const ConsoleAsset* find_console_asset(std::string_view path);

}  // namespace kicker
