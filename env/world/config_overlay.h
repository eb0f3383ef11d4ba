// ConfigOverlay: changes to the default configs kept in a file of their own
// (what `kicker fit` writes and every command takes with --overlay F), so a
// calibrated table never edits configs/. One JSON object, keyed by config
// files as they are named under configs/, each a JSON merge patch of that
// file that may only replace values the file already has, with the same
// type (a number for a number, an array of the same length):
//
//   {"table.json": {"contacts": {"ball_field": {"friction": [0.2, 0.005, 0.00036]}}},
//    "sim.json": {"camera": {"latency_cycles": 2}},
//    "_fit": {...}}                      // top-level keys starting with '_' are notes
//
// JsonConfig::load applies the active overlays (in the order given) to every
// file it reads whose trailing path matches a key ("table.json" matches
// configs/table.json; "opponents/blocked.json" matches that file only).
// Every file read is remembered as loaded (after its overlays) so that a
// recording can keep the configs used.
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace kicker {

class ConfigOverlay {
 public:
  // reads and validates the overlay's shape; errors (ConfigError) name the file and key
  static ConfigOverlay load(const std::filesystem::path& file);
  static ConfigOverlay parse(const std::string& text, const std::filesystem::path& file);
  // the entry for `config_file`, if one names it (nullptr otherwise)
  const nlohmann::json* entry_for(const std::filesystem::path& config_file) const;
  // patches `doc`, the parsed `config_file`, in place; throws ConfigError naming
  // this overlay's file and the key when a patched key is not in `doc` or has
  // another type. Returns whether an entry named the file.
  bool apply(const std::filesystem::path& config_file, nlohmann::json& doc) const;
  const nlohmann::json& json() const { return json_; }
  const std::filesystem::path& file() const { return file_; }

 private:
  std::filesystem::path file_;
  nlohmann::json json_;
};

// the overlays JsonConfig::load applies (none by default); the command line sets them once
void set_active_overlays(std::vector<ConfigOverlay> overlays);
std::vector<ConfigOverlay> active_overlays();

// replaces the active overlays while it lives (the virtual table's foreign
// world is loaded under one; the robot's own configs are not)
class ScopedOverlays {
 public:
  explicit ScopedOverlays(std::vector<ConfigOverlay> overlays);
  ~ScopedOverlays();
  ScopedOverlays(const ScopedOverlays&) = delete;
  ScopedOverlays& operator=(const ScopedOverlays&) = delete;

 private:
  std::vector<ConfigOverlay> saved_;
};

// every config file read so far, by path, as read (overlays applied)
std::map<std::string, nlohmann::json> loaded_configs();
// called by JsonConfig::load
void note_loaded_config(const std::filesystem::path& file, const nlohmann::json& doc);

}  // namespace kicker
