// The measurement CSV import (interchange contract) on arbitrary bytes. Besides crashes, leaks and
// undefined behaviour it checks what the import promises: every accepted session is valid, the
// generic table reader agrees with it, and the session survives its own CSV export and its session
// file without loss.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <variant>

#include "FuzzCheck.h"
#include "session/CsvExport.h"
#include "session/CsvImport.h"
#include "session/CsvTable.h"
#include "session/SessionFile.h"

using namespace wirecal;
using namespace wirecal::session;

namespace {

ImportResult import(const std::string& text) {
  std::istringstream in(text);
  return importMeasurementCsv(in, "fuzz.csv");
}

void checkTable(const std::variant<CsvTable, CsvError>& table) {
  if (const auto* e = std::get_if<CsvError>(&table)) {
    WIRECAL_FUZZ_CHECK(e->line >= 0 && !e->message.empty(), "an error names its line and says what is wrong");
    return;
  }
  const auto& t = std::get<CsvTable>(table);
  WIRECAL_FUZZ_CHECK(t.header.line >= 1 && !t.header.names.empty() && !t.rows.empty(), "a complete table");
  int previous = t.header.line;
  for (const auto& row : t.rows) {
    WIRECAL_FUZZ_CHECK(row.fields.size() == t.header.names.size(), "one field per column");
    WIRECAL_FUZZ_CHECK(row.line > previous, "rows in file order, after the header");
    previous = row.line;
  }
}

void checkSession(const Session& s) {
  WIRECAL_FUZZ_CHECK(!s.samples.empty() && !s.robots.empty(), "at least one sample");
  std::set<std::tuple<std::string, int, int>> seen;
  std::set<int> points;
  for (const auto& x : s.samples) {
    WIRECAL_FUZZ_CHECK(x.point >= 1 && x.sample >= 1, "point and sample numbers are positive");
    WIRECAL_FUZZ_CHECK(std::isfinite(x.wire_length_mm) && x.wire_length_mm > 0, "a positive length");
    WIRECAL_FUZZ_CHECK(x.tcp_mm.allFinite(), "a finite TCP");
    WIRECAL_FUZZ_CHECK(isValidUtf8(x.robot) && !trimCsvBlanks(x.robot).empty(), "a robot name");
    WIRECAL_FUZZ_CHECK(s.findRobot(x.robot) != nullptr, "the sample's robot is in the session");
    WIRECAL_FUZZ_CHECK(seen.emplace(x.robot, x.point, x.sample).second, "(robot, point, sample) is unique");
    points.insert(x.point);
  }
  WIRECAL_FUZZ_CHECK(s.points.size() == points.size(), "one calibration point per point number");
  for (std::size_t i = 0; i < s.points.size(); ++i)
    WIRECAL_FUZZ_CHECK(
        points.count(s.points[i].number) && (i == 0 || s.points[i - 1].number < s.points[i].number),
        "points sorted by number");
  for (std::size_t i = 0; i < s.robots.size(); ++i)
    WIRECAL_FUZZ_CHECK(s.robotIndex(s.robots[i].name) == static_cast<int>(i), "robot names are unique");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const CsvFormat format{"CSV", "a,b", "add rows"};
  const auto table = readCsvTable(text, format);
  checkTable(table);

  const ImportResult result = import(text);
  if (const auto* e = std::get_if<ImportError>(&result)) {
    WIRECAL_FUZZ_CHECK(e->line >= 0 && !e->message.empty(), "an error names its line and says what is wrong");
    WIRECAL_FUZZ_CHECK(!e->toString().empty(), "an error has a text");
    return 0;
  }
  const Session& s = std::get<Session>(result);
  checkSession(s);
  // The import is readCsv plus checks: what it accepts is a table of the same rows.
  WIRECAL_FUZZ_CHECK(
      std::holds_alternative<CsvTable>(table) && std::get<CsvTable>(table).rows.size() == s.samples.size(),
      "one sample per row of the table");

  const auto problem = s.toProblem("");
  WIRECAL_FUZZ_CHECK(problem.has_value(), "the first robot is the default reference");
  (void)inputHash(*problem);

  // sessionToCsv promises a file importMeasurementCsv reads back: the same samples.
  const std::string csv = sessionToCsv(s);
  const ImportResult again = import(csv);
  WIRECAL_FUZZ_CHECK(std::holds_alternative<Session>(again), "the CSV export imports again");
  WIRECAL_FUZZ_CHECK(fuzz::sameSamples(s, std::get<Session>(again)), "the CSV export keeps every sample");

  // The session file is lossless (up to the order of the notes, see FuzzCheck.h).
  std::string error;
  const auto back = sessionFromJson(sessionToJson(s), &error);
  WIRECAL_FUZZ_CHECK(back.has_value(), "the session file reads back");
  WIRECAL_FUZZ_CHECK(fuzz::sameSamples(s, *back, false), "the session file keeps every sample");
  return 0;
}
