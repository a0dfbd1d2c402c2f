#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <clocale>
#include <filesystem>
#include <fstream>
#include <locale>
#include <sstream>
#include <string>
#include <variant>
#include <vector>

#include "session/CsvExport.h"
#include "session/CsvImport.h"
#include "support/DataSets.h"
#include "support/TempDir.h"

using wirecal::session::ImportError;
using wirecal::session::importMeasurementCsv;
using wirecal::session::importMeasurementCsvFile;
using wirecal::session::ImportResult;
using wirecal::session::Session;
using wirecal::session::sessionToCsv;
using wirecal::session::Vec3;
using wirecal::testing::paperData;
using wirecal::testing::robotCaliData;
using wirecal::testing::TempFile;

namespace {

const std::string kHeader = "robot,point,sample,wire_length_mm,x_mm,y_mm,z_mm\n";

ImportResult parse(const std::string& text, const std::string& source = "test.csv") {
  std::istringstream in(text);
  return importMeasurementCsv(in, source);
}

Session expectSession(const ImportResult& r) {
  if (const auto* e = std::get_if<ImportError>(&r)) FAIL("unexpected import error: " << e->toString());
  return std::get<Session>(r);
}

Session expectSession(const std::string& text) {
  return expectSession(parse(text));
}

ImportError expectError(const std::string& text) {
  const ImportResult r = parse(text);
  if (std::holds_alternative<Session>(r)) FAIL("accepted, but should be rejected:\n" << text);
  return std::get<ImportError>(r);
}

// The error is on `line`, about `column`, and its message contains `fragment`.
void checkError(const ImportError& e, int line, const std::string& column, const std::string& fragment = "") {
  INFO("error: " << e.toString());
  CHECK(e.source == "test.csv");
  CHECK(e.line == line);
  CHECK(e.column == column);
  CHECK_FALSE(e.message.empty());
  if (!fragment.empty()) CHECK_THAT(e.message, Catch::Contains(fragment));
}

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<std::string> splitComma(const std::string& line) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream ss(line);
  while (std::getline(ss, field, ','))
    out.push_back(field);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

// Rewrites a plain (unquoted) CSV text with its columns in the order `perm` (perm[i]: old index of the
// new column i); comment and blank lines are kept.
std::string permuteColumns(const std::string& text, const std::vector<std::size_t>& perm) {
  std::istringstream in(text);
  std::string line, out;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') {
      out += line + "\n";
      continue;
    }
    const auto fields = splitComma(line);
    REQUIRE(fields.size() == perm.size());
    for (std::size_t i = 0; i < perm.size(); ++i)
      out += (i ? "," : "") + fields[perm[i]];
    out += "\n";
  }
  return out;
}

void checkSameSession(const Session& a, const Session& b) {
  REQUIRE(a.robots.size() == b.robots.size());
  for (std::size_t i = 0; i < a.robots.size(); ++i) {
    CHECK(a.robots[i].name == b.robots[i].name);
    CHECK(a.robots[i].brand == b.robots[i].brand);
  }
  REQUIRE(a.points.size() == b.points.size());
  for (std::size_t i = 0; i < a.points.size(); ++i)
    CHECK(a.points[i].number == b.points[i].number);
  REQUIRE(a.samples.size() == b.samples.size());
  for (std::size_t i = 0; i < a.samples.size(); ++i) {
    const auto& x = a.samples[i];
    const auto& y = b.samples[i];
    INFO("sample index " << i);
    CHECK(x.robot == y.robot);
    CHECK(x.point == y.point);
    CHECK(x.sample == y.sample);
    CHECK(x.wire_length_mm == y.wire_length_mm);
    CHECK(x.tcp_mm == y.tcp_mm);
    CHECK(x.enabled == y.enabled);
    CHECK(x.reason == y.reason);
    CHECK(x.validation == y.validation);
    CHECK(x.timestamp == y.timestamp);
    CHECK(x.raw == y.raw);
    CHECK(x.notes == y.notes);
  }
}

}  // namespace

// ---- the real data sets ------------------------------------------------------------------------------

TEST_CASE("the paper's dual-robot file imports with all its samples", "[csv][data]") {
  const Session s = expectSession(importMeasurementCsvFile(paperData("dual_robot.csv")));
  CHECK(s.name == "dual_robot");
  REQUIRE(s.robots.size() == 2);
  CHECK(s.robots[0].name == "ABB");
  CHECK(s.robots[1].name == "KUKA");
  CHECK(s.robots[0].brand.empty());
  CHECK(s.robots[1].brand.empty());
  REQUIRE(s.points.size() == 3);
  for (int k = 0; k < 3; ++k) {
    CHECK(s.points[static_cast<std::size_t>(k)].number == k + 1);
    CHECK_FALSE(s.points[static_cast<std::size_t>(k)].nominal_G_mm.has_value());
  }
  REQUIRE(s.samples.size() == 60);

  const auto& first = s.samples.front();
  CHECK(first.robot == "ABB");
  CHECK(first.point == 1);
  CHECK(first.sample == 1);
  CHECK(first.wire_length_mm == 603.26971);
  CHECK(first.tcp_mm == Vec3(1384.59, -236.38, 819.10));

  const auto& sixth = s.samples[5];  // ABB,1,6,605.784,1186.12,-404.16,614.38
  CHECK(sixth.sample == 6);
  CHECK(sixth.wire_length_mm == 605.784);
  CHECK(sixth.tcp_mm == Vec3(1186.12, -404.16, 614.38));

  const auto& last = s.samples.back();  // KUKA,3,10,467.7814,1625.95,461.11,530.22
  CHECK(last.robot == "KUKA");
  CHECK(last.point == 3);
  CHECK(last.sample == 10);
  CHECK(last.wire_length_mm == 467.7814);
  CHECK(last.tcp_mm == Vec3(1625.95, 461.11, 530.22));

  const auto abb =
      std::count_if(s.samples.begin(), s.samples.end(), [](const auto& x) { return x.robot == "ABB"; });
  CHECK(abb == 30);
  for (const auto& x : s.samples) {
    CHECK(x.enabled);
    CHECK(x.reason.empty());
    CHECK_FALSE(x.validation);
    CHECK(x.timestamp.empty());
    CHECK(x.raw.empty());
    CHECK(x.notes.empty());
  }
}

TEST_CASE("the paper's single-robot file imports", "[csv][data]") {
  const Session s = expectSession(importMeasurementCsvFile(paperData("single_robot.csv")));
  CHECK(s.name == "single_robot");
  REQUIRE(s.robots.size() == 1);
  CHECK(s.robots[0].name == "ABB");
  REQUIRE(s.points.size() == 3);
  REQUIRE(s.samples.size() == 42);
  CHECK(s.samples.back().sample == 14);
  CHECK(s.samples.back().wire_length_mm == 1066.6714);
  CHECK(s.samples.back().tcp_mm == Vec3(917.88, -641.63, 892.68));
}

TEST_CASE("the RobotCali file imports with its joint angles as notes", "[csv][data]") {
  const Session s = expectSession(importMeasurementCsvFile(robotCaliData("irb120_single_point.csv")));
  CHECK(s.name == "irb120_single_point");
  REQUIRE(s.robots.size() == 1);
  CHECK(s.robots[0].name == "IRB120");
  REQUIRE(s.points.size() == 1);
  CHECK(s.points[0].number == 1);
  REQUIRE(s.samples.size() == 1042);

  const auto& first =
      s.samples.front();  // IRB120,1,1,509.19,106.2,-451.9,498.9,-74.5,33.9,-30.8,-15.1,80.5,-59.7
  CHECK(first.wire_length_mm == 509.19);
  CHECK(first.tcp_mm == Vec3(106.2, -451.9, 498.9));
  const std::vector<std::pair<std::string, std::string>> notes = {{"q1_deg", "-74.5"}, {"q2_deg", "33.9"},
                                                                  {"q3_deg", "-30.8"}, {"q4_deg", "-15.1"},
                                                                  {"q5_deg", "80.5"},  {"q6_deg", "-59.7"}};
  CHECK(first.notes == notes);

  const auto& last = s.samples.back();  // IRB120,1,1042,383.23,190.2,-418.5,383.9,...
  CHECK(last.sample == 1042);
  CHECK(last.wire_length_mm == 383.23);
  CHECK(last.tcp_mm == Vec3(190.2, -418.5, 383.9));
  for (const auto& x : s.samples) {
    REQUIRE(x.notes.size() == 6);
    CHECK(x.notes[0].first == "q1_deg");
  }
}

// ---- format tolerance ---------------------------------------------------------------------------------

TEST_CASE("column order does not matter", "[csv]") {
  const std::string text = readFile(paperData("dual_robot.csv"));
  const Session original = expectSession(text);
  const std::vector<std::vector<std::size_t>> perms = {
      {6, 5, 4, 3, 2, 1, 0}, {3, 0, 4, 1, 5, 2, 6}, {4, 5, 6, 0, 1, 2, 3}, {2, 1, 0, 3, 6, 5, 4}};
  for (const auto& perm : perms) {
    const std::string permuted = permuteColumns(text, perm);
    INFO("permuted header: " << permuted.substr(permuted.find("\n", permuted.rfind("#")) + 1, 60));
    checkSameSession(original, expectSession(permuted));
  }

  SECTION("with optional and unknown columns too") {
    const std::string a =
        "robot,point,sample,wire_length_mm,x_mm,y_mm,z_mm,enabled,timestamp,raw,validation,note\n"
        "A,1,1,500.5,1,2,3,0,2024-05-01T10:00:00Z,0A1B,1,hello\n"
        "B,2,1,600.5,4,5,6,1,2024-05-01T10:01:00Z,0C1D,0,world\n";
    const std::string b =
        "note,validation,raw,timestamp,enabled,z_mm,y_mm,x_mm,wire_length_mm,sample,point,robot\n"
        "hello,1,0A1B,2024-05-01T10:00:00Z,0,3,2,1,500.5,1,1,A\n"
        "world,0,0C1D,2024-05-01T10:01:00Z,1,6,5,4,600.5,1,2,B\n";
    checkSameSession(expectSession(a), expectSession(b));
  }
}

TEST_CASE("robots keep their first appearance, points are sorted, samples keep the input order", "[csv]") {
  const Session s = expectSession(kHeader +
                                  "Zeta,3,2,500,1,2,3\n"
                                  "Alpha,1,1,500,1,2,3\n"
                                  "Zeta,1,1,500,1,2,3\n"
                                  "Mid,7,1,500,1,2,3\n"
                                  "Alpha,2,5,500,1,2,3\n");
  REQUIRE(s.robots.size() == 3);
  CHECK(s.robots[0].name == "Zeta");
  CHECK(s.robots[1].name == "Alpha");
  CHECK(s.robots[2].name == "Mid");
  REQUIRE(s.points.size() == 4);
  CHECK(s.points[0].number == 1);
  CHECK(s.points[1].number == 2);
  CHECK(s.points[2].number == 3);
  CHECK(s.points[3].number == 7);
  REQUIRE(s.samples.size() == 5);
  CHECK(s.samples[0].robot == "Zeta");
  CHECK(s.samples[0].point == 3);
  CHECK(s.samples[0].sample == 2);
  CHECK(s.samples[4].robot == "Alpha");
  CHECK(s.samples[4].sample == 5);
  CHECK(s.name.empty());  // the stream import does not invent a name
}

TEST_CASE("a control character in a robot name, and CR-only line endings, get their own message", "[csv]") {
  const ImportError nul =
      expectError(kHeader + "A,1,1,500,1,2,3\n" + std::string("AB\0B", 4) + ",1,2,500,1,2,3\n");
  CHECK(nul.line == 3);
  CHECK(nul.column == "robot");
  CHECK_THAT(nul.message, Catch::Contains("control character"));
  const ImportError cr = expectError("robot,point,sample,wire_length_mm,x_mm,y_mm,z_mm\rA,1,1,500,1,2,3\r");
  CHECK(cr.line == 1);
  CHECK_THAT(cr.message, Catch::Contains("CR alone") && Catch::Contains("LF or CRLF"));
  // CRLF and a lone CR at the very end are fine.
  CHECK(expectSession("robot,point,sample,wire_length_mm,x_mm,y_mm,z_mm\r\nA,1,1,500,1,2,3\r\n")
            .samples.size() == 1);
  CHECK(expectSession(kHeader + "A,1,1,500,1,2,3\r").samples.size() == 1);
}

TEST_CASE("timestamp and raw must be what the contract says: ISO 8601 and hex register words", "[csv]") {
  const std::string head = "robot,point,sample,wire_length_mm,x_mm,y_mm,z_mm,timestamp,raw\n";
  for (const char* ok : {"2024-05-01", "2024-05-01T10:00", "2024-05-01 10:00:05", "2024-05-01T10:00:05-0500",
                         "2024-05-01T10:00:05+01"}) {
    INFO(ok);
    CHECK(expectSession(head + "A,1,1,500,1,2,3," + ok + ",0x4416 0X1234\n").samples.at(0).timestamp == ok);
  }
  CHECK(expectSession(head + "A,1,1,500,1,2,3,,4416\t1234 \n").samples.at(0).raw == "4416\t1234");
  for (const char* bad : {"not-a-date", "2024-5-1", "2024-05-01T10", "2024-05-01T10:00:05Q", "12/05/2024"}) {
    INFO(bad);
    const ImportError e = expectError(head + "A,1,1,500,1,2,3,,1\nA,1,2,500,1,2,3," + bad + ",1\n");
    CHECK(e.line == 3);
    CHECK(e.column == "timestamp");
    CHECK_THAT(e.message, Catch::Contains("ISO 8601"));
  }
  for (const char* bad : {"zzzz", "0x", "44160 0x1234x", "123456789"}) {
    INFO(bad);
    const ImportError e = expectError(head + "A,1,1,500,1,2,3,," + bad + "\n");
    CHECK(e.line == 2);
    CHECK(e.column == "raw");
    CHECK_THAT(e.message, Catch::Contains("in hex"));
  }
}

TEST_CASE("optional columns are read", "[csv]") {
  const Session s = expectSession(
      "robot,point,sample,wire_length_mm,x_mm,y_mm,z_mm,enabled,timestamp,raw,validation\n"
      "A,1,1,500,1,2,3,1,2024-05-01T10:00:00.123+02:00,0001 4A3F,0\n"
      "A,1,2,501,1,2,3,0,2024-05-01T10:00:05Z,0001 4A40,0\n"
      "A,1,3,502,1,2,3,1,,,1\n"
      "A,1,4,503,1,2,3,,,,\n");
  REQUIRE(s.samples.size() == 4);
  const auto& a = s.samples[0];
  CHECK(a.enabled);
  CHECK(a.reason.empty());
  CHECK(a.timestamp == "2024-05-01T10:00:00.123+02:00");
  CHECK(a.raw == "0001 4A3F");
  CHECK_FALSE(a.validation);
  CHECK(a.notes.empty());

  const auto& b = s.samples[1];
  CHECK_FALSE(b.enabled);
  CHECK(b.reason == "disabled in the input file");
  CHECK(b.timestamp == "2024-05-01T10:00:05Z");

  const auto& c = s.samples[2];
  CHECK(c.enabled);
  CHECK(c.validation);
  CHECK(c.timestamp.empty());
  CHECK(c.raw.empty());

  // Empty optional cells take the defaults: enabled, not held out.
  const auto& d = s.samples[3];
  CHECK(d.enabled);
  CHECK_FALSE(d.validation);
}

TEST_CASE("unknown columns are kept as notes in column order", "[csv]") {
  const Session s = expectSession(
      "operator,robot,point,sample,wire_length_mm,x_mm,y_mm,z_mm,Comment,temperature_C\n"
      "Anna,A,1,1,500,1,2,3,\"first, careful\",21.5\n"
      "Ben,A,1,2,500,1,2,3,,\n");
  REQUIRE(s.samples.size() == 2);
  const std::vector<std::pair<std::string, std::string>> first = {
      {"operator", "Anna"}, {"Comment", "first, careful"}, {"temperature_C", "21.5"}};
  CHECK(s.samples[0].notes == first);
  const std::vector<std::pair<std::string, std::string>> second = {
      {"operator", "Ben"}, {"Comment", ""}, {"temperature_C", ""}};
  CHECK(s.samples[1].notes == second);
}

TEST_CASE("comments, blank lines, CRLF line endings and a BOM are tolerated", "[csv]") {
  const std::string plain = kHeader + "A,1,1,500,1,2,3\nA,1,2,501,4,5,6\n";
  const Session reference = expectSession(plain);

  SECTION("comments before the header and between rows, blank and whitespace-only lines") {
    checkSameSession(reference,
                     expectSession("# exported by WireCal\n\n   \n#robot,point\n" + kHeader +
                                   "# first sample\nA,1,1,500,1,2,3\n\n \t \n  # indented comment\n"
                                   "A,1,2,501,4,5,6\n# the end\n\n"));
  }
  SECTION("CRLF line endings") {
    checkSameSession(reference,
                     expectSession("# c\r\n\r\nrobot,point,sample,wire_length_mm,x_mm,y_mm,z_mm\r\n"
                                   "A,1,1,500,1,2,3\r\nA,1,2,501,4,5,6\r\n"));
  }
  SECTION("a UTF-8 byte order mark, before the header or before a comment") {
    checkSameSession(reference, expectSession("\xEF\xBB\xBF" + plain));
    checkSameSession(reference, expectSession("\xEF\xBB\xBF# comment\r\n" + plain));
  }
  SECTION("no newline after the last line") {
    checkSameSession(reference, expectSession(kHeader + "A,1,1,500,1,2,3\nA,1,2,501,4,5,6"));
  }
  SECTION("error lines count physical lines, comments and blank lines included") {
    const ImportError e = expectError(
        "\xEF\xBB\xBF# comment\r\n\r\nrobot,point,sample,wire_length_mm,x_mm,y_mm,z_mm\r\n"
        "A,1,1,500,1,2,3\r\n# comment\r\n   \r\nA,1,2,501,4,5,oops\r\n");
    checkError(e, 7, "z_mm", "\"oops\" is not a number");
  }
}

TEST_CASE("spaces around fields are trimmed and quoted text is accepted", "[csv]") {
  const Session s = expectSession(
      "  robot , point,sample ,wire_length_mm,x_mm ,y_mm, z_mm , raw\n"
      "  Robot One  ,  1 , 2 ,  500.25 , -1.5 ,2,  3  , 0A0B \n"
      "\"Robot, \"\"the second\"\"\",1,1,500,1,2,3,\"\"\n"
      "  \"Robot One\"  ,\"2\",1,\"600.5\",1,2,3,\" 0C \"\n");
  REQUIRE(s.samples.size() == 3);
  REQUIRE(s.robots.size() == 2);
  CHECK(s.robots[0].name == "Robot One");
  CHECK(s.robots[1].name == "Robot, \"the second\"");
  CHECK(s.samples[0].point == 1);
  CHECK(s.samples[0].sample == 2);
  CHECK(s.samples[0].wire_length_mm == 500.25);
  CHECK(s.samples[0].tcp_mm == Vec3(-1.5, 2, 3));
  CHECK(s.samples[0].raw == "0A0B");
  CHECK(s.samples[1].raw.empty());
  CHECK(s.samples[2].robot == "Robot One");
  CHECK(s.samples[2].point == 2);
  CHECK(s.samples[2].wire_length_mm == 600.5);
  CHECK(s.samples[2].raw == " 0C ");  // inside quotes, spaces are part of the text
}

TEST_CASE("number syntax", "[csv]") {
  SECTION("accepted forms") {
    const Session s = expectSession(kHeader +
                                    "A,1,1,+1.5,-2,1e3,.5\n"
                                    "A,01,+2,5.,1E-2,-0.0,123456.125\n");
    REQUIRE(s.samples.size() == 2);
    CHECK(s.samples[0].wire_length_mm == 1.5);
    CHECK(s.samples[0].tcp_mm == Vec3(-2, 1000, 0.5));
    CHECK(s.samples[1].point == 1);
    CHECK(s.samples[1].sample == 2);
    CHECK(s.samples[1].wire_length_mm == 5.0);
    CHECK(s.samples[1].tcp_mm == Vec3(0.01, 0, 123456.125));
  }
  SECTION("the whole field must be a finite number") {
    for (const std::string bad : {"12abc", "1.2.3", "0x10", "1 000", "12mm", "--1", "+-1", "+", "-", ".",
                                  "e5", "1,5", "nan", "NaN", "-nan", "inf", "-inf", "Infinity", "1e999"}) {
      const std::string field = bad.find(',') == std::string::npos ? bad : "\"" + bad + "\"";
      INFO("x_mm = " << field);
      const ImportError e = expectError("# c\n" + kHeader + "A,1,1,500,1,2,3\nA,1,2,500," + field + ",2,3\n");
      checkError(e, 4, "x_mm", "\"" + bad + "\"");
    }
  }
  SECTION("numbers beyond any robot cell: a kilometre and more") {
    checkError(expectError(kHeader + "A,1,1,500,1e308,2,3\n"), 2, "x_mm", "more than a kilometre");
    checkError(expectError(kHeader + "A,1,1,500,1,-1000001,3\n"), 2, "y_mm", "check the unit");
    checkError(expectError(kHeader + "A,1,1,2e6,1,2,3\n"), 2, "wire_length_mm", "more than a kilometre");
    CHECK(expectSession(kHeader + "A,1,1,999999,1,-1000000,3\n").samples.size() == 1);
  }
  SECTION("empty numeric fields") {
    checkError(expectError(kHeader + "A,1,1,500,,2,3\n"), 2, "x_mm", "empty");
    checkError(expectError(kHeader + "A,1,1,500,1,2,  \n"), 2, "z_mm", "empty");
    checkError(expectError(kHeader + "A,1,1,\"\",1,2,3\n"), 2, "wire_length_mm", "empty");
    checkError(expectError(kHeader + "A,,1,500,1,2,3\n"), 2, "point", "empty");
    checkError(expectError(kHeader + "A,1,,500,1,2,3\n"), 2, "sample", "empty");
  }
}

namespace {

// Restores the C++ global locale and the C library's LC_NUMERIC at the end of a scope.
class LocaleGuard {
 public:
  LocaleGuard() : cpp_(std::locale()) {
    const char* c = std::setlocale(LC_NUMERIC, nullptr);
    c_ = c ? c : "C";
  }
  ~LocaleGuard() {
    std::locale::global(cpp_);
    std::setlocale(LC_NUMERIC, c_.c_str());
  }
  LocaleGuard(const LocaleGuard&) = delete;
  LocaleGuard& operator=(const LocaleGuard&) = delete;

 private:
  std::locale cpp_;
  std::string c_;
};

struct CommaDecimal : std::numpunct<char> {
  char do_decimal_point() const override { return ','; }
  char do_thousands_sep() const override { return '.'; }
  std::string do_grouping() const override { return "\3"; }
};

void checkParsesInCLocale() {
  const Session s = expectSession(kHeader + "A,1,1,1.5,1234.25,-0.5,2e1\n");
  REQUIRE(s.samples.size() == 1);
  CHECK(s.samples[0].wire_length_mm == 1.5);
  CHECK(s.samples[0].tcp_mm == Vec3(1234.25, -0.5, 20));
  // A decimal comma is not a number even where the locale uses one.
  checkError(expectError(kHeader + "A,1,1,\"1,5\",1,2,3\n"), 2, "wire_length_mm", "\"1,5\" is not a number");
}

}  // namespace

TEST_CASE("numbers are parsed in the C locale whatever the process locale", "[csv][locale]") {
  const LocaleGuard guard;
  SECTION("a C++ global locale with a decimal comma") {
    std::locale::global(std::locale(std::locale::classic(), new CommaDecimal));
    checkParsesInCLocale();
  }
  SECTION("a German C library locale (LC_NUMERIC), when installed") {
    bool german = false;
    for (const char* name : {"de_DE.UTF-8", "de_DE.utf8", "de_DE", "German_Germany.1252"}) {
      if (std::setlocale(LC_NUMERIC, name) != nullptr) {
        german = true;
        break;
      }
    }
    if (!german) {
      WARN("no German locale installed: the LC_NUMERIC part of this test is skipped");
      return;
    }
    REQUIRE(std::localeconv()->decimal_point[0] == ',');
    checkParsesInCLocale();
    // Not also std::locale::global(std::locale("de_DE.UTF-8")): glibc's setlocale(LC_ALL) with mixed
    // categories leaks a few bytes, which fails the ASan preset; the facet section covers C++ streams.
  }
}

// ---- errors -------------------------------------------------------------------------------------------

TEST_CASE("error: a required column is missing", "[csv][error]") {
  SECTION("one column") {
    const ImportError e = expectError(
        "# comment\n\nrobot,point,sample,wire_length_mm,x_mm,z_mm\n"
        "A,1,1,500,1,3\n");
    checkError(e, 3, "y_mm", "'y_mm'");
  }
  SECTION("several columns: all are named, the first is the column") {
    const ImportError e = expectError("robot,sample,x_mm,z_mm,extra\nA,1,1,3,4\n");
    checkError(e, 1, "point", "'point', 'wire_length_mm', 'y_mm'");
  }
  SECTION("a file without a header line") {
    const ImportError e = expectError("# data only\nA,1,1,500,1,2,3\nA,1,2,500,1,2,3\n");
    checkError(e, 2, "robot", "header");
  }
  SECTION("names are case-sensitive, with a hint") {
    const ImportError e = expectError("Robot,point,sample,wire_length_mm,x_mm,y_mm,z_mm\nA,1,1,500,1,2,3\n");
    checkError(e, 1, "robot", "'Robot'");
  }
}

TEST_CASE("error: a column name appears twice", "[csv][error]") {
  checkError(expectError("robot,point,sample,wire_length_mm,x_mm,y_mm,z_mm,x_mm\nA,1,1,500,1,2,3,4\n"), 1,
             "x_mm", "columns 5 and 8");
  checkError(expectError("#\nrobot,point,sample,wire_length_mm,x_mm,y_mm,z_mm,q1,q1\nA,1,1,500,1,2,3,4,5\n"),
             2, "q1", "twice");
  checkError(expectError("robot,point,sample,wire_length_mm,x_mm,y_mm,z_mm, z_mm \nA,1,1,500,1,2,3,4\n"), 1,
             "z_mm", "twice");
}

TEST_CASE("error: a header column without a name", "[csv][error]") {
  checkError(expectError("robot,point,sample,wire_length_mm,x_mm,y_mm,z_mm,\nA,1,1,500,1,2,3,\n"), 1, "",
             "column 8");
  checkError(expectError("robot,,point,sample,wire_length_mm,x_mm,y_mm,z_mm\nA,,1,1,500,1,2,3\n"), 1, "",
             "column 2");
}

TEST_CASE("error: the wrong number of fields", "[csv][error]") {
  SECTION("too few: the first column without a value is named") {
    const ImportError e = expectError("# c\n" + kHeader + "A,1,1,500,1,2,3\nA,1,2,500,1,2\n");
    checkError(e, 4, "z_mm", "6 fields");
  }
  SECTION("a decimal comma shifts the fields: too many") {
    const ImportError e = expectError(kHeader + "A,1,1,500,1,2,3\n\nA,1,2,500,1,5,2,3\n");
    checkError(e, 4, "", "8 fields");
    CHECK_THAT(e.message, Catch::Contains("header on line 1 has 7 columns"));
  }
  SECTION("a single field") {
    checkError(expectError(kHeader + "A\n"), 2, "point", "has 1 field but");
  }
}

TEST_CASE("error: an empty robot name", "[csv][error]") {
  checkError(expectError(kHeader + "A,1,1,500,1,2,3\n,1,2,500,1,2,3\n"), 3, "robot", "robot name is empty");
  checkError(expectError(kHeader + "   ,1,2,500,1,2,3\n"), 2, "robot", "empty");
  checkError(expectError(kHeader + "\"\",1,2,500,1,2,3\n"), 2, "robot", "empty");
  checkError(expectError(kHeader + "\"  \",1,2,500,1,2,3\n"), 2, "robot", "empty");
  checkError(expectError("x_mm,y_mm,z_mm,wire_length_mm,sample,point,robot\n1,2,3,500,1,1,\n"), 2, "robot",
             "empty");
}

TEST_CASE("error: every numeric column names itself", "[csv][error]") {
  const std::array<const char*, 7> names = {"robot", "point", "sample", "wire_length_mm",
                                            "x_mm",  "y_mm",  "z_mm"};
  for (std::size_t c = 1; c < names.size(); ++c) {
    std::array<std::string, 7> row = {"A", "1", "1", "500", "1", "2", "3"};
    row[c] = "12abc";
    std::string line;
    for (std::size_t i = 0; i < row.size(); ++i)
      line += (i ? "," : "") + row[i];
    INFO("line: " << line);
    checkError(expectError("#\n#\n" + kHeader + "A,1,1,500,1,2,3\n" + line + "\n"), 5, names[c], "\"12abc\"");
  }
}

TEST_CASE("error: point and sample must be positive whole numbers", "[csv][error]") {
  for (const char* column : {"point", "sample"}) {
    const bool is_point = std::string(column) == "point";
    const auto row = [&](const std::string& v) {
      return kHeader + "A,1,1,500,1,2,3\n" + (is_point ? "A," + v + ",2" : "A,2," + v) + ",500,1,2,3\n";
    };
    INFO("column " << column);
    checkError(expectError(row("0")), 3, column, "not positive");
    checkError(expectError(row("-1")), 3, column, "not positive");
    checkError(expectError(row("1.5")), 3, column, "not a whole number");
    checkError(expectError(row("1.0")), 3, column, "not a whole number");
    checkError(expectError(row("1e1")), 3, column, "not a whole number");
    checkError(expectError(row("abc")), 3, column, "\"abc\" is not a number");
    checkError(expectError(row("nan")), 3, column, "\"nan\"");
    checkError(expectError(row("99999999999")), 3, column, "too large");
  }
}

TEST_CASE("error: the wire length must be positive", "[csv][error]") {
  checkError(expectError(kHeader + "A,1,1,0,1,2,3\n"), 2, "wire_length_mm", "\"0\" is not positive");
  checkError(expectError(kHeader + "A,1,1,500,1,2,3\nA,1,2,-12.5,1,2,3\n"), 3, "wire_length_mm",
             "not positive");
  checkError(expectError(kHeader + "A,1,1,-0,1,2,3\n"), 2, "wire_length_mm", "not positive");
  // Coordinates may be zero or negative.
  CHECK(expectSession(kHeader + "A,1,1,0.001,0,-1,-0\n").samples.size() == 1);
}

TEST_CASE("error: enabled and validation must be 0 or 1", "[csv][error]") {
  const std::string header = "robot,point,sample,wire_length_mm,x_mm,y_mm,z_mm,enabled,validation\n";
  for (const char* bad : {"2", "yes", "true", "-1", "01", "1.0", "x"}) {
    INFO("value " << bad);
    checkError(expectError(header + "A,1,1,500,1,2,3,1,0\nA,1,2,500,1,2,3," + bad + ",0\n"), 3, "enabled",
               "not 0 or 1");
    checkError(expectError(header + "A,1,1,500,1,2,3,1,0\nA,1,2,500,1,2,3,1," + bad + "\n"), 3, "validation",
               "not 0 or 1");
  }
}

TEST_CASE("error: a duplicate (robot, point, sample) names both lines", "[csv][error]") {
  const ImportError e = expectError("# c\n" + kHeader +
                                    "A,1,1,500,1,2,3\n"
                                    "A,1,2,500,1,2,3\n"
                                    "B,1,1,500,1,2,3\n"
                                    "A,2,1,500,1,2,3\n"
                                    "\n"
                                    "A,1,2,510,1,2,3\n");
  checkError(e, 8, "sample", "line 4");
  CHECK_THAT(e.message, Catch::Contains("line 8"));
  CHECK_THAT(e.message, Catch::Contains("'A'"));

  SECTION("robot names differ by case: not a duplicate") {
    CHECK(expectSession(kHeader + "A,1,1,500,1,2,3\na,1,1,500,1,2,3\n").robots.size() == 2);
  }
  SECTION("01 and 1 are the same number") {
    checkError(expectError(kHeader + "A,1,1,500,1,2,3\nA,01,1,500,1,2,3\n"), 3, "sample", "line 2");
  }
}

TEST_CASE("error: no header or no data rows", "[csv][error]") {
  SECTION("empty input") {
    for (const std::string text : {"", "\n", "  \r\n\r\n", "\xEF\xBB\xBF"}) {
      const ImportError e = expectError(text);
      checkError(e, 0, "", "empty");
    }
  }
  SECTION("only comments") {
    checkError(expectError("# one\n\n# two\n"), 0, "", "no header line");
  }
  SECTION("a header and no rows") {
    const ImportError e = expectError("# c\n" + kHeader + "# no data yet\n\n");
    checkError(e, 0, "", "no data rows after the header on line 2");
  }
  SECTION("header errors come before the missing rows") {
    checkError(expectError("robot,point\n"), 1, "sample");
  }
}

TEST_CASE("error: broken quoting", "[csv][error]") {
  checkError(expectError(kHeader + "A,1,1,500,1,2,3\n\"Robot One,1,2,500,1,2,3\n"), 3, "robot",
             "closing quote");
  checkError(expectError(kHeader + "\"Robot\" One,1,2,500,1,2,3\n"), 2, "robot", "after the closing quote");
  checkError(expectError(kHeader + "A,1,2,500,1,2,\"3\n"), 2, "z_mm", "closing quote");
  checkError(expectError("robot,point,sample,wire_length_mm,x_mm,y_mm,\"z_mm\n"), 1, "", "closing quote");
}

TEST_CASE("error: text that is not UTF-8", "[csv][error]") {
  // "Süd" in Latin-1, as an old spreadsheet might save it.
  checkError(expectError(kHeader + "S\xFC"
                                   "d,1,1,500,1,2,3\n"),
             2, "robot", "UTF-8");
  const Session s = expectSession(kHeader +
                                  "S\xC3\xBC"
                                  "d,1,1,500,1,2,3\n");
  CHECK(s.robots.at(0).name ==
        "S\xC3\xBC"
        "d");
}

TEST_CASE("an error anywhere means no session", "[csv][error]") {
  std::string text = readFile(paperData("dual_robot.csv"));
  text += "KUKA,3,11,467.7814,1625.95,461.11,abc\n";
  const ImportResult r = parse(text);
  REQUIRE(std::holds_alternative<ImportError>(r));
  checkError(std::get<ImportError>(r), 64, "z_mm", "\"abc\"");
}

TEST_CASE("file import: file name, source of errors, unreadable paths", "[csv][file]") {
  SECTION("the session is named after the file, CRLF and BOM are fine") {
    const TempFile f(
        "Cell 7 base check.v2.csv",
        "\xEF\xBB\xBF# c\r\nrobot,point,sample,wire_length_mm,x_mm,y_mm,z_mm\r\nA,1,1,500,1,2,3\r\n");
    const Session s = expectSession(importMeasurementCsvFile(f.path()));
    CHECK(s.name == "Cell 7 base check.v2");
    CHECK(s.samples.size() == 1);
  }
  SECTION("errors name the file") {
    const TempFile f("bad_sample.csv", kHeader + "A,1,1,500,1,2,3\nA,1,1,500,1,2,3\n");
    const ImportResult r = importMeasurementCsvFile(f.path());
    REQUIRE(std::holds_alternative<ImportError>(r));
    const ImportError& e = std::get<ImportError>(r);
    CHECK(e.source == f.fileName());
    CHECK(e.line == 3);
    CHECK(e.column == "sample");
    CHECK_THAT(e.toString(), Catch::StartsWith(f.fileName() + ":3: column 'sample': "));
  }
  SECTION("a file that does not exist") {
    const std::string path = (std::filesystem::temp_directory_path() / "wirecal_no_such_file.csv").string();
    const ImportResult r = importMeasurementCsvFile(path);
    REQUIRE(std::holds_alternative<ImportError>(r));
    const ImportError& e = std::get<ImportError>(r);
    CHECK(e.source == "wirecal_no_such_file.csv");
    CHECK(e.line == 0);
    CHECK(e.column.empty());
    CHECK_THAT(e.message, Catch::Contains("does not exist") && Catch::Contains(path));
  }
  SECTION("a folder") {
    const ImportResult r = importMeasurementCsvFile(std::filesystem::temp_directory_path().string());
    REQUIRE(std::holds_alternative<ImportError>(r));
    CHECK_THAT(std::get<ImportError>(r).message, Catch::Contains("folder"));
  }
  SECTION("an empty file") {
    const TempFile f("empty.csv", "");
    const ImportResult r = importMeasurementCsvFile(f.path());
    REQUIRE(std::holds_alternative<ImportError>(r));
    CHECK_THAT(std::get<ImportError>(r).message, Catch::Contains("empty"));
  }
}

TEST_CASE("ImportError text", "[csv][error]") {
  CHECK(ImportError{"dual_robot.csv", 17, "x_mm", "\"12,3a\" is not a number"}.toString() ==
        "dual_robot.csv:17: column 'x_mm': \"12,3a\" is not a number");
  CHECK(ImportError{"a.csv", 0, "", "the input is empty"}.toString() == "a.csv: the input is empty");
  CHECK(ImportError{"a.csv", 3, "", "bad"}.toString() == "a.csv:3: bad");
  CHECK(ImportError{"", 0, "", "bad"}.toString() == "bad");

  SECTION("the example of the contract") {
    const ImportError e = expectError(kHeader + "A,1,1,500,\"12,3a\",2,3\n");
    CHECK_THAT(e.toString(), Catch::StartsWith("test.csv:2: column 'x_mm': \"12,3a\" is not a number"));
  }
  SECTION("an unnamed stream") {
    std::istringstream in("");
    const ImportResult r = importMeasurementCsv(in, "");
    REQUIRE(std::holds_alternative<ImportError>(r));
    CHECK(std::get<ImportError>(r).source == "<input>");
  }
}

TEST_CASE("export: quoted blanks at the ends of values and column names survive", "[csv][export]") {
  // fuzz_measurement_csv: the import keeps the blanks of a quoted value, the export wrote it unquoted
  // and the next import trimmed them, so robot " A" came back as "A" and note column "said " as "said".
  const Session s = expectSession(
      "robot,point,sample,wire_length_mm,x_mm,y_mm,z_mm,\"said \",raw\n"
      "\" A\",1,1,500,1,2,3,\"\tok \",\" 4499 \"\n"
      "\"  #B\",1,1,500,1,2,3,x,\n");
  REQUIRE(s.samples.size() == 2);
  REQUIRE(s.samples[0].robot == " A");
  REQUIRE(s.samples[1].robot == "  #B");  // not a comment line once written
  const Session back = expectSession(sessionToCsv(s));
  REQUIRE(back.samples.size() == 2);
  for (std::size_t i = 0; i < 2; ++i) {
    CHECK(back.samples[i].robot == s.samples[i].robot);
    CHECK(back.samples[i].raw == s.samples[i].raw);
    CHECK(back.samples[i].notes == s.samples[i].notes);
  }
  CHECK(back.samples[0].notes.front() == std::make_pair(std::string("said "), std::string("\tok ")));
  CHECK(back.samples[0].raw == " 4499 ");
}

TEST_CASE("export: a line break in the session's name or id stays inside the comment line", "[csv][export]") {
  // fuzz_session_file: a session file may name a session "Cell 4\nrobot,..."; the comment line ended at
  // the line break and the rest of the name became the header of the export.
  Session s = expectSession(kHeader + "ABB,1,1,500,1,2,3\n");
  s.id = "id\r\n2";
  s.name = "Cell 4\nrobot,point,sample,wire_length_mm,x_mm,y_mm,z_mm,comment";
  const std::string csv = sessionToCsv(s);
  CHECK(csv.rfind("# WireCal session id  2: Cell 4 robot,point,", 0) == 0);
  const Session back = expectSession(csv);
  REQUIRE(back.samples.size() == 1);
  CHECK(back.samples[0].notes.empty());
  CHECK(back.samples[0].robot == "ABB");
}
