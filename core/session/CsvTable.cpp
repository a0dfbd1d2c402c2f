#include "session/CsvTable.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <iterator>
#include <system_error>
#include <utility>

namespace wirecal::session {

namespace {

bool isBlank(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

bool equalsIgnoreCase(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const auto lower = [](char c) { return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c; };
    if (lower(a[i]) != lower(b[i])) return false;
  }
  return true;
}

// Splits one physical line into trimmed fields. Quoted fields ("...", "" for a quote) may contain
// commas but not line breaks. On error returns the message and sets error_field to the field index.
std::optional<std::string> splitLine(std::string_view line, std::vector<std::string>& fields,
                                     std::size_t& error_field) {
  fields.clear();
  std::size_t i = 0;
  while (true) {
    std::string f;
    while (i < line.size() && isBlank(line[i]))
      ++i;
    if (i < line.size() && line[i] == '"') {
      ++i;
      bool closed = false;
      while (i < line.size()) {
        if (line[i] == '"') {
          if (i + 1 < line.size() && line[i + 1] == '"') {
            f += '"';
            i += 2;
          } else {
            ++i;
            closed = true;
            break;
          }
        } else {
          f += line[i++];
        }
      }
      if (!closed) {
        error_field = fields.size();
        return "a quoted value has no closing quote; close it with \" (a quoted value cannot span lines, "
               "write a quote inside it as \"\")";
      }
      while (i < line.size() && isBlank(line[i]))
        ++i;
      if (i < line.size() && line[i] != ',') {
        error_field = fields.size();
        return "unexpected text after the closing quote; put the whole value inside the quotes";
      }
    } else {
      const std::size_t start = i;
      while (i < line.size() && line[i] != ',')
        ++i;
      f = std::string(trimCsvBlanks(line.substr(start, i - start)));
    }
    fields.push_back(std::move(f));
    if (i >= line.size()) break;
    ++i;  // the comma
  }
  return std::nullopt;
}

// The generic header checks, after the importer's: names present, UTF-8, not repeated.
std::optional<CsvError> checkHeaderNames(const CsvHeader& header) {
  const auto& names = header.names;
  for (std::size_t c = 0; c < names.size(); ++c) {
    if (names[c].empty())
      return CsvError{header.line, "",
                      "column " + std::to_string(c + 1) +
                          " of the header has no name; name every column (or remove the extra comma)"};
    if (!isValidUtf8(names[c]))
      return CsvError{header.line, "",
                      "column " + std::to_string(c + 1) +
                          " of the header is not valid UTF-8 text; save the file with UTF-8 encoding"};
    for (std::size_t d = 0; d < c; ++d)
      if (names[d] == names[c])
        return CsvError{header.line, names[c],
                        "the column name appears twice in the header (columns " + std::to_string(d + 1) +
                            " and " + std::to_string(c + 1) + "); remove or rename one of them"};
  }
  return std::nullopt;
}

// Strips one leading '+' before a digit or '.', which std::from_chars does not accept.
std::string_view withoutPlus(std::string_view s) {
  if (s.size() >= 2 && s[0] == '+' && (s[1] == '.' || (s[1] >= '0' && s[1] <= '9'))) s.remove_prefix(1);
  return s;
}

}  // namespace

std::optional<std::size_t> CsvHeader::find(std::string_view name) const {
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) return std::nullopt;
  return static_cast<std::size_t>(it - names.begin());
}

std::optional<CsvError> readCsv(std::string_view content, const CsvFormat& format,
                                const CsvHeaderCheck& check_header, const CsvRowHandler& on_row) {
  if (content.size() >= 3 && content.substr(0, 3) == "\xEF\xBB\xBF") content.remove_prefix(3);
  if (content.find_first_not_of(" \t\r\n\v\f") == std::string_view::npos)
    return CsvError{
        0, "",
        "the input is empty; a " + format.kind + " starts with the header line " + format.header_example};

  // Lines ended by CR alone (classic Mac OS): one line as far as the reader can tell, whose header
  // would seem to lack columns. Say what it is.
  if (const auto cr = content.find('\r'); cr != std::string_view::npos && cr + 1 < content.size() &&
                                          content[cr + 1] != '\n' &&
                                          content.find('\n') == std::string_view::npos)
    return CsvError{1, "",
                    "the lines end in CR alone (old Mac line endings); save the file with LF or CRLF line "
                    "endings and import it again"};

  CsvHeader header;
  bool have_header = false;
  bool have_rows = false;
  CsvRow row;
  std::vector<std::string>& fields = row.fields;

  int line_no = 0;
  std::size_t pos = 0;
  while (pos <= content.size()) {
    std::size_t eol = content.find('\n', pos);
    if (eol == std::string_view::npos) eol = content.size();
    std::string_view line = content.substr(pos, eol - pos);
    pos = eol + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    const std::string_view t = trimCsvBlanks(line);
    if (t.empty() || t.front() == '#') continue;

    std::size_t bad_field = 0;
    if (auto msg = splitLine(line, fields, bad_field)) {
      const std::string col =
          have_header && bad_field < header.names.size() ? header.names[bad_field] : std::string();
      return CsvError{line_no, col, *msg};
    }

    if (!have_header) {
      have_header = true;
      header.line = line_no;
      header.names = fields;
      if (check_header)
        if (auto e = check_header(header)) return e;
      if (auto e = checkHeaderNames(header)) return e;
      continue;
    }

    const std::size_t columns = header.names.size();
    if (fields.size() != columns) {
      std::string msg = "the line has " + std::to_string(fields.size()) +
                        (fields.size() == 1 ? " field" : " fields") + " but the header on line " +
                        std::to_string(header.line) + " has " + std::to_string(columns) + " columns";
      std::string col;
      if (fields.size() < columns) {
        col = header.names[fields.size()];
        msg += " (no value for this column)";
      }
      msg +=
          "; give one value per column, write numbers with a decimal point (not a comma) and quote text "
          "that contains commas";
      return CsvError{line_no, col, msg};
    }

    have_rows = true;
    row.line = line_no;
    if (on_row)
      if (auto e = on_row(row)) return e;
  }

  if (!have_header)
    return CsvError{0, "",
                    "no header line (the input holds only comments and blank lines); a " + format.kind +
                        " starts with the header line " + format.header_example};
  if (!have_rows)
    return CsvError{
        0, "",
        "no data rows after the header on line " + std::to_string(header.line) + "; " + format.no_rows_hint};
  return std::nullopt;
}

std::variant<CsvTable, CsvError> readCsvTable(std::string_view content, const CsvFormat& format,
                                              const CsvHeaderCheck& check_header) {
  CsvTable table;
  const auto keep_header = [&](const CsvHeader& header) -> std::optional<CsvError> {
    table.header = header;
    return check_header ? check_header(header) : std::nullopt;
  };
  const auto keep_row = [&](const CsvRow& row) -> std::optional<CsvError> {
    table.rows.push_back(row);
    return std::nullopt;
  };
  if (auto e = readCsv(content, format, keep_header, keep_row)) return *e;
  return table;
}

std::variant<CsvTable, CsvError> readCsvTable(std::istream& in, const CsvFormat& format,
                                              const CsvHeaderCheck& check_header) {
  std::string content;
  if (auto e = readCsvContent(in, content)) return *e;
  return readCsvTable(content, format, check_header);
}

namespace {

std::string mebibytes(std::uintmax_t bytes) {
  return std::to_string((bytes + (std::uintmax_t{1} << 20) - 1) >> 20) + " MiB";
}

// "more than 256 MiB (the most an input may hold)"
const std::string& tooLarge() {
  static const std::string text = "more than " + mebibytes(kMaxInputBytes) + " (the most an input may hold)";
  return text;
}

constexpr const char* kRightFile = "; check that it is the right file";

}  // namespace

std::optional<CsvError> readCsvContent(std::istream& in, std::string& content) {
  // In blocks, never past the limit: a device or a pipe may not end.
  content.clear();
  constexpr std::size_t kBlock = std::size_t{1} << 20;
  while (in) {
    const std::size_t old = content.size();
    if (old == kMaxInputBytes) {
      if (in.peek() == std::char_traits<char>::eof()) break;
      content.clear();
      content.shrink_to_fit();
      return CsvError{
          0, "",
          "the input holds " + tooLarge() + " or does not end (a device, an endless pipe)" + kRightFile};
    }
    content.resize(old + std::min<std::uintmax_t>(kBlock, kMaxInputBytes - old));
    in.read(content.data() + old, static_cast<std::streamsize>(content.size() - old));
    content.resize(old + static_cast<std::size_t>(in.gcount()));
  }
  if (in.bad()) return CsvError{0, "", "reading the input failed; check the file and try again"};
  return std::nullopt;
}

std::string csvSourceName(const std::string& path) {
  const std::filesystem::path p(path);
  return p.filename().empty() ? path : p.filename().string();
}

std::optional<CsvError> openCsvFile(const std::string& path, std::string_view kind, std::ifstream& in) {
  namespace fs = std::filesystem;
  const fs::path p(path);
  std::error_code ec;
  const auto status = fs::status(p, ec);
  if (!fs::exists(status)) return CsvError{0, "", "the file '" + path + "' does not exist; check the path"};
  if (fs::is_directory(status))
    return CsvError{0, "", "'" + path + "' is a folder, not a file; choose a " + std::string(kind) + " file"};
  if (fs::is_regular_file(status)) {
    const std::uintmax_t size = fs::file_size(p, ec);
    if (!ec && size > kMaxInputBytes)
      return CsvError{0, "",
                      "the file '" + path + "' holds " + mebibytes(size) + ", " + tooLarge() + kRightFile};
  }
  in.open(p, std::ios::binary);
  if (!in)
    return CsvError{0, "",
                    "the file '" + path + "' cannot be opened; check that it is readable (permissions)"};
  return std::nullopt;
}

std::optional<CsvError> checkRequiredColumns(const CsvHeader& header,
                                             const std::vector<std::string>& required,
                                             std::string_view header_example, std::string_view note) {
  std::vector<std::string_view> missing;
  for (const auto& r : required)
    if (!header.find(r)) missing.push_back(r);
  if (missing.empty()) return std::nullopt;

  std::string msg =
      missing.size() == 1 ? "the header has no required column '" : "the header has no required columns '";
  for (std::size_t i = 0; i < missing.size(); ++i)
    msg += (i ? "', '" : "") + std::string(missing[i]);
  msg += "'";
  for (auto m : missing)
    for (const auto& n : header.names)
      if (equalsIgnoreCase(n, m)) msg += " (found '" + n + "': column names are case-sensitive)";
  msg += note;
  msg += "; the first line that is not a comment must be the header, naming at least " +
         std::string(header_example) + " (any order)";
  return CsvError{header.line, std::string(missing.front()), msg};
}

std::optional<std::string> parseCsvDouble(std::string_view text, double& out, const CsvNumberHint& hint) {
  const std::string enter = "enter " + std::string(hint.what) + ", e.g. " + std::string(hint.example);
  if (text.empty()) return "the value is empty; " + enter;
  const std::string_view s = withoutPlus(text);
  const char* const end = s.data() + s.size();
  double v = 0;
  const auto [ptr, ec] = std::from_chars(s.data(), end, v, std::chars_format::general);
  if (ec == std::errc::result_out_of_range && ptr == end)
    return quotedForMessage(text) + " is out of range; " + enter;
  if (ec != std::errc() || ptr != end)
    return quotedForMessage(text) +
           " is not a number; write a plain number with a decimal point and no units or thousands "
           "separators, e.g. " +
           std::string(hint.example);
  if (!std::isfinite(v))
    return quotedForMessage(text) + " is not a finite number; enter a measured value, e.g. " +
           std::string(hint.example);
  out = v;
  return std::nullopt;
}

std::optional<std::string> parseCsvPositiveInt(std::string_view text, int& out) {
  constexpr std::string_view kHint = "; write a whole number 1, 2, 3, ...";
  if (text.empty()) return std::string("the value is empty") + std::string(kHint);
  const std::string_view s = withoutPlus(text);
  const char* const end = s.data() + s.size();
  int v = 0;
  const auto [ptr, ec] = std::from_chars(s.data(), end, v, 10);
  if (ec == std::errc() && ptr == end) {
    if (v <= 0)
      return quotedForMessage(text) + " is not positive (numbering starts at 1)" + std::string(kHint);
    out = v;
    return std::nullopt;
  }
  if (ec == std::errc::result_out_of_range && ptr == end)
    return quotedForMessage(text) + " is too large" + std::string(kHint);
  double d = 0;
  if (!parseCsvDouble(text, d)) return quotedForMessage(text) + " is not a whole number" + std::string(kHint);
  return quotedForMessage(text) + " is not a number" + std::string(kHint);
}

std::optional<std::string> parseCsvFlag(std::string_view text, bool default_value, std::string_view meaning,
                                        bool& out) {
  if (text.empty()) {
    out = default_value;
  } else if (text == "1") {
    out = true;
  } else if (text == "0") {
    out = false;
  } else {
    return quotedForMessage(text) + " is not 0 or 1; write " + std::string(meaning);
  }
  return std::nullopt;
}

std::optional<std::string> csvUtf8Error(std::string_view text) {
  if (isValidUtf8(text)) return std::nullopt;
  return "the value is not valid UTF-8 text; save the file with UTF-8 encoding";
}

bool isValidUtf8(std::string_view s) {
  std::size_t i = 0;
  while (i < s.size()) {
    const auto c = static_cast<unsigned char>(s[i]);
    std::size_t extra = 0;  // continuation bytes
    unsigned min_cp = 0;    // smallest code point that needs this length (rejects overlong forms)
    unsigned cp = 0;
    if (c < 0x80) {
      ++i;
      continue;
    }
    if ((c & 0xE0) == 0xC0) {
      extra = 1;
      min_cp = 0x80;
      cp = c & 0x1Fu;
    } else if ((c & 0xF0) == 0xE0) {
      extra = 2;
      min_cp = 0x800;
      cp = c & 0x0Fu;
    } else if ((c & 0xF8) == 0xF0) {
      extra = 3;
      min_cp = 0x10000;
      cp = c & 0x07u;
    } else {
      return false;
    }
    if (i + extra >= s.size()) return false;
    for (std::size_t k = 1; k <= extra; ++k) {
      const auto cc = static_cast<unsigned char>(s[i + k]);
      if ((cc & 0xC0) != 0x80) return false;
      cp = (cp << 6) | (cc & 0x3Fu);
    }
    if (cp < min_cp || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return false;
    i += extra + 1;
  }
  return true;
}

std::string_view trimCsvBlanks(std::string_view s) {
  while (!s.empty() && isBlank(s.front()))
    s.remove_prefix(1);
  while (!s.empty() && isBlank(s.back()))
    s.remove_suffix(1);
  return s;
}

std::string quotedForMessage(std::string_view value) {
  constexpr std::size_t kMax = 40;
  std::string v(value.substr(0, kMax));
  if (value.size() > kMax) v += "...";
  return "\"" + v + "\"";
}

}  // namespace wirecal::session
