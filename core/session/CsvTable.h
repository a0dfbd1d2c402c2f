#pragma once
// Generic reader for the CSV dialect of the interchange contract (docs/interchange.md), shared by the
// measurement import (CsvImport.h) and the flange-pose import (PoseCsvImport.h):
//   - UTF-8 text, an optional byte order mark, LF or CRLF line ends;
//   - lines whose first non-blank character is '#' are comments; blank lines are ignored;
//   - the first other line is the header; every other line is one row with one field per column;
//   - fields are separated by commas and trimmed of spaces and tabs; a "quoted" field may hold commas
//     ("" for a quote) but no line break, and keeps its spaces;
//   - line numbers are physical (1-based, comments and blank lines counted);
//   - numbers are parsed with std::from_chars: in the C locale whatever the process locale.
// Errors are plain values naming the line and column; the importers add the source name.

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <functional>
#include <istream>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace wirecal::session {

struct CsvError {
  int line = 0;         // 1-based physical line; 0 when the error is about the whole input
  std::string column;   // column name, empty when not about one column
  std::string message;  // what is wrong and what to do
};

// What the messages about a missing header or missing rows say.
struct CsvFormat {
  std::string kind;            // e.g. "measurement CSV": "a measurement CSV starts with the header line ..."
  std::string header_example;  // e.g. "robot,point,sample,wire_length_mm,x_mm,y_mm,z_mm"
  std::string no_rows_hint;    // follows "no data rows after the header on line N; "
};

struct CsvHeader {
  int line = 0;                    // physical line of the header
  std::vector<std::string> names;  // column names, trimmed (or unquoted), in file order

  // Index of the column named exactly `name` (case-sensitive), or nullopt.
  std::optional<std::size_t> find(std::string_view name) const;
};

struct CsvRow {
  int line = 0;                     // physical line
  std::vector<std::string> fields;  // exactly one per header column
};

struct CsvTable {
  CsvHeader header;
  std::vector<CsvRow> rows;  // at least one
};

// Called once with the header before the generic header checks (empty, non-UTF-8 and duplicate
// names), so an importer's "required column missing" error comes first.
using CsvHeaderCheck = std::function<std::optional<CsvError>(const CsvHeader&)>;
// Called for each row, in file order, after its field count was checked.
using CsvRowHandler = std::function<std::optional<CsvError>(const CsvRow&)>;

// Streams `content` (a BOM is skipped) and stops at the first error, in file order:
//   empty input (line 0); a quoted field without its closing quote or with text after it; the
//   header check; a header column without a name, with non-UTF-8 text, or named twice; a row whose
//   field count differs from the header's; the row handler's error; no header line (line 0); no data
//   rows (line 0). Field values are not checked for UTF-8 here (see csvUtf8Error).
std::optional<CsvError> readCsv(std::string_view content, const CsvFormat& format,
                                const CsvHeaderCheck& check_header, const CsvRowHandler& on_row);

// The whole table at once (same checks as readCsv); all or nothing.
std::variant<CsvTable, CsvError> readCsvTable(std::string_view content, const CsvFormat& format,
                                              const CsvHeaderCheck& check_header = {});
std::variant<CsvTable, CsvError> readCsvTable(std::istream& in, const CsvFormat& format,
                                              const CsvHeaderCheck& check_header = {});

// The most an input (a measurement CSV, a pose CSV, a session or transform file) may hold: a million
// samples are about 100 MiB of CSV, and the whole text is read into memory. Larger files are refused
// before they are read; an input of unknown size (a device such as /dev/zero, a pipe) is read up to
// this size and refused when it goes on.
inline constexpr std::uintmax_t kMaxInputBytes = std::uintmax_t{256} << 20;

// Reads the rest of `in` into `content`, at most kMaxInputBytes; an error (line 0) when the stream
// fails or holds more.
std::optional<CsvError> readCsvContent(std::istream& in, std::string& content);

// The name used for a file in messages: its file name, or the path when it has none.
std::string csvSourceName(const std::string& path);

// Opens `path` for binary reading into `in`. Errors (line 0) for a missing path, a folder, a file larger
// than kMaxInputBytes or an unreadable file; `kind` completes "choose a <kind> file", e.g.
// "measurement CSV".
std::optional<CsvError> openCsvFile(const std::string& path, std::string_view kind, std::ifstream& in);

// The "required column missing" error for the columns of `required` that the header lacks (nullopt when
// none), with a hint for names that differ only in case. The error's column is the first missing one.
// `note` is inserted before the final hint "; the first line that is not a comment must be the header,
// naming at least <header_example> (any order)".
std::optional<CsvError> checkRequiredColumns(const CsvHeader& header,
                                             const std::vector<std::string>& required,
                                             std::string_view header_example, std::string_view note = {});

// ---- field helpers: each returns the error message, or nullopt and sets `out` ------------------------

// Completes the messages of parseCsvDouble: "enter <what>, e.g. <example>".
struct CsvNumberHint {
  std::string_view what = "a number in millimetres";
  std::string_view example = "1234.5";
};

// A finite number (decimal point, optional exponent, one leading '+' allowed), the whole field.
std::optional<std::string> parseCsvDouble(std::string_view text, double& out, const CsvNumberHint& hint = {});
// A whole number >= 1 (leading zeros and one '+' allowed).
std::optional<std::string> parseCsvPositiveInt(std::string_view text, int& out);
// "1" or "0"; empty gives `default_value`. `meaning` completes "write ...", e.g. "1 (use it) or 0".
std::optional<std::string> parseCsvFlag(std::string_view text, bool default_value, std::string_view meaning,
                                        bool& out);
// The message for a field that is not valid UTF-8, or nullopt.
std::optional<std::string> csvUtf8Error(std::string_view text);

bool isValidUtf8(std::string_view text);
// Without leading and trailing spaces, tabs, CR, VT and FF.
std::string_view trimCsvBlanks(std::string_view text);
// A value as shown in a message: in double quotes, shortened to 40 characters and "..." when longer.
std::string quotedForMessage(std::string_view value);

}  // namespace wirecal::session
