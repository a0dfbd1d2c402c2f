// The command line as a user runs it: real process, real files, exit codes and output.

#include <catch2/catch.hpp>

#include <sys/wait.h>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "support/SyntheticCell.h"

namespace {
struct Run {
  int code = -1;
  std::string out;
};

Run run(const std::string& args) {
  const std::string cmd = std::string(WIRECAL_CLI_PATH) + " " + args + " 2>&1";
  Run r;
  FILE* p = popen(cmd.c_str(), "r");
  REQUIRE(p);
  std::array<char, 4096> buf{};
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0)
    r.out.append(buf.data(), n);
  const int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

std::string shared(const std::string& rel) {
  return std::string(WIRECAL_SHARED_DIR) + "/data/" + rel;
}

std::string writeTemp(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / "wirecal-cli-test";
  std::filesystem::create_directories(dir);
  const auto path = dir / name;
  std::ofstream(path) << text;
  return path.string();
}

const std::string kHeader = "robot,point,sample,wire_length_mm,x_mm,y_mm,z_mm\n";
}  // namespace

TEST_CASE("The version flag prints the version", "[cli]") {
  const auto r = run("--version");
  CHECK(r.code == 0);
  CHECK_THAT(r.out, Catch::StartsWith("wirecal-cli " WIRECAL_VERSION));
}

TEST_CASE("solve prints the ABB pose in the KUKA frame with rejected samples and warnings", "[cli]") {
  const auto r = run("solve --input " + shared("mao2023/dual_robot.csv") + " --reference KUKA");
  CHECK(r.code == 0);
  CHECK_THAT(r.out, Catch::Contains("T_KUKA_ABB"));
  CHECK_THAT(r.out, Catch::Contains("rejected: 6 (stale"));
  CHECK_THAT(r.out, Catch::Contains("Warnings"));
}

TEST_CASE("solve --json prints the wirecal.result/1 schema", "[cli]") {
  const auto r = run("solve --input " + shared("mao2023/dual_robot.csv") + " --reference KUKA --json");
  REQUIRE(r.code == 0);
  for (const char* key : {"\"schema\": \"wirecal.result/1\"",
                          "\"reference\": \"KUKA\"",
                          "\"frame_method\": \"joint\"",
                          "\"wire_offset_mm\"",
                          "\"wire_offset_sd_mm\": null",
                          "\"T_reference_robot\"",
                          "\"sd_translation_mm\"",
                          "\"sd_rotation_deg\"",
                          "\"tool_frame\"",
                          "\"points\"",
                          "\"position_mm\"",
                          "\"sd_mm\"",
                          "\"rms_mm\"",
                          "\"samples\"",
                          "\"rejected\"",
                          "\"stale\"",
                          "\"checks\"",
                          "\"inter_point_distances\"",
                          "\"mapped_residuals\"",
                          "\"split_half\"",
                          "\"warnings\""})
    CHECK_THAT(r.out, Catch::Contains(key));
}

TEST_CASE("solve with --estimate-offset reports the estimate and its sd", "[cli]") {
  wirecal::testing::CellSpec spec;
  spec.wire_offset_mm = 2.0;
  const auto csv = writeTemp("offset.csv", wirecal::testing::toCsv(wirecal::testing::makeCell(spec).problem));
  const auto r = run("solve --input " + csv + " --estimate-offset --json");
  CHECK(r.code == 0);
  CHECK_FALSE(r.out.find("\"wire_offset_sd_mm\": null") != std::string::npos);
}

TEST_CASE("Bad input gets a clear message and exit code 2", "[cli]") {
  struct Case {
    std::string name, text, expect;
  };
  const std::string row = "A,1,1,500,1000,0,500\n";
  const std::vector<Case> cases = {
      {"missing.csv", "robot,point,sample,wire_length_mm,x_mm,y_mm\nA,1,1,500,1,2\n", "z_mm"},
      {"nonnumeric.csv", kHeader + "A,1,1,abc,1000,0,500\n", "wire_length_mm"},
      {"nan.csv", kHeader + "A,1,1,500,nan,0,500\n", "x_mm"},
      {"inf.csv", kHeader + "A,1,1,500,1000,inf,500\n", "y_mm"},
      {"duplicate.csv", kHeader + row + row, "duplicate"},
      {"empty.csv", "", "empty"},
  };
  for (const auto& c : cases) {
    INFO(c.name);
    const auto r = run("solve --input " + writeTemp(c.name, c.text));
    CHECK(r.code == 2);
    CHECK_THAT(r.out, Catch::Contains(c.expect, Catch::CaseSensitive::No));
  }
  // Line numbers are named.
  const auto r = run("solve --input " + writeTemp("line.csv", kHeader + row + "A,1,2,500,1000,zz,500\n"));
  CHECK(r.code == 2);
  CHECK_THAT(r.out, Catch::Contains(":3"));
}

TEST_CASE("Too few samples, an unknown reference and bad flags exit 2", "[cli]") {
  std::string few = kHeader;
  for (int j = 1; j <= 3; ++j)
    few += "A,1," + std::to_string(j) + ",500," + std::to_string(1000 + j * 50) + ",0,500\n";
  auto r = run("solve --input " + writeTemp("few.csv", few));
  CHECK(r.code == 2);
  CHECK_THAT(r.out, Catch::Contains("at least 4"));
  r = run("solve --input " + shared("mao2023/dual_robot.csv") + " --reference FANUC");
  CHECK(r.code == 2);
  CHECK_THAT(r.out, Catch::Contains("FANUC"));
  CHECK_THAT(r.out, Catch::Contains("ABB, KUKA"));
  r = run("solve --input " + shared("mao2023/dual_robot.csv") + " --frame-method magic");
  CHECK(r.code == 2);
  r = run("solve");
  CHECK(r.code == 2);
  r = run("solve --input /nonexistent/file.csv");
  CHECK(r.code == 2);
  r = run("frobnicate");
  CHECK(r.code == 2);
}

TEST_CASE("Collinear calibration points exit 1: the computation ran but failed", "[cli]") {
  wirecal::testing::CellSpec spec;
  spec.points_G = {wirecal::geometry::Vec3(0, 0, 170), wirecal::geometry::Vec3(0, 0, 85),
                   wirecal::geometry::Vec3(0, 0, 10)};
  const auto csv =
      writeTemp("collinear.csv", wirecal::testing::toCsv(wirecal::testing::makeCell(spec).problem));
  const auto r = run("solve --input " + csv);
  CHECK(r.code == 1);
  CHECK_THAT(r.out, Catch::Contains("collinear"));
}

TEST_CASE("A one-point file solves and says why there is no tool frame", "[cli]") {
  const auto r = run("solve --input " + shared("robotcali/irb120_single_point.csv"));
  CHECK(r.code == 0);
  CHECK_THAT(r.out, Catch::Contains("no tool frame"));
  CHECK_THAT(r.out, Catch::Contains("951"));
}
