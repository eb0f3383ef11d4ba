// Image: an RGB picture, 8 bits per channel, rows from the top.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

namespace kicker {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  // width × height × 3
};

// writes a PNG atomically (temporary file, then rename); throws on failure
void write_png(const Image& image, const std::filesystem::path& file);

}  // namespace kicker
