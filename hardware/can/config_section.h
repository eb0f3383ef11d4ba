// load_config_section: one top-level section of a shared config file
// (configs/hardware.json holds "can", "drives", "camera", "runner"), read
// with JsonConfig so that errors name the file and the full dotted key, and
// with unknown keys rejected inside that section only.
#pragma once

#include <filesystem>
#include <string>

#include "kicker/env/world/json_config.h"

namespace kicker {

// a document holding only {"<section>": ...} of `file`; a missing section →
// ConfigError naming the file and key
JsonConfig load_config_section(const std::filesystem::path& file, const std::string& section);

}  // namespace kicker
