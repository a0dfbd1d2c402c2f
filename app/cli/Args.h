#pragma once
// Argument parsing and exit codes shared by the wirecal-cli commands.

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace wirecal::cli {

constexpr int kOk = 0;
constexpr int kFailed = 1;
constexpr int kBadInput = 2;

// Parses --flag VALUE and --switch arguments; unknown flags are errors.
struct Args {
  std::map<std::string, std::string> values;
  std::vector<std::string> switches;
  bool has(const std::string& s) const {
    for (const auto& x : switches)
      if (x == s) return true;
    return false;
  }
};

inline std::optional<Args> parse(const std::vector<std::string>& argv,
                                 const std::vector<std::string>& with_value,
                                 const std::vector<std::string>& switches, std::string& error) {
  Args a;
  for (size_t i = 0; i < argv.size(); ++i) {
    const std::string& s = argv[i];
    bool known = false;
    for (const auto& w : with_value)
      if (s == w) {
        if (i + 1 >= argv.size()) {
          error = s + " needs a value";
          return std::nullopt;
        }
        if (a.values.count(s)) {
          error = s + " is given twice";
          return std::nullopt;
        }
        a.values[s] = argv[++i];
        known = true;
      }
    for (const auto& w : switches)
      if (s == w) {
        a.switches.push_back(s);
        known = true;
      }
    if (!known) {
      error = "unknown argument '" + s + "'";
      return std::nullopt;
    }
  }
  return a;
}

}  // namespace wirecal::cli
