#include <catch2/catch.hpp>

#include <optional>
#include <sstream>
#include <string>
#include <variant>
#include <vector>

#include "session/CsvTable.h"

using wirecal::session::checkRequiredColumns;
using wirecal::session::CsvError;
using wirecal::session::CsvFormat;
using wirecal::session::CsvHeader;
using wirecal::session::CsvNumberHint;
using wirecal::session::CsvRow;
using wirecal::session::csvSourceName;
using wirecal::session::CsvTable;
using wirecal::session::csvUtf8Error;
using wirecal::session::isValidUtf8;
using wirecal::session::parseCsvDouble;
using wirecal::session::parseCsvFlag;
using wirecal::session::parseCsvPositiveInt;
using wirecal::session::quotedForMessage;
using wirecal::session::readCsv;
using wirecal::session::readCsvTable;
using wirecal::session::trimCsvBlanks;

namespace {

const CsvFormat kFormat{"test table", "id,value", "add a row"};

CsvTable expectTable(const std::variant<CsvTable, CsvError>& r) {
  if (const auto* e = std::get_if<CsvError>(&r))
    FAIL("unexpected error: line " << e->line << ", column '" << e->column << "': " << e->message);
  return std::get<CsvTable>(r);
}

CsvError expectError(const std::variant<CsvTable, CsvError>& r) {
  if (std::holds_alternative<CsvTable>(r)) FAIL("accepted, but should be rejected");
  return std::get<CsvError>(r);
}

}  // namespace

TEST_CASE("a CSV table reads into its header and rows with physical line numbers", "[csvtable]") {
  const CsvTable t =
      expectTable(readCsvTable("\xEF\xBB\xBF# comment\r\n"
                               "\r\n"
                               " id , value ,\"note, long\"\r\n"
                               "1, 2.5 ,\"a, \"\"b\"\"\"\r\n"
                               "  # another comment\n"
                               "\t\n"
                               "2,,\" spaced \"",
                               kFormat));
  CHECK(t.header.line == 3);
  CHECK(t.header.names == std::vector<std::string>{"id", "value", "note, long"});
  CHECK(t.header.find("value") == std::optional<std::size_t>(1));
  CHECK(t.header.find("note, long") == std::optional<std::size_t>(2));
  CHECK_FALSE(t.header.find("Value").has_value());
  REQUIRE(t.rows.size() == 2);
  CHECK(t.rows[0].line == 4);
  CHECK(t.rows[0].fields == std::vector<std::string>{"1", "2.5", "a, \"b\""});
  CHECK(t.rows[1].line == 7);
  CHECK(t.rows[1].fields == std::vector<std::string>{"2", "", " spaced "});

  SECTION("from a stream") {
    std::istringstream in("id,value\n1,2\n");
    const CsvTable s = expectTable(readCsvTable(in, kFormat));
    REQUIRE(s.rows.size() == 1);
    CHECK(s.rows[0].line == 2);
  }
}

TEST_CASE("CSV table errors use the format's words", "[csvtable]") {
  SECTION("empty input") {
    const CsvError e = expectError(readCsvTable(" \r\n", kFormat));
    CHECK(e.line == 0);
    CHECK(e.message == "the input is empty; a test table starts with the header line id,value");
  }
  SECTION("no header") {
    const CsvError e = expectError(readCsvTable("# c\n", kFormat));
    CHECK(e.message ==
          "no header line (the input holds only comments and blank lines); a test table starts with the "
          "header line id,value");
  }
  SECTION("no rows") {
    const CsvError e = expectError(readCsvTable("#\nid,value\n", kFormat));
    CHECK(e.line == 0);
    CHECK(e.message == "no data rows after the header on line 2; add a row");
  }
  SECTION("field count") {
    const CsvError e = expectError(readCsvTable("id,value\n1\n", kFormat));
    CHECK(e.line == 2);
    CHECK(e.column == "value");
    CHECK_THAT(e.message, Catch::StartsWith("the line has 1 field but the header on line 1 has 2 columns"));
  }
  SECTION("duplicate header names") {
    const CsvError e = expectError(readCsvTable("id,id\n1,2\n", kFormat));
    CHECK(e.line == 1);
    CHECK(e.column == "id");
    CHECK_THAT(e.message, Catch::Contains("columns 1 and 2"));
  }
}

TEST_CASE("the header check runs first, then rows stream in order until the first error", "[csvtable]") {
  SECTION("a required column is reported before a repeated name") {
    const auto check = [](const CsvHeader& h) {
      return checkRequiredColumns(h, {"id", "value"}, "id,value");
    };
    const CsvError e = expectError(readCsvTable("id,id\n1,2\n", kFormat, check));
    CHECK(e.line == 1);
    CHECK(e.column == "value");
    CHECK(e.message ==
          "the header has no required column 'value'; the first line that is not a comment must be the "
          "header, naming at least id,value (any order)");
  }
  SECTION("rows are handed over one by one; the handler's error stops the reading") {
    std::vector<int> lines;
    const auto on_row = [&](const CsvRow& row) -> std::optional<CsvError> {
      lines.push_back(row.line);
      if (row.fields[0] == "stop") return CsvError{row.line, "id", "stopped"};
      return std::nullopt;
    };
    const auto e = readCsv("id,value\n1,2\n\nstop,3\n4\n", kFormat, {}, on_row);
    REQUIRE(e.has_value());
    CHECK(e->line == 4);
    CHECK(e->message == "stopped");
    CHECK(lines == std::vector<int>{2, 4});  // line 5 (a field-count error) is never reached
  }
}

TEST_CASE("required columns: case hints and a note", "[csvtable]") {
  const CsvHeader h{3, {"Id", "other"}};
  const auto e = checkRequiredColumns(h, {"id", "value"}, "id,value", "; see the manual");
  REQUIRE(e.has_value());
  CHECK(e->line == 3);
  CHECK(e->column == "id");
  CHECK(e->message ==
        "the header has no required columns 'id', 'value' (found 'Id': column names are case-sensitive); see "
        "the manual; the first line that is not a comment must be the header, naming at least id,value (any "
        "order)");
  CHECK_FALSE(checkRequiredColumns(CsvHeader{1, {"value", "id"}}, {"id", "value"}, "id,value").has_value());
}

TEST_CASE("number and flag helpers", "[csvtable]") {
  double d = -1;
  CHECK_FALSE(parseCsvDouble("+1.5e2", d));
  CHECK(d == 150);
  CHECK(parseCsvDouble("", d) == "the value is empty; enter a number in millimetres, e.g. 1234.5");
  CHECK(parseCsvDouble("", d, CsvNumberHint{"an angle in degrees", "-90.5"}) ==
        "the value is empty; enter an angle in degrees, e.g. -90.5");
  CHECK(parseCsvDouble("1,5", d) ==
        "\"1,5\" is not a number; write a plain number with a decimal point and no units or thousands "
        "separators, e.g. 1234.5");
  CHECK(parseCsvDouble("1e999", d) ==
        "\"1e999\" is out of range; enter a number in millimetres, e.g. 1234.5");
  CHECK(parseCsvDouble("inf", d) == "\"inf\" is not a finite number; enter a measured value, e.g. 1234.5");
  CHECK(d == 150);  // unchanged on error

  int i = 0;
  CHECK_FALSE(parseCsvPositiveInt("+007", i));
  CHECK(i == 7);
  CHECK(parseCsvPositiveInt("0", i) ==
        "\"0\" is not positive (numbering starts at 1); write a whole number 1, 2, 3, ...");
  CHECK(parseCsvPositiveInt("2.5", i) == "\"2.5\" is not a whole number; write a whole number 1, 2, 3, ...");
  CHECK(parseCsvPositiveInt("x", i) == "\"x\" is not a number; write a whole number 1, 2, 3, ...");
  CHECK(parseCsvPositiveInt("99999999999", i) ==
        "\"99999999999\" is too large; write a whole number 1, 2, 3, ...");

  bool b = false;
  CHECK_FALSE(parseCsvFlag("", true, "1 or 0", b));
  CHECK(b);
  CHECK_FALSE(parseCsvFlag("0", true, "1 or 0", b));
  CHECK_FALSE(b);
  CHECK(parseCsvFlag("yes", true, "1 or 0", b) == "\"yes\" is not 0 or 1; write 1 or 0");
}

TEST_CASE("text helpers", "[csvtable]") {
  CHECK(trimCsvBlanks(" \t a b \r") == "a b");
  CHECK(quotedForMessage("abc") == "\"abc\"");
  CHECK(quotedForMessage(std::string(45, 'x')) == "\"" + std::string(40, 'x') + "...\"");
  CHECK(
      isValidUtf8("S\xC3\xBC"
                  "d \xE2\x82\xAC \xF0\x9F\x98\x80"));
  CHECK_FALSE(
      isValidUtf8("S\xFC"
                  "d"));
  CHECK_FALSE(isValidUtf8("\xC0\xAF"));      // overlong
  CHECK_FALSE(isValidUtf8("\xED\xA0\x80"));  // surrogate
  CHECK_FALSE(isValidUtf8("\xE2\x82"));      // truncated
  CHECK(csvUtf8Error("ok") == std::nullopt);
  CHECK(csvUtf8Error("\xFF").has_value());
  CHECK(csvSourceName("/some/folder/poses.csv") == "poses.csv");
  CHECK(csvSourceName("/") == "/");
}
