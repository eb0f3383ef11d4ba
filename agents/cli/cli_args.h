// CliArgs: the small option parser shared by the `kicker` subcommands:
// "--name value" and "--flag", with --help text and errors that name the
// option.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace kicker::cli {

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class CliArgs {
 public:
  struct Option {
    std::string name, value_name, help, fallback;  // value_name empty → a flag
  };
  CliArgs(std::string command, std::string summary, std::vector<Option> options);

  // parses argv after the subcommand; returns false when --help was asked
  bool parse(int argc, char** argv);
  std::string help() const;

  bool flag(const std::string& name) const;
  bool has(const std::string& name) const;
  std::string str(const std::string& name) const;  // the value or its fallback
  // the value, or "" when the option was not given and has no fallback
  std::string optional_str(const std::string& name) const { return has(name) ? str(name) : option(name).fallback; }
  double number(const std::string& name) const;
  std::int64_t integer(const std::string& name) const;
  std::uint64_t seed(const std::string& name) const;

 private:
  const Option& option(const std::string& name) const;
  std::string command_, summary_;
  std::vector<Option> options_;
  std::map<std::string, std::string> values_;
};

}  // namespace kicker::cli
