// JsonConfig: a validating reader over one JSON config file. Every accessor
// checks presence, type and range and throws ConfigError naming the file and
// the dotted key ("configs/table.json: key 'rods.midfield.travel': ...").
// finish() rejects keys nobody read (typos), except keys starting with '_'.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <set>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "kicker/env/world/config_error.h"

namespace kicker {

class JsonConfig {
 public:
  // a position inside the document: one JSON value and the key that led to it
  class Node {
   public:
    bool has(std::string_view name) const;
    Node at(std::string_view name) const;       // object member; missing → error
    double number(std::string_view name, double lo, double hi) const;
    double positive(std::string_view name) const;  // (0, +inf)
    int integer(std::string_view name, int lo, int hi) const;
    std::uint64_t uint64(std::string_view name) const;
    bool boolean(std::string_view name) const;
    std::string string(std::string_view name) const;
    // a path relative to the directory of this config file
    std::filesystem::path file_path(std::string_view name) const;
    template <std::size_t N>
    std::array<double, N> numbers(std::string_view name, double lo, double hi) const;

    [[noreturn]] void fail(std::string_view name, const std::string& what) const;
    const std::string& key() const { return key_; }

   private:
    friend class JsonConfig;
    Node(const JsonConfig* doc, const nlohmann::json* value, std::string key)
        : doc_(doc), value_(value), key_(std::move(key)) {}
    const nlohmann::json& member(std::string_view name) const;
    std::string child_key(std::string_view name) const;

    const JsonConfig* doc_;
    const nlohmann::json* value_;
    std::string key_;
  };

  // reads and parses a file; missing file or malformed JSON → ConfigError
  static JsonConfig load(const std::filesystem::path& file);
  // parses text that came from `file` (used by tests and by load)
  static JsonConfig parse(const std::string& text, const std::filesystem::path& file);

  Node root() const { return Node(this, json_.get(), ""); }
  // the parsed document as it is (for loaders that merge parts of it)
  const nlohmann::json& json() const { return *json_; }
  const std::filesystem::path& file() const { return file_; }
  // throws if the document holds keys that no accessor read
  void finish() const;

 private:
  JsonConfig() = default;
  void mark(const std::string& key) const { used_->insert(key); }

  std::filesystem::path file_;
  std::shared_ptr<nlohmann::json> json_;
  std::shared_ptr<std::set<std::string>> used_;
};

template <std::size_t N>
std::array<double, N> JsonConfig::Node::numbers(std::string_view name, double lo,
                                                double hi) const {
  const nlohmann::json& v = member(name);
  if (!v.is_array() || v.size() != N)
    fail(name, "expected an array of " + std::to_string(N) + " numbers");
  std::array<double, N> out{};
  for (std::size_t i = 0; i < N; ++i) {
    if (!v[i].is_number()) fail(name, "element " + std::to_string(i) + " is not a number");
    out[i] = v[i].get<double>();
    if (!(out[i] >= lo && out[i] <= hi))
      fail(name, "element " + std::to_string(i) + " = " + std::to_string(out[i]) +
                     " is out of range [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
  return out;
}

}  // namespace kicker
