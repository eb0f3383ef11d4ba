#include "kicker/hardware/can/config_section.h"

#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

namespace kicker {

JsonConfig load_config_section(const std::filesystem::path& file, const std::string& section) {
  JsonConfig whole = JsonConfig::load(file);  // reports missing files and syntax errors
  (void)whole.root().at(section);             // reports a missing or non-object section
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  nlohmann::json only;
  only[section] = nlohmann::json::parse(text.str()).at(section);
  return JsonConfig::parse(only.dump(), file);
}

}  // namespace kicker
