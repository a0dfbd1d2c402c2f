#include "session/CsvImport.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <optional>
#include <set>
#include <string_view>
#include <system_error>
#include <tuple>

namespace wirecal::session {

std::string ImportError::toString() const {
  std::string out = source;
  if (line > 0) out += (out.empty() ? "line " : ":") + std::to_string(line);
  if (!out.empty()) out += ": ";
  if (!column.empty()) out += "column '" + column + "': ";
  out += message;
  return out;
}

namespace {

constexpr std::array<std::string_view, 7> kRequired = {"robot", "point", "sample", "wire_length_mm",
                                                       "x_mm",  "y_mm",  "z_mm"};
constexpr std::string_view kHeaderExample = "robot,point,sample,wire_length_mm,x_mm,y_mm,z_mm";

enum class Col { kRobot, kPoint, kSample, kWire, kX, kY, kZ, kEnabled, kTimestamp, kRaw, kValidation, kNote };

Col columnKind(std::string_view name) {
  static const std::map<std::string_view, Col> kKnown = {{"robot", Col::kRobot},
                                                         {"point", Col::kPoint},
                                                         {"sample", Col::kSample},
                                                         {"wire_length_mm", Col::kWire},
                                                         {"x_mm", Col::kX},
                                                         {"y_mm", Col::kY},
                                                         {"z_mm", Col::kZ},
                                                         {"enabled", Col::kEnabled},
                                                         {"timestamp", Col::kTimestamp},
                                                         {"raw", Col::kRaw},
                                                         {"validation", Col::kValidation}};
  const auto it = kKnown.find(name);
  return it == kKnown.end() ? Col::kNote : it->second;
}

bool isBlank(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && isBlank(s.front()))
    s.remove_prefix(1);
  while (!s.empty() && isBlank(s.back()))
    s.remove_suffix(1);
  return s;
}

bool equalsIgnoreCase(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const auto lower = [](char c) { return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c; };
    if (lower(a[i]) != lower(b[i])) return false;
  }
  return true;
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

// A value as shown in a message: quoted, shortened when long.
std::string shown(std::string_view value) {
  constexpr std::size_t kMax = 40;
  std::string v(value.substr(0, kMax));
  if (value.size() > kMax) v += "...";
  return "\"" + v + "\"";
}

struct Field {
  std::string text;
};

// Splits one physical line into trimmed fields. Quoted fields ("...", "" for a quote) may contain
// commas but not line breaks. On error returns the message and sets error_field to the field index.
std::optional<std::string> splitLine(std::string_view line, std::vector<Field>& fields,
                                     std::size_t& error_field) {
  fields.clear();
  std::size_t i = 0;
  while (true) {
    Field f;
    while (i < line.size() && isBlank(line[i]))
      ++i;
    if (i < line.size() && line[i] == '"') {
      ++i;
      bool closed = false;
      while (i < line.size()) {
        if (line[i] == '"') {
          if (i + 1 < line.size() && line[i + 1] == '"') {
            f.text += '"';
            i += 2;
          } else {
            ++i;
            closed = true;
            break;
          }
        } else {
          f.text += line[i++];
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
      f.text = std::string(trim(line.substr(start, i - start)));
    }
    fields.push_back(std::move(f));
    if (i >= line.size()) break;
    ++i;  // the comma
  }
  return std::nullopt;
}

// Strips one leading '+' before a digit or '.', which std::from_chars does not accept.
std::string_view withoutPlus(std::string_view s) {
  if (s.size() >= 2 && s[0] == '+' && (s[1] == '.' || (s[1] >= '0' && s[1] <= '9'))) s.remove_prefix(1);
  return s;
}

// std::from_chars: independent of the process locale.
std::optional<std::string> parseDouble(std::string_view text, double& out) {
  if (text.empty()) return "the value is empty; enter a number in millimetres, e.g. 1234.5";
  const std::string_view s = withoutPlus(text);
  const char* const end = s.data() + s.size();
  double v = 0;
  const auto [ptr, ec] = std::from_chars(s.data(), end, v, std::chars_format::general);
  if (ec == std::errc::result_out_of_range && ptr == end)
    return shown(text) + " is out of range; enter a number in millimetres, e.g. 1234.5";
  if (ec != std::errc() || ptr != end)
    return shown(text) +
           " is not a number; write a plain number with a decimal point and no units or thousands "
           "separators, e.g. 1234.5";
  if (!std::isfinite(v)) return shown(text) + " is not a finite number; enter a measured value, e.g. 1234.5";
  out = v;
  return std::nullopt;
}

std::optional<std::string> parsePositiveInt(std::string_view text, int& out) {
  constexpr std::string_view kHint = "; write a whole number 1, 2, 3, ...";
  if (text.empty()) return std::string("the value is empty") + std::string(kHint);
  const std::string_view s = withoutPlus(text);
  const char* const end = s.data() + s.size();
  int v = 0;
  const auto [ptr, ec] = std::from_chars(s.data(), end, v, 10);
  if (ec == std::errc() && ptr == end) {
    if (v <= 0) return shown(text) + " is not positive (numbering starts at 1)" + std::string(kHint);
    out = v;
    return std::nullopt;
  }
  if (ec == std::errc::result_out_of_range && ptr == end)
    return shown(text) + " is too large" + std::string(kHint);
  double d = 0;
  if (!parseDouble(text, d)) return shown(text) + " is not a whole number" + std::string(kHint);
  return shown(text) + " is not a number" + std::string(kHint);
}

// Empty: the default (the column is optional per cell as well).
std::optional<std::string> parseFlag(std::string_view text, bool default_value, std::string_view meaning,
                                     bool& out) {
  if (text.empty()) {
    out = default_value;
  } else if (text == "1") {
    out = true;
  } else if (text == "0") {
    out = false;
  } else {
    return shown(text) + " is not 0 or 1; write " + std::string(meaning);
  }
  return std::nullopt;
}

class Importer {
 public:
  explicit Importer(std::string source) : source_(std::move(source)) {}

  ImportResult run(std::string_view content) {
    if (content.size() >= 3 && content.substr(0, 3) == "\xEF\xBB\xBF") content.remove_prefix(3);
    if (content.find_first_not_of(" \t\r\n\v\f") == std::string_view::npos)
      return error(
          0, "",
          "the input is empty; a measurement CSV starts with the header line " + std::string(kHeaderExample));

    Session session;
    std::map<std::tuple<std::string, int, int>, int> seen;  // (robot, point, sample) -> line
    std::set<int> point_numbers;
    bool have_header = false;
    int header_line = 0;
    std::vector<Field> fields;

    int line_no = 0;
    std::size_t pos = 0;
    while (pos <= content.size()) {
      std::size_t eol = content.find('\n', pos);
      if (eol == std::string_view::npos) eol = content.size();
      std::string_view line = content.substr(pos, eol - pos);
      pos = eol + 1;
      ++line_no;
      if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
      const std::string_view t = trim(line);
      if (t.empty() || t.front() == '#') continue;

      std::size_t bad_field = 0;
      if (auto msg = splitLine(line, fields, bad_field)) {
        const std::string col = have_header && bad_field < names_.size() ? names_[bad_field] : std::string();
        return error(line_no, col, *msg);
      }

      if (!have_header) {
        have_header = true;
        header_line = line_no;
        if (auto e = readHeader(fields, line_no)) return *e;
        continue;
      }

      if (fields.size() != names_.size()) {
        std::string msg = "the line has " + std::to_string(fields.size()) +
                          (fields.size() == 1 ? " field" : " fields") + " but the header on line " +
                          std::to_string(header_line) + " has " + std::to_string(names_.size()) + " columns";
        std::string col;
        if (fields.size() < names_.size()) {
          col = names_[fields.size()];
          msg += " (no value for this column)";
        }
        msg +=
            "; give one value per column, write numbers with a decimal point (not a comma) and quote text "
            "that contains commas";
        return error(line_no, col, msg);
      }

      Sample s;
      for (std::size_t c = 0; c < fields.size(); ++c) {
        const std::string& v = fields[c].text;
        const std::string& name = names_[c];
        std::optional<std::string> msg;
        if (!isValidUtf8(v)) {
          msg = "the value is not valid UTF-8 text; save the file with UTF-8 encoding";
        } else {
          switch (kinds_[c]) {
            case Col::kRobot:
              s.robot = v;
              if (trim(v).empty())
                msg = "the robot name is empty; enter the name of the robot that took this sample";
              break;
            case Col::kPoint:
              msg = parsePositiveInt(v, s.point);
              break;
            case Col::kSample:
              msg = parsePositiveInt(v, s.sample);
              break;
            case Col::kWire:
              msg = parseDouble(v, s.wire_length_mm);
              if (!msg && !(s.wire_length_mm > 0))
                msg = shown(v) +
                      " is not positive; a wire length is greater than 0 mm (check the sensor reading)";
              break;
            case Col::kX:
              msg = parseDouble(v, s.tcp_mm.x());
              break;
            case Col::kY:
              msg = parseDouble(v, s.tcp_mm.y());
              break;
            case Col::kZ:
              msg = parseDouble(v, s.tcp_mm.z());
              break;
            case Col::kEnabled:
              msg = parseFlag(v, true, "1 (use the sample) or 0 (leave it out)", s.enabled);
              break;
            case Col::kValidation:
              msg = parseFlag(v, false,
                              "1 (hold the sample out for the acceptance check) or 0 (use it in the fit)",
                              s.validation);
              break;
            case Col::kTimestamp:
              s.timestamp = v;
              break;
            case Col::kRaw:
              s.raw = v;
              break;
            case Col::kNote:
              s.notes.emplace_back(name, v);
              break;
          }
        }
        if (msg) return error(line_no, name, *msg);
      }
      if (!s.enabled) s.reason = "disabled in the input file";

      const auto [it, inserted] = seen.emplace(std::make_tuple(s.robot, s.point, s.sample), line_no);
      if (!inserted)
        return error(line_no, "sample",
                     "robot '" + s.robot + "', point " + std::to_string(s.point) + ", sample " +
                         std::to_string(s.sample) + " is on line " + std::to_string(it->second) +
                         " and again on line " + std::to_string(line_no) +
                         "; renumber or remove one of them");

      if (session.robotIndex(s.robot) < 0) session.robots.push_back(Robot{s.robot, ""});
      point_numbers.insert(s.point);
      session.samples.push_back(std::move(s));
    }

    if (!have_header)
      return error(0, "",
                   "no header line (the input holds only comments and blank lines); a measurement CSV "
                   "starts with the header line " +
                       std::string(kHeaderExample));
    if (session.samples.empty())
      return error(0, "",
                   "no data rows after the header on line " + std::to_string(header_line) +
                       "; add at least one sample, one line per sample");

    for (int p : point_numbers)
      session.points.push_back(CalibrationPoint{p, std::nullopt, ""});
    return session;
  }

 private:
  ImportError error(int line, std::string column, std::string message) const {
    return ImportError{source_, line, std::move(column), std::move(message)};
  }

  // Checks in this order: required columns (a file without a header line fails here, with a hint),
  // then empty names, then duplicates.
  std::optional<ImportError> readHeader(const std::vector<Field>& fields, int line_no) {
    for (const auto& f : fields) {
      names_.push_back(f.text);
      kinds_.push_back(columnKind(f.text));
    }

    std::vector<std::string_view> missing;
    for (auto r : kRequired)
      if (std::find(names_.begin(), names_.end(), r) == names_.end()) missing.push_back(r);
    if (!missing.empty()) {
      std::string msg = missing.size() == 1 ? "the header has no required column '"
                                            : "the header has no required columns '";
      for (std::size_t i = 0; i < missing.size(); ++i)
        msg += (i ? "', '" : "") + std::string(missing[i]);
      msg += "'";
      for (auto m : missing)
        for (const auto& n : names_)
          if (equalsIgnoreCase(n, m)) msg += " (found '" + n + "': column names are case-sensitive)";
      msg += "; the first line that is not a comment must be the header, naming at least " +
             std::string(kHeaderExample) + " (any order)";
      return error(line_no, std::string(missing.front()), msg);
    }

    for (std::size_t c = 0; c < names_.size(); ++c) {
      if (names_[c].empty())
        return error(line_no, "",
                     "column " + std::to_string(c + 1) +
                         " of the header has no name; name every column (or remove the extra comma)");
      if (!isValidUtf8(names_[c]))
        return error(line_no, "",
                     "column " + std::to_string(c + 1) +
                         " of the header is not valid UTF-8 text; save the file with UTF-8 encoding");
      for (std::size_t d = 0; d < c; ++d)
        if (names_[d] == names_[c])
          return error(line_no, names_[c],
                       "the column name appears twice in the header (columns " + std::to_string(d + 1) +
                           " and " + std::to_string(c + 1) + "); remove or rename one of them");
    }
    return std::nullopt;
  }

  std::string source_;
  std::vector<std::string> names_;
  std::vector<Col> kinds_;
};

}  // namespace

ImportResult importMeasurementCsv(std::istream& in, const std::string& source_name) {
  const std::string source = source_name.empty() ? std::string("<input>") : source_name;
  std::string content((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) return ImportError{source, 0, "", "reading the input failed; check the file and try again"};
  return Importer(source).run(content);
}

ImportResult importMeasurementCsvFile(const std::string& path) {
  namespace fs = std::filesystem;
  const fs::path p(path);
  const std::string source = p.filename().empty() ? path : p.filename().string();
  std::error_code ec;
  const auto status = fs::status(p, ec);
  if (!fs::exists(status))
    return ImportError{source, 0, "", "the file '" + path + "' does not exist; check the path"};
  if (fs::is_directory(status))
    return ImportError{source, 0, "",
                       "'" + path + "' is a folder, not a file; choose a measurement CSV file"};
  std::ifstream in(p, std::ios::binary);
  if (!in)
    return ImportError{source, 0, "",
                       "the file '" + path + "' cannot be opened; check that it is readable (permissions)"};
  ImportResult result = importMeasurementCsv(in, source);
  if (auto* session = std::get_if<Session>(&result)) session->name = p.stem().string();
  return result;
}

}  // namespace wirecal::session
