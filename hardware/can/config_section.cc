#include "kicker/hardware/can/config_section.h"

#include <nlohmann/json.hpp>

namespace kicker {

JsonConfig load_config_section(const std::filesystem::path& file, const std::string& section) {
  JsonConfig whole = JsonConfig::load(file);  // reports missing files and syntax errors
  (void)whole.root().at(section);             // reports a missing or non-object section
  nlohmann::json only;
  only[section] = whole.json().at(section);  // as read, with the active overlays
  return JsonConfig::parse(only.dump(), file);
}

}  // namespace kicker
