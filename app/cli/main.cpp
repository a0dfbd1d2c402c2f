// wirecal-cli: the headless command line (interchange contract). Exit codes: 0 success, 2 bad usage
// or bad input (message on stderr), 1 the computation ran but failed.

#include <charconv>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "Args.h"
#include "Report.h"
#include "SensorCommand.h"
#include "calib/Calibration.h"
#include "calib/MonteCarlo.h"
#include "calib/TcpCalibration.h"
#include "session/CsvImport.h"
#include "session/PoseCsvImport.h"
#include "session/ResultJson.h"

namespace {

using wirecal::cli::Args;
using wirecal::cli::kBadInput;
using wirecal::cli::kFailed;
using wirecal::cli::kOk;
using wirecal::cli::parse;

const char* kUsage =
    "usage:\n"
    "  wirecal-cli --version\n"
    "  wirecal-cli solve --input FILE [--reference ROBOT] [--frame-method joint|register|points|paper]\n"
    "                    [--estimate-offset] [--point-of-use X,Y,Z] [--monte-carlo N] [--json]\n"
    "  wirecal-cli plan --input FILE [--reference ROBOT] [--point-of-use X,Y,Z] [--json]\n"
    "  wirecal-cli tcp --input POSES.csv --convention kuka|abb|fanuc|ur|staubli|yaskawa [--json]\n";

std::string usageText() {
  return std::string(kUsage) + wirecal::cli::kSensorUsage;
}

int usageError(const std::string& message) {
  std::cerr << "wirecal-cli: " << message << "\n" << usageText();
  return kBadInput;
}

// "X,Y,Z" in the C locale; all three finite.
std::optional<wirecal::geometry::Vec3> parseXyz(const std::string& text) {
  wirecal::geometry::Vec3 v;
  size_t start = 0;
  for (int k = 0; k < 3; ++k) {
    const size_t end = k < 2 ? text.find(',', start) : text.size();
    if (end == std::string::npos) return std::nullopt;
    const std::string part = text.substr(start, end - start);
    double d = 0;
    const auto r = std::from_chars(part.data(), part.data() + part.size(), d);
    if (part.empty() || r.ec != std::errc() || r.ptr != part.data() + part.size() || !std::isfinite(d))
      return std::nullopt;
    v[k] = d;
    start = end + 1;
  }
  return v;
}

// Imports a measurement file and builds the solver's input; on failure prints why and sets the exit code.
std::optional<wirecal::calib::Problem> loadProblem(const std::string& input, const std::string& reference,
                                                   int& code) {
  auto imported = wirecal::session::importMeasurementCsvFile(input);
  if (auto* e = std::get_if<wirecal::session::ImportError>(&imported)) {
    std::cerr << "wirecal-cli: " << e->toString() << "\n";
    code = kBadInput;
    return std::nullopt;
  }
  const auto& session = std::get<wirecal::session::Session>(imported);
  auto problem = session.toProblem(reference);
  if (!problem) {
    std::string names;
    for (const auto& r : session.robots)
      names += (names.empty() ? "" : ", ") + r.name;
    std::cerr << "wirecal-cli: --reference '" << reference << "' is not a robot in " << input
              << " (robots: " << names << ")\n";
    code = kBadInput;
  }
  return problem;
}

// --point-of-use X,Y,Z into the options; false (and the exit code) when it is malformed.
bool readPointOfUse(const Args& args, const std::string& command, wirecal::calib::CalibrationOptions& options,
                    int& code) {
  const auto it = args.values.find("--point-of-use");
  if (it == args.values.end()) return true;
  const auto q = parseXyz(it->second);
  if (!q) {
    code = usageError(command + ": --point-of-use needs X,Y,Z in mm in the reference frame, e.g. 1200,0,300");
    return false;
  }
  options.point_of_use_mm = *q;
  return true;
}

int solve(const std::vector<std::string>& argv) {
  std::string error;
  auto args = parse(argv, {"--input", "--reference", "--frame-method", "--point-of-use", "--monte-carlo"},
                    {"--estimate-offset", "--json"}, error);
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
  int code = kOk;
  if (!readPointOfUse(*args, "solve", options, code)) return code;
  if (!options.isValid(&error)) return usageError("solve: " + error);

  const std::string reference = args->values.count("--reference") ? args->values["--reference"] : "";
  auto problem = loadProblem(input, reference, code);
  if (!problem) return code;
  if (const std::string bad = wirecal::calib::validateProblem(*problem); !bad.empty()) {
    std::cerr << "wirecal-cli: " << input << ": " << bad << "\n";
    return kBadInput;
  }
  int mc_runs = 0;
  if (args->values.count("--monte-carlo")) {
    const std::string& t = args->values["--monte-carlo"];
    const auto r = std::from_chars(t.data(), t.data() + t.size(), mc_runs);
    if (r.ec != std::errc() || r.ptr != t.data() + t.size() || mc_runs < 2 || mc_runs > 100000)
      return usageError("solve: --monte-carlo needs a number of runs from 2 to 100000");
  }
  const auto result = wirecal::calib::solveCalibration(*problem, options);
  std::optional<wirecal::calib::MonteCarloResult> mc;
  if (mc_runs > 0 && result.ok()) {
    mc = wirecal::calib::monteCarlo(*problem, options, result, mc_runs, 1, [](int done, int total) {
      if (done % 10 == 0 || done == total) std::cerr << "monte carlo: " << done << "/" << total << "\n";
      return true;
    });
  }
  const auto* mcp = mc ? &*mc : nullptr;
  if (args->has("--json")) {
    std::cout << wirecal::session::resultToJson(result, *problem, mcp);
  } else if (result.ok()) {
    std::cout << wirecal::cli::solveReport(result, *problem, std::filesystem::path(input).filename().string(),
                                           mcp);
  }
  if (!result.ok()) {
    std::cerr << "wirecal-cli: the calibration failed: " << result.message << "\n";
    return kFailed;
  }
  return kOk;
}

int plan(const std::vector<std::string>& argv) {
  std::string error;
  auto args = parse(argv, {"--input", "--reference", "--point-of-use"}, {"--json"}, error);
  if (!args) return usageError("plan: " + error);
  if (!args->values.count("--input")) return usageError("plan: --input FILE is required");
  wirecal::calib::CalibrationOptions options;
  int code = kOk;
  if (!readPointOfUse(*args, "plan", options, code)) return code;
  const std::string reference = args->values.count("--reference") ? args->values["--reference"] : "";
  auto problem = loadProblem(args->values["--input"], reference, code);
  if (!problem) return code;
  const wirecal::calib::GuidanceOptions g;
  const auto p = wirecal::calib::plan(*problem, options, g);
  if (!p.ok) {
    std::cerr << "wirecal-cli: planning failed: " << p.error << "\n";
    return kFailed;
  }
  if (args->has("--json")) {
    std::cout << wirecal::session::planToJson(p, g);
  } else {
    std::cout << wirecal::cli::planReport(p, g);
  }
  return kOk;
}

int tcp(const std::vector<std::string>& argv) {
  std::string error;
  auto args = parse(argv, {"--input", "--convention"}, {"--json"}, error);
  if (!args) return usageError("tcp: " + error);
  if (!args->values.count("--input") || !args->values.count("--convention"))
    return usageError("tcp: --input POSES.csv and --convention are required");
  const auto brand = wirecal::geometry::brandFromString(args->values["--convention"]);
  if (!brand)
    return usageError("tcp: unknown --convention '" + args->values["--convention"] +
                      "' (use kuka, abb, fanuc, ur, staubli or yaskawa)");
  auto imported = wirecal::session::importFlangePosesCsvFile(args->values["--input"], *brand);
  if (auto* e = std::get_if<wirecal::session::ImportError>(&imported)) {
    std::cerr << "wirecal-cli: " << e->toString() << "\n";
    return kBadInput;
  }
  std::vector<wirecal::calib::FlangePose> poses;
  for (const auto& row : std::get<std::vector<wirecal::session::FlangePoseRow>>(imported))
    poses.push_back({row.pose, row.R, row.position_mm});
  const auto r = wirecal::calib::calibrateTcp(poses);
  if (!r.ok) {
    std::cerr << "wirecal-cli: the TCP calibration failed: " << r.error << "\n";
    return kFailed;
  }
  if (args->has("--json")) {
    std::cout << wirecal::session::tcpResultToJson(r, poses);
  } else {
    std::cout << wirecal::cli::tcpReport(r, poses);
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
      std::cout << usageText();
      return kOk;
    }
    if (cmd == "solve") return solve(args);
    if (cmd == "tcp") return tcp(args);
    if (cmd == "sensor") {
      if (args.empty() || args.front() != "read") return usageError("sensor: the command is 'sensor read'");
      args.erase(args.begin());
      return wirecal::cli::sensorRead(args);
    }
    if (cmd == "plan") return plan(args);
    return usageError("unknown command '" + cmd + "'");
  } catch (const std::exception& e) {
    std::cerr << "wirecal-cli: internal error: " << e.what() << "\n";
    return kFailed;
  }
}
