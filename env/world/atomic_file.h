// write_file_atomic: every save in Kicker goes through here. The text is
// written to a temporary file beside the target, flushed to disk (fsync), and
// renamed over it, so a crash or kill never leaves a damaged or empty file.
#pragma once

#include <filesystem>
#include <string_view>

namespace kicker {

// throws std::runtime_error naming the file when any step fails
void write_file_atomic(const std::filesystem::path& file, std::string_view text);

}  // namespace kicker
