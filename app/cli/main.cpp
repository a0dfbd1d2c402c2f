// wirecal-cli: the headless command line (interchange contract). Exit codes: 0 success, 2 bad usage
// or bad input (message on stderr), 1 the computation ran but failed.

#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "Report.h"
#include "calib/Calibration.h"
#include "session/CsvImport.h"
#include "session/ResultJson.h"

namespace {

constexpr int kOk = 0;
constexpr int kFailed = 1;
constexpr int kBadInput = 2;

const char* kUsage =
    "usage:\n"
    "  wirecal-cli --version\n"
    "  wirecal-cli solve --input FILE [--reference ROBOT] [--frame-method joint|register|points|paper]\n"
    "                    [--estimate-offset] [--json]\n";

int usageError(const std::string& message) {
  std::cerr << "wirecal-cli: " << message << "\n" << kUsage;
  return kBadInput;
}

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

std::optional<Args> parse(const std::vector<std::string>& argv, const std::vector<std::string>& with_value,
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

int solve(const std::vector<std::string>& argv) {
  std::string error;
  auto args =
      parse(argv, {"--input", "--reference", "--frame-method"}, {"--estimate-offset", "--json"}, error);
  if (!args) return usageError("solve: " + error);
  if (!args->values.count("--input")) return usageError("solve: --input FILE is required");
  const std::string input = args->values["--input"];

  wirecal::calib::CalibrationOptions options;
  if (args->values.count("--frame-method")) {
    auto m = wirecal::calib::frameMethodFromString(args->values["--frame-method"]);
    if (!m)
      return usageError("solve: unknown --frame-method '" + args->values["--frame-method"] +
                        "' (use joint, register, points or paper)");
    options.frame_method = *m;
  }
  options.estimate_offset = args->has("--estimate-offset");
  if (!options.isValid(&error)) return usageError("solve: " + error);

  auto imported = wirecal::session::importMeasurementCsvFile(input);
  if (auto* e = std::get_if<wirecal::session::ImportError>(&imported)) {
    std::cerr << "wirecal-cli: " << e->toString() << "\n";
    return kBadInput;
  }
  const auto& session = std::get<wirecal::session::Session>(imported);
  const std::string reference = args->values.count("--reference") ? args->values["--reference"] : "";
  auto problem = session.toProblem(reference);
  if (!problem) {
    std::string names;
    for (const auto& r : session.robots)
      names += (names.empty() ? "" : ", ") + r.name;
    std::cerr << "wirecal-cli: --reference '" << reference << "' is not a robot in " << input
              << " (robots: " << names << ")\n";
    return kBadInput;
  }
  if (const std::string bad = wirecal::calib::validateProblem(*problem); !bad.empty()) {
    std::cerr << "wirecal-cli: " << input << ": " << bad << "\n";
    return kBadInput;
  }
  const auto result = wirecal::calib::solveCalibration(*problem, options);
  if (args->has("--json")) {
    std::cout << wirecal::session::resultToJson(result, *problem);
  } else if (result.ok()) {
    std::cout << wirecal::cli::solveReport(result, *problem,
                                           std::filesystem::path(input).filename().string());
  }
  if (!result.ok()) {
    std::cerr << "wirecal-cli: the calibration failed: " << result.message << "\n";
    return kFailed;
  }
  return kOk;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    std::vector<std::string> args(argv + 1, argv + argc);
    if (args.empty()) return usageError("no command given");
    const std::string cmd = args[0];
    args.erase(args.begin());
    if (cmd == "--version" || cmd == "version") {
      std::cout << "wirecal-cli " << WIRECAL_VERSION << "\n";
      return kOk;
    }
    if (cmd == "--help" || cmd == "-h" || cmd == "help") {
      std::cout << kUsage;
      return kOk;
    }
    if (cmd == "solve") return solve(args);
    return usageError("unknown command '" + cmd + "'");
  } catch (const std::exception& e) {
    std::cerr << "wirecal-cli: internal error: " << e.what() << "\n";
    return kFailed;
  }
}
